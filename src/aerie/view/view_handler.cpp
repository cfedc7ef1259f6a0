#include "aerie/view/view_handler.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>
#include <utility>

#include "aerie/core/errors.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/navigation.hpp"
#include "aerie/flight/uav.hpp"
#include "aerie/view/frame_encoding.hpp"

namespace aerie::view {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr auto kStatsPeriod = std::chrono::milliseconds(500);

const char* side_name(core::Side side) {
  switch (side) {
    case core::Side::Blue:
      return "blue";
    case core::Side::Red:
      return "red";
    case core::Side::Yellow:
      return "yellow";
    case core::Side::Cyan:
      return "cyan";
    case core::Side::Gray:
      return "gray";
    case core::Side::White:
      return "white";
  }
  return "blue";
}

// The scenario's label in capitals ("n1:" gives N1), else the id.
std::string callsign(const core::Player& p) {
  std::string s = p.label();
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s.empty() ? std::to_string(p.id()) : s;
}

std::string hello_json(const core::Simulation& sim) {
  json players = json::array();
  for (const core::Player* p : sim.players()) {
    json route = json::array();
    bool uav = false;
    if (const auto* u = dynamic_cast<const flight::UAV*>(p)) {
      uav = true;
      if (const flight::Navigation* nav = u->navigation()) {
        for (const flight::DynamicWaypoint& w : nav->waypoints()) {
          route.push_back({w.ned_m.x, w.ned_m.y, w.ned_m.z});
        }
      }
    }
    players.push_back({{"id", p->id()},
                       {"callsign", callsign(*p)},
                       {"type", p->player_type()},
                       {"side", side_name(p->side())},
                       {"uav", uav},
                       {"route", std::move(route)}});
  }
  return json{{"type", "hello"},
              {"protocol", kProtocolVersion},
              {"mode", "live"},
              {"frame_rate_hz", sim.frame_rate_hz()},
              {"ref_lat_deg", sim.ref_latitude_rad() * 180.0 / M_PI},
              {"ref_lon_deg", sim.ref_longitude_rad() * 180.0 / M_PI},
              {"player_types", sim.player_types()},
              {"players", std::move(players)}}
      .dump();
}

}  // namespace

ViewHandler::ViewHandler(ViewOptions options)
    : server_(std::make_unique<ViewServer>(std::move(options))) {}

ViewHandler::~ViewHandler() = default;

void ViewHandler::open(const core::Simulation& sim) {
  period_s_ = sim.frame_period_s();
  server_->set_hello(hello_json(sim));
  try {
    server_->start();
  } catch (const ViewError& e) {
    throw core::BadInput(std::string("--view: ") + e.what());
  }
}

void ViewHandler::on_start(const core::Snapshot& initial) {
  publish(initial, core::FrameRecord{});
}

void ViewHandler::on_snapshot(const core::Snapshot& published, const core::FrameRecord& timing) {
  ++seen_;
  if (static_cast<double>(timing.update_ns) <= period_s_ * 1e9) ++in_time_;
  if (timing.late) ++late_;
  window_max_ns_ = std::max(window_max_ns_, timing.update_ns);
  const Clock::time_point now = Clock::now();
  const auto frame_interval =
      std::chrono::duration<double>(1.0 / server_->options().stream_rate_hz);
  if (now - last_frame_ >= frame_interval) {
    last_frame_ = now;
    publish(published, timing);
  }
  if (now - last_stats_ >= kStatsPeriod) {
    last_stats_ = now;
    publish_stats(timing, false);
  }
}

void ViewHandler::on_finish(const core::RunReport& report) {
  json end{{"type", "stats"},
           {"final", true},
           {"frames", report.stats.frames},
           {"frames_seen", seen_},
           {"p_rt_percent", report.stats.p_rt_percent},
           {"late_frames", report.stats.late_frames},
           {"update_ms_max", report.stats.max_ms},
           {"frame_period_ms", period_s_ * 1e3}};
  server_->publish_text("stats", end.dump());
  // A moment for the clients to get the last state before the connections close.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  server_->stop();
}

void ViewHandler::publish(const core::Snapshot& snapshot, const core::FrameRecord& timing) {
  server_->publish_frame(std::make_shared<const ViewServer::Bytes>(encode_frame(snapshot, timing)));
}

void ViewHandler::publish_stats(const core::FrameRecord& timing, bool final_stats) {
  const double p_rt =
      seen_ == 0 ? 0.0 : 100.0 * static_cast<double>(in_time_) / static_cast<double>(seen_);
  json stats{{"type", "stats"},
             {"final", final_stats},
             {"frame", timing.frame},
             {"frames_seen", seen_},
             {"p_rt_percent", p_rt},
             {"late_frames", late_},
             {"update_ms_max", static_cast<double>(window_max_ns_) / 1e6},
             {"frame_period_ms", period_s_ * 1e3}};
  window_max_ns_ = 0;
  server_->publish_text("stats", stats.dump());
}

}  // namespace aerie::view
