#include "aerie/flight/reynolds.hpp"

#include <algorithm>
#include <cmath>

namespace aerie::flight {
namespace {

Vec3 separation_term(const Vec3& own, const Vec3& other, const ReynoldsParams& p) {
  const Vec3 away = own - other;
  const double d = std::max(norm(away), p.min_distance_m);
  const double k = p.desired_separation_m / d;
  return away * (k * k);
}

ReynoldsVectors combine(const Vec3& own, const Vec3& own_velocity, const Vec3& separation_sum,
                        std::uint32_t ns, const NeighbourSums& sums, const ReynoldsParams& p) {
  ReynoldsVectors v;
  v.neighbours = sums.count;
  v.separation_neighbours = ns;
  if (ns > 0) v.separation_m = separation_sum / ns;
  if (sums.count > 0) {
    v.alignment_mps = sums.mean_velocity_ned_mps();
    v.cohesion_m = sums.mean_position_ned_m() - own;
  }
  const Vec3 heading = sums.count > 0 ? v.alignment_mps : own_velocity;
  v.waypoint_ned_m = own + p.separation_weight * v.separation_m + p.alignment_weight * heading +
                     p.cohesion_weight * v.cohesion_m;
  return v;
}

}  // namespace

ReynoldsVectors reynolds(const NeighbourIndex& index, std::uint32_t self,
                         const ReynoldsParams& params) {
  const Vec3& own = index.position_ned_m(self);
  NeighbourQuery sep{own, params.desired_separation_m, params.filter, self};
  Vec3 separation_sum;
  std::uint32_t ns = 0;
  index.for_each_within(sep, [&](const Neighbour& nb) {
    separation_sum += separation_term(own, nb.position_ned_m, params);
    ++ns;
  });
  const NeighbourSums sums =
      index.sums_within(NeighbourQuery{own, params.neighbour_range_m, params.filter, self});
  return combine(own, index.velocity_ned_mps(self), separation_sum, ns, sums, params);
}

ReynoldsVectors reynolds_brute_force(const NeighbourIndex& index, std::uint32_t self,
                                     const ReynoldsParams& params) {
  const Vec3& own = index.position_ned_m(self);
  Vec3 separation_sum;
  std::uint32_t ns = 0;
  NeighbourSums sums;
  const double ds2 = params.desired_separation_m * params.desired_separation_m;
  const double r2 = params.neighbour_range_m * params.neighbour_range_m;
  for (std::uint32_t j = 0; j < index.size(); ++j) {
    if (j == self || !params.filter.accepts(index.category(j))) continue;
    const Vec3 d = index.position_ned_m(j) - own;
    const double d2 = dot(d, d);
    if (d2 <= ds2) {
      separation_sum += separation_term(own, index.position_ned_m(j), params);
      ++ns;
    }
    if (d2 <= r2) {
      ++sums.count;
      sums.position_sum_ned_m += index.position_ned_m(j);
      sums.velocity_sum_ned_mps += index.velocity_ned_mps(j);
    }
  }
  return combine(own, index.velocity_ned_mps(self), separation_sum, ns, sums, params);
}

}  // namespace aerie::flight
