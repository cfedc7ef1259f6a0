#pragma once
// The JSON text messages of the viewer protocol (docs/views.md, "Viewer protocol") that the
// server sends beside the binary frame messages, built the same way for a live run
// (ViewHandler) and a replay (aerie replay --view):
//
//   hello     once per connection, first: the mode, the frame rate, the reference point, and
//             each player (id, callsign, type, role, side, uav, route waypoints in NED)
//   stats     the frame statistics of the frame last sent (record's StatsMessage) and the
//             longest update since the previous stats message
//   playback  a replay's state: playing, speed, time, the recording's time span

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "aerie/base/vec3.hpp"
#include "aerie/record/frame_message.hpp"

namespace aerie::core {
class Simulation;
}

namespace aerie::view {

struct HelloInfo {
  std::string mode = "live";  // "live" or "replay"
  double frame_rate_hz = 50.0;
  double ref_lat_rad = 0.0;
  double ref_lon_rad = 0.0;
  record::PlayersMessage players;
  std::map<std::uint32_t, std::vector<Vec3>> routes;  // by id: route waypoints, NED (m)
  double start_s = 0.0;                               // replay: the recording's time span
  double end_s = 0.0;
};

// A live run's hello: the players of an initialised simulation and their Navigation routes.
HelloInfo live_hello(const core::Simulation& sim);
std::string hello_json(const HelloInfo& info);
std::string stats_json(const record::StatsMessage& stats, double update_ms_max);

}  // namespace aerie::view
