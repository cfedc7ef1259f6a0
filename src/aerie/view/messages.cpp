#include "aerie/view/messages.hpp"

#include <nlohmann/json.hpp>
#include <numbers>

#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/navigation.hpp"
#include "aerie/flight/uav.hpp"
#include "aerie/view/protocol.hpp"

namespace aerie::view {
namespace {

using nlohmann::json;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

HelloInfo live_hello(const core::Simulation& sim) {
  HelloInfo h;
  h.mode = "live";
  h.frame_rate_hz = sim.frame_rate_hz();
  h.ref_lat_rad = sim.ref_latitude_rad();
  h.ref_lon_rad = sim.ref_longitude_rad();
  h.players = record::players_message(sim);
  for (const core::Player* p : sim.players()) {
    const auto* uav = dynamic_cast<const flight::UAV*>(p);
    if (uav == nullptr || uav->navigation() == nullptr) continue;
    std::vector<Vec3>& route = h.routes[p->id()];
    for (const flight::DynamicWaypoint& w : uav->navigation()->route()) route.push_back(w.ned_m);
  }
  return h;
}

std::string hello_json(const HelloInfo& info) {
  json players = json::array();
  for (const record::PlayerInfo& p : info.players.players) {
    json route = json::array();
    if (const auto it = info.routes.find(p.id); it != info.routes.end()) {
      for (const Vec3& w : it->second) route.push_back({w.x, w.y, w.z});
    }
    players.push_back({{"id", p.id},
                       {"callsign", p.callsign},
                       {"type", p.type},
                       {"role", p.role},
                       {"side", core::side_name(p.side)},
                       {"uav", p.uav},
                       {"route", std::move(route)}});
  }
  json hello{{"type", "hello"},
             {"protocol", kProtocolVersion},
             {"mode", info.mode},
             {"frame_rate_hz", info.frame_rate_hz},
             {"ref_lat_deg", info.ref_lat_rad * kDegPerRad},
             {"ref_lon_deg", info.ref_lon_rad * kDegPerRad},
             {"players", std::move(players)}};
  if (info.mode == "replay") {
    hello["start_s"] = info.start_s;
    hello["end_s"] = info.end_s;
  }
  return hello.dump();
}

std::string stats_json(const record::StatsMessage& s, double update_ms_max) {
  return json{{"type", "stats"},
              {"frame", s.frame},
              {"time_s", s.time_s},
              {"update_ms", s.update_ms},
              {"update_ms_max", update_ms_max},
              {"lag_ms", s.lag_ms},
              {"late", s.late},
              {"frames_on_time", s.frames_on_time},
              {"p_rt_percent", s.p_rt_percent},
              {"frame_period_ms", s.frame_period_ms}}
      .dump();
}

}  // namespace aerie::view
