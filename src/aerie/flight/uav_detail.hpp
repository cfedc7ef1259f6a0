#pragma once
// UavDetail: what a UAV publishes beside its PlayerState in every snapshot (the core's
// per-player detail record, core/snapshot.hpp), for the views and the recorder: the
// autopilot's mode and dynamic waypoint, and the last Reynolds vectors of a swarming UAV
// (thesis Figure 26).
//
// Written by UAV::write_detail on the thread that stepped the UAV, right after its step: the
// mode and waypoint are the autopilot's live ones; the vectors are those its agent computed
// in the background pass and published with its waypoint at the frame start
// (onboard_control_agent.hpp), so they describe the waypoint the autopilot is flying to.
// Fixed width, no padding (checked below): snapshots stay comparable byte for byte.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "aerie/base/vec3.hpp"

namespace aerie::flight {

// The autopilot mode as published: 0 when the UAV has no autopilot, else AutopilotMode + 1.
enum class PublishedMode : std::uint8_t { None = 0, Waypoint = 1, Route = 2, Loiter = 3 };

namespace detail_flags {
inline constexpr std::uint8_t kWaypointValid = 1U << 0U;  // waypoint_ned_m is set
inline constexpr std::uint8_t kVectorsValid = 1U << 1U;   // the Reynolds fields are set
}  // namespace detail_flags

struct UavDetail {
  PublishedMode mode = PublishedMode::None;
  std::uint8_t flags = 0;  // detail_flags
  std::uint16_t reserved = 0;
  std::uint32_t neighbours = 0;             // n: neighbours within the agent's range
  std::uint32_t separation_neighbours = 0;  // n_s: within the desired separation
  std::uint32_t reserved2 = 0;
  Vec3 waypoint_ned_m;  // the autopilot's dynamic waypoint, NED from the reference point
  // The Reynolds vectors of the last decision (reynolds.hpp): S and C in metres, A in m/s,
  // and the weighted sum the waypoint was placed at (waypoint = own position + result_m).
  Vec3 separation_m;
  Vec3 alignment_mps;
  Vec3 cohesion_m;
  Vec3 result_m;

  bool waypoint_valid() const { return (flags & detail_flags::kWaypointValid) != 0; }
  bool vectors_valid() const { return (flags & detail_flags::kVectorsValid) != 0; }
};
static_assert(sizeof(UavDetail) == 16 + 5 * sizeof(Vec3), "UavDetail must have no padding");

// The detail record of a snapshot entry read as a UavDetail; a default (all "none") one when
// the record is too short (a player of another kind, or no detail reserved).
inline UavDetail read_uav_detail(std::span<const std::byte> bytes) {
  UavDetail d;
  if (bytes.size() >= sizeof(UavDetail)) std::memcpy(&d, bytes.data(), sizeof(UavDetail));
  return d;
}

}  // namespace aerie::flight
