#include "aerie/flight/neighbour_index.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aerie::flight {

void NeighbourIndex::Box::add(const Vec3& p) {
  lo.x = std::min(lo.x, p.x);
  lo.y = std::min(lo.y, p.y);
  lo.z = std::min(lo.z, p.z);
  hi.x = std::max(hi.x, p.x);
  hi.y = std::max(hi.y, p.y);
  hi.z = std::max(hi.z, p.z);
}

void NeighbourIndex::build(const NeighbourInput& in, double cell_size_m) {
  const std::size_t n = in.positions_ned_m.size();
  if (in.velocities_ned_mps.size() != n || in.is_uav.size() != n || in.side.size() != n) {
    throw std::invalid_argument("NeighbourIndex::build: input arrays differ in length");
  }
  if (!(cell_size_m > 0.0) || !std::isfinite(cell_size_m)) {
    throw std::invalid_argument("NeighbourIndex::build: cell size must be finite and > 0");
  }
  if (n >= kNoNeighbour) throw std::invalid_argument("NeighbourIndex::build: too many points");

  positions_.assign(in.positions_ned_m.begin(), in.positions_ned_m.end());
  velocities_.assign(in.velocities_ned_mps.begin(), in.velocities_ned_mps.end());
  categories_.resize(n);
  field_ = Box{};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = positions_[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw std::invalid_argument("NeighbourIndex::build: non-finite position at index " +
                                  std::to_string(i));
    }
    if (in.side[i] >= kMaxSides) {
      throw std::invalid_argument("NeighbourIndex::build: side out of range at index " +
                                  std::to_string(i));
    }
    categories_[i] = static_cast<std::uint8_t>((in.side[i] << 1U) | (in.is_uav[i] ? 1U : 0U));
    field_.add(p);
  }

  // Grid over north/east: grow the cell while the field needs too many cells (an outlier far
  // away must not blow up the grid).
  cell_m_ = cell_size_m;
  std::size_t cell_count = 0;
  const std::size_t max_cells = 2 * n + 256;
  for (;;) {
    if (n == 0) {
      nx_ = ny_ = 0;
      break;
    }
    const double ex = (field_.hi.x - field_.lo.x) / cell_m_;
    const double ey = (field_.hi.y - field_.lo.y) / cell_m_;
    if (ex + 1.0 < static_cast<double>(max_cells) && ey + 1.0 < static_cast<double>(max_cells)) {
      nx_ = static_cast<int>(ex) + 1;
      ny_ = static_cast<int>(ey) + 1;
      if (static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) <= max_cells) break;
    }
    cell_m_ *= 2.0;
  }
  inv_cell_ = 1.0 / cell_m_;
  origin_ = field_.lo;
  cell_count = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);

  keys_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = positions_[i];
    const int ix = std::min(nx_ - 1, static_cast<int>((p.x - origin_.x) * inv_cell_));
    const int iy = std::min(ny_ - 1, static_cast<int>((p.y - origin_.y) * inv_cell_));
    keys_[i] = static_cast<std::uint32_t>(iy) * static_cast<std::uint32_t>(nx_) +
               static_cast<std::uint32_t>(ix);
  }

  // Two stable counting sorts: by category, then by cell, giving (cell, category, index).
  std::vector<std::uint32_t>& by_cat = sorted_scratch_;
  by_cat.resize(n);
  {
    std::uint32_t start[kCategories + 1] = {};
    for (std::size_t i = 0; i < n; ++i) ++start[categories_[i] + 1];
    for (int c = 0; c < kCategories; ++c) start[c + 1] += start[c];
    for (std::size_t i = 0; i < n; ++i)
      by_cat[start[categories_[i]]++] = static_cast<std::uint32_t>(i);
  }
  key_start_.assign(cell_count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++key_start_[keys_[i] + 1];
  for (std::size_t c = 0; c < cell_count; ++c) key_start_[c + 1] += key_start_[c];
  order_.resize(n);
  for (std::uint32_t i : by_cat) order_[key_start_[keys_[i]]++] = i;
  // key_start_[c] is now the end of cell c, i.e. the start of cell c+1.

  sorted_positions_.resize(n);
  sorted_velocities_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    sorted_positions_[k] = positions_[order_[k]];
    sorted_velocities_[k] = velocities_[order_[k]];
  }

  runs_.clear();
  cells_.assign(cell_count, Cell{});
  for (Run& g : global_) g = Run{};
  for (int c = 0; c < kCategories; ++c) global_[c].category = static_cast<std::uint8_t>(c);
  std::uint32_t k = 0;
  for (std::size_t c = 0; c < cell_count; ++c) {
    Cell& cell = cells_[c];
    cell.first_run = static_cast<std::uint32_t>(runs_.size());
    const std::uint32_t end = key_start_[c];
    while (k < end) {
      Run run;
      run.begin = k;
      run.category = categories_[order_[k]];
      while (k < end && categories_[order_[k]] == run.category) {
        run.position_sum += sorted_positions_[k];
        run.velocity_sum += sorted_velocities_[k];
        cell.box.add(sorted_positions_[k]);
        ++k;
      }
      run.end = k;
      Run& g = global_[run.category];
      g.end += run.end - run.begin;
      g.position_sum += run.position_sum;
      g.velocity_sum += run.velocity_sum;
      runs_.push_back(run);
    }
    cell.end_run = static_cast<std::uint32_t>(runs_.size());
  }
}

NeighbourIndex::CellRange NeighbourIndex::cells_touching(const Vec3& centre, double range_m) const {
  if (nx_ == 0 || !(range_m >= 0.0)) return {0, -1, 0, -1};
  auto lo_cell = [&](double v, double o, int count) {
    const double c = std::floor((v - range_m - o) * inv_cell_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(count)));
  };
  auto hi_cell = [&](double v, double o, int count) {
    const double c = std::floor((v + range_m - o) * inv_cell_);
    return static_cast<int>(std::clamp(c, -1.0, static_cast<double>(count - 1)));
  };
  return {lo_cell(centre.x, origin_.x, nx_), hi_cell(centre.x, origin_.x, nx_),
          lo_cell(centre.y, origin_.y, ny_), hi_cell(centre.y, origin_.y, ny_)};
}

double NeighbourIndex::farthest_squared(const Box& b, const Vec3& p) {
  const double dx = std::max(std::abs(p.x - b.lo.x), std::abs(p.x - b.hi.x));
  const double dy = std::max(std::abs(p.y - b.lo.y), std::abs(p.y - b.hi.y));
  const double dz = std::max(std::abs(p.z - b.lo.z), std::abs(p.z - b.hi.z));
  return dx * dx + dy * dy + dz * dz;
}

double NeighbourIndex::nearest_squared(const Box& b, const Vec3& p) {
  const double dx = std::max({0.0, b.lo.x - p.x, p.x - b.hi.x});
  const double dy = std::max({0.0, b.lo.y - p.y, p.y - b.hi.y});
  const double dz = std::max({0.0, b.lo.z - p.z, p.z - b.hi.z});
  return dx * dx + dy * dy + dz * dz;
}

NeighbourSums NeighbourIndex::sums_within(const NeighbourQuery& q) const {
  NeighbourSums s;
  if (positions_.empty() || !(q.range_m >= 0.0)) return s;
  const double r2 = q.range_m * q.range_m;
  auto add_run = [&](const Run& run) {
    s.count += run.end - run.begin;
    s.position_sum_ned_m += run.position_sum;
    s.velocity_sum_ned_mps += run.velocity_sum;
  };
  if (farthest_squared(field_, q.centre_ned_m) <= r2) {
    // The whole field is in range: O(categories).
    for (const Run& g : global_) {
      if (q.filter.accepts(g.category)) add_run(g);
    }
  } else {
    const CellRange r = cells_touching(q.centre_ned_m, q.range_m);
    for (int iy = r.y0; iy <= r.y1; ++iy) {
      for (int ix = r.x0; ix <= r.x1; ++ix) {
        const Cell& cell = cells_[static_cast<std::size_t>(iy) * nx_ + ix];
        if (cell.first_run == cell.end_run || nearest_squared(cell.box, q.centre_ned_m) > r2) {
          continue;
        }
        const bool inside = farthest_squared(cell.box, q.centre_ned_m) <= r2;
        for (std::uint32_t ri = cell.first_run; ri < cell.end_run; ++ri) {
          const Run& run = runs_[ri];
          if (!q.filter.accepts(run.category)) continue;
          if (inside) {
            add_run(run);
            continue;
          }
          for (std::uint32_t k = run.begin; k < run.end; ++k) {
            const Vec3 d = sorted_positions_[k] - q.centre_ned_m;
            if (dot(d, d) <= r2) {
              ++s.count;
              s.position_sum_ned_m += sorted_positions_[k];
              s.velocity_sum_ned_mps += sorted_velocities_[k];
            }
          }
        }
      }
    }
  }
  // The excluded point was counted if it passes the filter and the range test.
  if (q.exclude < positions_.size() && q.filter.accepts(categories_[q.exclude])) {
    const Vec3 d = positions_[q.exclude] - q.centre_ned_m;
    if (dot(d, d) <= r2) {
      --s.count;
      s.position_sum_ned_m -= positions_[q.exclude];
      s.velocity_sum_ned_mps -= velocities_[q.exclude];
    }
  }
  return s;
}

void NeighbourIndex::collect_within(const NeighbourQuery& q,
                                    std::vector<std::uint32_t>& out) const {
  out.clear();
  for_each_within(q, [&](const Neighbour& nb) { out.push_back(nb.index); });
}

}  // namespace aerie::flight
