#pragma once
// Interim frame message until record/frame_message lands: CDR little-endian (4-byte
// encapsulation header 00 01 00 00, fields aligned to their size from after it).
//   uint64 frame, double time_s, int64 update_ns, uint8 late,
//   sequence<player>: uint32 count, then per player
//   uint32 id, uint16 type_index, uint8 side, uint8 flags, double lat, lon, alt,
//   double n, e, d, vn, ve, vd, phi, theta, psi, tas

#include <cstdint>
#include <vector>

#include "aerie/core/frame_stats.hpp"
#include "aerie/core/snapshot.hpp"

namespace aerie::view {

std::vector<std::uint8_t> encode_frame(const core::Snapshot& snapshot,
                                       const core::FrameRecord& timing);

}  // namespace aerie::view
