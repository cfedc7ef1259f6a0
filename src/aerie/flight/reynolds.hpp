#pragma once
// Reynolds flocking as the thesis writes it (eq. 2-3), as pure functions of a neighbour index
// so they can be tested against a hand calculation and a brute-force scan.
//
// Signs made explicit: with p_i = p_own - p_neighbour_i (pointing away from the neighbour),
//   S = mean over the n_s neighbours within DS of p_i * (DS / max(|p_i|, floor))^2
//   A = mean over the n neighbours within range of their velocities
//   C = mean over the n neighbours within range of (p_neighbour_i - p_own)
//   waypoint = p_own + w_s * S + w_a * A + w_c * C
// Units: S and C in metres, A in m/s; the alignment weight (10 by default) is therefore a
// look-ahead time in seconds. With no neighbour in range the UAV keeps flying: A is replaced
// by its own velocity so the waypoint lies w_a seconds ahead.

#include <cstdint>

#include "aerie/base/vec3.hpp"
#include "aerie/flight/neighbour_index.hpp"

namespace aerie::flight {

struct ReynoldsParams {
  double desired_separation_m = 1000.0;  // DS
  double neighbour_range_m = 10000.0;    // range of alignment and cohesion
  double separation_weight = 0.5;
  double alignment_weight = 10.0;
  double cohesion_weight = 1.0;
  double min_distance_m = 1.0;  // floor of |p_i| in S, so two UAVs at one point stay finite
  NeighbourFilter filter;       // which players count as neighbours
};

struct ReynoldsVectors {
  Vec3 separation_m;                        // S
  Vec3 alignment_mps;                       // A
  Vec3 cohesion_m;                          // C
  Vec3 waypoint_ned_m;                      // p_own + weighted sum
  std::uint32_t neighbours = 0;             // n (within the neighbour range)
  std::uint32_t separation_neighbours = 0;  // n_s (within DS)
};

// Reynolds vectors of the point `self` (an index into the index's input) from the index.
// Allocation-free: S by a short-range grid walk, A and C from aggregates.
ReynoldsVectors reynolds(const NeighbourIndex& index, std::uint32_t self,
                         const ReynoldsParams& params);

// The same from the definition, scanning every point: the reference for tests.
ReynoldsVectors reynolds_brute_force(const NeighbourIndex& index, std::uint32_t self,
                                     const ReynoldsParams& params);

}  // namespace aerie::flight
