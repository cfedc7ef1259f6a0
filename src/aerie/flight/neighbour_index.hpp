#pragma once
// Neighbour queries over one frame's published world: "which players are within range R of
// point p", optionally only UAVs or only one side.
//
// The index is built once per frame from plain arrays (positions, velocities, flags) in the
// local NED frame of the simulation, so it knows nothing of the simulation tree; an adapter
// fills it from the snapshot. Two regimes are cheap:
//  - short ranges: a uniform grid over north/east (cell about the query range) visits only
//    the nearby cells;
//  - ranges spanning much of the field: sums_within() adds whole cells (or the whole field)
//    from per-cell aggregates (count, sum of positions, sum of velocities per category)
//    whenever the cell's bounding box lies inside the sphere, so means over thousands of
//    neighbours cost O(cells), not O(N).
//
// Promises: the answers are exactly those of a brute-force scan with the test
// |p_j - centre|^2 <= range^2 (inclusive), in a deterministic order (by cell, then by input
// index); build() reuses its buffers, so after the first frames neither build nor queries
// allocate. Not thread-safe to build while querying; concurrent queries are fine.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "aerie/base/vec3.hpp"

namespace aerie::flight {

inline constexpr std::uint32_t kNoNeighbour = std::numeric_limits<std::uint32_t>::max();
// Sides are small integers (0..kMaxSides-1); a player's category is (side, is_uav).
inline constexpr int kMaxSides = 8;
inline constexpr int kCategories = 2 * kMaxSides;

struct NeighbourFilter {
  bool uavs_only = false;
  int side = -1;  // -1: every side

  constexpr bool accepts(std::uint8_t category) const {
    if (uavs_only && (category & 1U) == 0) return false;
    return side < 0 || (category >> 1U) == static_cast<unsigned>(side);
  }
};

struct NeighbourQuery {
  Vec3 centre_ned_m;
  double range_m = 0.0;
  NeighbourFilter filter;
  std::uint32_t exclude = kNoNeighbour;  // input index left out of the answer (usually self)
};

// What sums_within() returns: enough for the means of the neighbours' positions and
// velocities.
struct NeighbourSums {
  std::uint32_t count = 0;
  Vec3 position_sum_ned_m;
  Vec3 velocity_sum_ned_mps;

  Vec3 mean_position_ned_m() const { return count ? position_sum_ned_m / count : Vec3{}; }
  Vec3 mean_velocity_ned_mps() const { return count ? velocity_sum_ned_mps / count : Vec3{}; }
};

// One neighbour handed to for_each_within().
struct Neighbour {
  std::uint32_t index;  // input index
  const Vec3& position_ned_m;
  const Vec3& velocity_ned_mps;
  double distance_squared_m2;
};

// The arrays a frame's index is built from; all the same length. side[i] < kMaxSides.
struct NeighbourInput {
  std::span<const Vec3> positions_ned_m;
  std::span<const Vec3> velocities_ned_mps;
  std::span<const std::uint8_t> is_uav;
  std::span<const std::uint8_t> side;
};

class NeighbourIndex final {
 public:
  // Rebuilds the index. cell_size_m should be about the shortest range that will be asked;
  // the grid grows the cell when the field would need more than about 4 cells per point.
  // Throws std::invalid_argument on mismatched lengths, a side out of range, a non-finite
  // position or a cell size <= 0.
  void build(const NeighbourInput& input, double cell_size_m);

  std::size_t size() const { return positions_.size(); }
  double cell_size_m() const { return cell_m_; }

  // Calls visit(const Neighbour&) for every accepted point within range (not `exclude`).
  template <class Visit>
  void for_each_within(const NeighbourQuery& q, Visit&& visit) const;

  // Count and sums over the same set for_each_within() would visit, from aggregates where a
  // whole cell (or the whole field) is inside the range.
  NeighbourSums sums_within(const NeighbourQuery& q) const;

  // The indices for_each_within() would visit, into `out` (cleared first).
  void collect_within(const NeighbourQuery& q, std::vector<std::uint32_t>& out) const;

  const Vec3& position_ned_m(std::uint32_t i) const { return positions_[i]; }
  const Vec3& velocity_ned_mps(std::uint32_t i) const { return velocities_[i]; }
  std::uint8_t category(std::uint32_t i) const { return categories_[i]; }

 private:
  struct Box {
    Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
    Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity()};
    void add(const Vec3& p);
    bool empty() const { return lo.x > hi.x; }
  };
  // A run of points of one category inside one cell, with their sums.
  struct Run {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
    std::uint8_t category = 0;
    Vec3 position_sum;
    Vec3 velocity_sum;
  };
  struct Cell {
    std::uint32_t first_run = 0;
    std::uint32_t end_run = 0;
    Box box;
  };
  struct CellRange {
    int x0, x1, y0, y1;
    bool empty() const { return x0 > x1 || y0 > y1; }
  };

  CellRange cells_touching(const Vec3& centre, double range_m) const;
  static double farthest_squared(const Box& b, const Vec3& p);
  static double nearest_squared(const Box& b, const Vec3& p);

  double cell_m_ = 1.0;
  double inv_cell_ = 1.0;
  Vec3 origin_;
  int nx_ = 0;
  int ny_ = 0;
  Box field_;
  // Per input index (original order).
  std::vector<Vec3> positions_;
  std::vector<Vec3> velocities_;
  std::vector<std::uint8_t> categories_;
  std::vector<std::uint32_t> keys_;
  std::vector<std::uint32_t> sorted_scratch_;
  // Sorted by (cell, category, input index).
  std::vector<std::uint32_t> order_;
  std::vector<Vec3> sorted_positions_;
  std::vector<Vec3> sorted_velocities_;
  std::vector<std::uint32_t> key_start_;
  std::vector<Run> runs_;
  std::vector<Cell> cells_;
  Run global_[kCategories];
};

template <class Visit>
void NeighbourIndex::for_each_within(const NeighbourQuery& q, Visit&& visit) const {
  const CellRange r = cells_touching(q.centre_ned_m, q.range_m);
  if (r.empty()) return;
  const double r2 = q.range_m * q.range_m;
  for (int iy = r.y0; iy <= r.y1; ++iy) {
    for (int ix = r.x0; ix <= r.x1; ++ix) {
      const Cell& cell = cells_[static_cast<std::size_t>(iy) * nx_ + ix];
      if (cell.first_run == cell.end_run || nearest_squared(cell.box, q.centre_ned_m) > r2) {
        continue;
      }
      for (std::uint32_t ri = cell.first_run; ri < cell.end_run; ++ri) {
        const Run& run = runs_[ri];
        if (!q.filter.accepts(run.category)) continue;
        for (std::uint32_t k = run.begin; k < run.end; ++k) {
          const Vec3 d = sorted_positions_[k] - q.centre_ned_m;
          const double d2 = dot(d, d);
          if (d2 <= r2 && order_[k] != q.exclude) {
            visit(Neighbour{order_[k], sorted_positions_[k], sorted_velocities_[k], d2});
          }
        }
      }
    }
  }
}

}  // namespace aerie::flight
