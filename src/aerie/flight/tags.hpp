#pragma once
// The flight layer's player tags (core/snapshot.hpp: bits of player_flags::kTagMask).

#include <cstdint>

#include "aerie/core/snapshot.hpp"

namespace aerie::flight {

// An air vehicle of the swarm layer (a UAV player); agents can ask for UAVs only.
inline constexpr std::uint8_t kUavTag = 1U << 1U;
static_assert((kUavTag & core::player_flags::kTagMask) == kUavTag);

inline bool is_uav(const core::PlayerState& s) {
  return s.has_tag(kUavTag);
}

}  // namespace aerie::flight
