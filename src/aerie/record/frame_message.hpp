#pragma once
// The per-frame messages of a recording and of the viewer's stream: one layout for both, so
// replay forwards recorded payloads to the viewer as they are (docs/views.md, "Recording
// format").
//
// Each message is OMG CDR (XCDR1, little-endian): a 4-byte encapsulation header
// 00 01 00 00, then the fields in schema order, each aligned to its own size counted from
// the end of the header; a sequence is a uint32 count then its elements; a string is a
// uint32 length (with its terminating NUL) then the bytes and the NUL. The schemas are ROS 2
// .msg text (MCAP schema encoding "ros2msg", message encoding "cdr"), so Foxglove and the
// Python packages mcap + mcap-ros2-support decode a recording without aerie.
//
//   /aerie/players  aerie_msgs/msg/Players  who is in the run (static): at the start, again
//                                           whenever it changes
//   /aerie/frame    aerie_msgs/msg/Frame    every recorded frame: each player's state, its
//                                           autopilot mode, dynamic waypoint and Reynolds vectors
//   /aerie/stats    aerie_msgs/msg/Stats    the frame's timing and the running P_rt
//
// Encoders append nothing but the message and reuse the output's capacity (no allocation per
// frame once warm). Decoders check every length against the bytes there are and throw
// FormatError naming the field and the byte offset; they never read out of bounds.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/base/vec3.hpp"
#include "aerie/core/frame_stats.hpp"
#include "aerie/core/snapshot.hpp"

namespace aerie::core {
class Simulation;
}

namespace aerie::record {

inline constexpr std::string_view kPlayersTopic = "/aerie/players";
inline constexpr std::string_view kFrameTopic = "/aerie/frame";
inline constexpr std::string_view kStatsTopic = "/aerie/stats";
inline constexpr std::string_view kSchemaEncoding = "ros2msg";
inline constexpr std::string_view kMessageEncoding = "cdr";

struct MessageSchema {
  std::string_view name;  // e.g. "aerie_msgs/msg/Frame"
  std::string_view text;  // the .msg definition, dependencies appended as ROS 2 tools do
};
const MessageSchema& players_schema();
const MessageSchema& frame_schema();
const MessageSchema& stats_schema();

class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- /aerie/players ---------------------------------------------------------------------------

struct PlayerInfo {
  std::uint32_t id = 0;
  core::Side side = core::Side::Blue;
  bool uav = false;
  std::string callsign;  // Player::callsign(): the scenario label, else type and id
  std::string type;      // the `type` slot (may be empty)
  std::string role;      // Player::role(): "navigator", the agent's type, ...
};
struct PlayersMessage {
  std::uint64_t frame = 0;  // the first frame this list holds for
  std::vector<PlayerInfo> players;
};
// The players of an initialised simulation, in snapshot order.
PlayersMessage players_message(const core::Simulation& sim);
void encode_players(const PlayersMessage& m, std::vector<std::uint8_t>& out);
PlayersMessage decode_players(std::span<const std::uint8_t> bytes);

// ---- /aerie/frame -----------------------------------------------------------------------------

// The autopilot mode as recorded (flight::PublishedMode).
enum class Mode : std::uint8_t { None = 0, Waypoint = 1, Route = 2, Loiter = 3 };

struct PlayerFrame {
  std::uint32_t id = 0;
  std::uint32_t neighbours = 0;             // n of the Reynolds vectors
  std::uint32_t separation_neighbours = 0;  // n_s
  std::uint8_t flags = 0;                   // PlayerState::flags (bit 0 alive, bit 1 UAV)
  Mode mode = Mode::None;
  bool waypoint_valid = false;
  bool vectors_valid = false;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double alt_m = 0.0;  // above the WGS84 ellipsoid
  Vec3 pos_ned_m;      // from the reference point
  // float32 on the wire from here on (millimetres at 10 km, 1e-7 rad): see docs/views.md.
  Vec3 vel_ned_mps;
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  double airspeed_mps = 0.0;  // true airspeed
  Vec3 waypoint_ned_m;        // the autopilot's dynamic waypoint
  Vec3 separation_m;          // S
  Vec3 alignment_mps;         // A
  Vec3 cohesion_m;            // C
  Vec3 result_m;              // weighted sum: the waypoint's offset from the UAV at decision time

  bool alive() const { return (flags & core::player_flags::kAlive) != 0; }
};
struct FrameMessage {
  std::uint64_t frame = 0;
  double time_s = 0.0;
  std::vector<PlayerFrame> players;
};

// A snapshot entry with its detail record (flight::UavDetail, zeros for other players).
PlayerFrame player_frame(const core::PlayerState& s, std::span<const std::byte> detail);
// The message of a published snapshot; `out` is overwritten (its capacity kept).
void encode_frame(const core::Snapshot& s, std::vector<std::uint8_t>& out);
void encode_frame(const FrameMessage& m, std::vector<std::uint8_t>& out);
// `out` is overwritten; its players vector keeps its capacity.
void decode_frame(std::span<const std::uint8_t> bytes, FrameMessage& out);
FrameMessage decode_frame(std::span<const std::uint8_t> bytes);
// Frame number and time only (for indexing a recording without decoding the players).
FrameMessage decode_frame_header(std::span<const std::uint8_t> bytes);

// ---- /aerie/stats -----------------------------------------------------------------------------

struct StatsMessage {
  std::uint64_t frame = 0;
  double time_s = 0.0;
  double update_ms = 0.0;  // the frame's time-critical work (thesis eq. 1)
  double lag_ms = 0.0;     // how late the frame started
  bool late = false;
  std::uint64_t frames_on_time = 0;  // frames 1..frame whose update took at most the period
  double p_rt_percent = 0.0;         // 100 * frames_on_time / frame (0 at frame 0)
  double frame_period_ms = 0.0;
};
StatsMessage stats_message(const core::FrameRecord& r, double frame_period_s);
void encode_stats(const StatsMessage& m, std::vector<std::uint8_t>& out);
StatsMessage decode_stats(std::span<const std::uint8_t> bytes);

}  // namespace aerie::record
