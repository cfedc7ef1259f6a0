#include "aerie/flight/swarm_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

namespace aerie::flight {
namespace {

constexpr std::size_t kEventsKept = 20;

std::uint64_t pair_key(std::int64_t a, std::int64_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32U) ^ static_cast<std::uint64_t>(b & 0xffffffff);
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

bool unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a == b) return false;
  parent[std::max(a, b)] = std::min(a, b);
  return true;
}

}  // namespace

void SummaryFrame::clear() {
  resize(0);
}

void SummaryFrame::resize(std::size_t n) {
  ids.resize(n);
  positions_ned_m.resize(n);
  velocities_ned_mps.resize(n);
  altitude_agl_m.resize(n);
  swarming.resize(n);
  failed.resize(n);
}

SwarmSummary::SwarmSummary(SummarySettings settings) : settings_(settings) {}

void SwarmSummary::observe(const SummaryFrame& f) {
  const std::size_t n = f.ids.size();
  ++frames_;
  if (frames_ == 1) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!f.swarming[i]) navigator_ids_.push_back(f.ids[i]);
    }
    swarm_size_ = static_cast<std::size_t>(std::count(f.swarming.begin(), f.swarming.end(), 1));
  }
  // hypot only near the lost range: well inside it, x^2 + y^2 (a few ulps off) settles it.
  const double inside = settings_.lost_range_m * (1.0 - 1e-6);
  const double inside2 = inside * inside;
  for (std::size_t i = 0; i < n; ++i) {
    const char* reason = nullptr;
    const Vec3& p = f.positions_ned_m[i];
    if (f.failed[i]) {
      reason = "flight model failed";
    } else if (f.altitude_agl_m[i] <= 0.0) {
      reason = "ground contact";
    } else if (!(p.x * p.x + p.y * p.y <= inside2) &&
               std::hypot(p.x, p.y) > settings_.lost_range_m) {
      reason = "beyond the lost range";
    }
    if (reason != nullptr && lost_ids_.insert(f.ids[i]).second) {
      lost_.push_back({f.time_s, f.ids[i], reason});
    }
  }
  separation(f);
  if (f.time_s + 1e-9 >= next_sample_s_) {
    sample(f);
    next_sample_s_ += settings_.sample_period_s;
    if (next_sample_s_ <= f.time_s) next_sample_s_ = f.time_s + settings_.sample_period_s;
  }
}

SwarmSummary::ClosePair SwarmSummary::scan_pairs(const SummaryFrame& f, double range_m) {
  // Stripes along north a little wider than the range, so that every pair within range lies
  // in one stripe or two neighbouring ones. Sorted by stripe (a counting sort), stripe s and
  // s+1 are contiguous: each point is checked against the points after it up to the end of
  // the next stripe, one short loop of predictable branches (a 2-D grid visits many cells
  // holding zero or one point, and pays a mispredicted branch for each). Each pair is seen
  // once. There are at most about 2 stripes per point: beyond that the stripe index wraps
  // around (modulo the count), so a far outlier shares a stripe with distant points, which
  // the distance test drops, instead of stretching the stripes. Cost: O(N + stripes) plus
  // about 1.5 x (points per stripe) checks per point.
  const std::size_t m = finite_.size();
  const bool unbounded = !(range_m < 1e9);  // the last resort: one stripe, every pair
  const double inv_width = unbounded ? 0.0 : 1.0 / (range_m * (1.0 + 1e-6));
  const double r2 = unbounded ? std::numeric_limits<double>::infinity() : range_m * range_m;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::uint32_t i : finite_) {
    lo = std::min(lo, f.positions_ned_m[i].x);
    hi = std::max(hi, f.positions_ned_m[i].x);
  }
  const std::int64_t most = 2 * static_cast<std::int64_t>(m) + 16;
  const double span = (hi - lo) * inv_width;  // may overflow to inf: then it wraps
  const bool wrap = !(span < static_cast<double>(most - 1));
  const std::int64_t stripes = wrap ? most : static_cast<std::int64_t>(span) + 1;
  scan_stripe_.resize(m);
  stripe_start_.assign(static_cast<std::size_t>(stripes) + 1, 0);
  for (std::size_t k = 0; k < m; ++k) {
    const double x = std::min((f.positions_ned_m[finite_[k]].x - lo) * inv_width, 1e15);
    auto s = static_cast<std::int64_t>(x);
    if (s >= stripes) s %= stripes;
    scan_stripe_[k] = static_cast<std::uint32_t>(s);
    ++stripe_start_[static_cast<std::size_t>(s) + 1];
  }
  for (std::size_t s = 0; s < static_cast<std::size_t>(stripes); ++s) {
    stripe_start_[s + 1] += stripe_start_[s];
  }
  scan_order_.resize(m);
  scan_pos_.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t slot = stripe_start_[scan_stripe_[k]]++;
    scan_order_[slot] = finite_[k];
    scan_pos_[slot] = f.positions_ned_m[finite_[k]];
  }
  // stripe_start_[s] is now the end of stripe s, the start of stripe s+1.

  ClosePair best;
  const double nm2 = settings_.near_miss_m * settings_.near_miss_m;
  // Rare (pairs within range): out of the scan loop, which stays a few flops per candidate.
  auto record = [&](std::uint32_t k, std::uint32_t l, double d2) {
    const std::uint32_t a = std::min(scan_order_[k], scan_order_[l]);
    const std::uint32_t b = std::max(scan_order_[k], scan_order_[l]);
    if (best.d2 < 0.0 || d2 < best.d2 ||
        (d2 == best.d2 && std::pair(a, b) < std::pair(best.a, best.b))) {
      best = {d2, a, b};
    }
    if (d2 < nm2) close_now_.emplace_back(a, b);
  };
  const Vec3* pos = scan_pos_.data();
  auto scan = [&](std::uint32_t k, std::uint32_t from, std::uint32_t to) {
    const Vec3 p = pos[k];
    for (std::uint32_t l = from; l < to; ++l) {
      const Vec3 d = pos[l] - p;
      const double d2 = dot(d, d);
      if (d2 <= r2) [[unlikely]] {
        record(k, l, d2);
      }
    }
  };
  std::uint32_t begin = 0;
  for (std::size_t s = 0; s < static_cast<std::size_t>(stripes); ++s) {
    const std::uint32_t end = stripe_start_[s];
    const bool last = s + 1 == static_cast<std::size_t>(stripes);
    const std::uint32_t reach = last ? end : stripe_start_[s + 1];
    for (std::uint32_t k = begin; k < end; ++k) scan(k, k + 1, reach);
    if (last && wrap) {  // the next stripe of the last is the first (stripes >= 3)
      for (std::uint32_t k = begin; k < end; ++k) scan(k, 0, stripe_start_[0]);
    }
    begin = end;
  }
  return best;
}

void SwarmSummary::separation(const SummaryFrame& f) {
  const std::size_t n = f.ids.size();
  finite_.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3& p = f.positions_ned_m[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) finite_.push_back(i);
  }
  conflict_now_.clear();
  if (finite_.size() < 2) return;
  // Widen the search until some pair is found: the frame's minimum is then exact, as every
  // pair closer than the range has been seen (and so has every near miss: range >= near_miss).
  ClosePair best;
  for (double range = std::max(settings_.near_miss_m, search_hint_m_);; range *= 2.0) {
    close_now_.clear();
    best = scan_pairs(f, range);
    if (best.d2 >= 0.0) break;
  }
  // The brute-force order (a, then b), so that the events kept are the same whatever the grid.
  std::sort(close_now_.begin(), close_now_.end());
  for (const auto& [ia, ib] : close_now_) {
    const std::uint64_t key = pair_key(f.ids[ia], f.ids[ib]);
    conflict_now_.push_back(key);
    if (in_conflict_.insert(key).second) {
      ++near_miss_count_;
      if (near_miss_events_.size() < kEventsKept) {
        const bool a_first = f.ids[ia] <= f.ids[ib];
        near_miss_events_.push_back({f.time_s, a_first ? f.ids[ia] : f.ids[ib],
                                     a_first ? f.ids[ib] : f.ids[ia],
                                     norm(f.positions_ned_m[ia] - f.positions_ned_m[ib])});
      }
    }
  }
  // Pairs no longer in conflict may count again later.
  if (!in_conflict_.empty()) {
    std::sort(conflict_now_.begin(), conflict_now_.end());
    for (auto it = in_conflict_.begin(); it != in_conflict_.end();) {
      if (!std::binary_search(conflict_now_.begin(), conflict_now_.end(), *it)) {
        it = in_conflict_.erase(it);
      } else {
        ++it;
      }
    }
  }
  const double d = std::sqrt(best.d2);
  search_hint_m_ = d * 1.25 + 1.0;
  if (min_sep_m_ < 0.0 || d < min_sep_m_) {
    min_sep_m_ = d;
    min_a_ = std::min(f.ids[best.a], f.ids[best.b]);
    min_b_ = std::max(f.ids[best.a], f.ids[best.b]);
    min_sep_time_s_ = f.time_s;
  }
}

void SwarmSummary::sample(const SummaryFrame& f) {
  swarm_pos_.clear();
  swarm_vel_.clear();
  for (std::size_t i = 0; i < f.ids.size(); ++i) {
    if (f.swarming[i] && !lost_ids_.contains(f.ids[i])) {
      swarm_pos_.push_back(f.positions_ned_m[i]);
      swarm_vel_.push_back(f.velocities_ned_mps[i]);
    }
  }
  SummarySample s;
  s.time_s = f.time_s;
  if (!swarm_pos_.empty()) {
    for (const Vec3& p : swarm_pos_) s.centroid_ned_m += p;
    s.centroid_ned_m /= static_cast<double>(swarm_pos_.size());
    double sum2 = 0.0;
    for (const Vec3& p : swarm_pos_) sum2 += norm_squared(p - s.centroid_ned_m);
    s.swarm_radius_m = std::sqrt(sum2 / static_cast<double>(swarm_pos_.size()));
    double alt2 = 0.0;
    for (const Vec3& p : swarm_pos_)
      alt2 += (p.z - s.centroid_ned_m.z) * (p.z - s.centroid_ned_m.z);
    s.altitude_spread_m = std::sqrt(alt2 / static_cast<double>(swarm_pos_.size()));
    s.groups = count_groups(f);
  }
  for (std::int64_t id : navigator_ids_) {
    const auto it = std::find(f.ids.begin(), f.ids.end(), id);
    s.navigator_distance_m.push_back(
        it == f.ids.end() || swarm_pos_.empty()
            ? -1.0
            : norm(f.positions_ned_m[static_cast<std::size_t>(it - f.ids.begin())] -
                   s.centroid_ned_m));
  }
  samples_.push_back(std::move(s));
}

int SwarmSummary::count_groups(const SummaryFrame& /*f*/) {
  // A 3-D grid whose cell diagonal is below the link distance: every pair inside one cell is
  // linked, so a cell is one component at once, and two cells (at most two cells apart per
  // axis) need a pair scan only while they are not yet in one component. A dense swarm
  // costs O(cells), not O(pairs).
  const std::size_t n = swarm_pos_.size();
  parent_.resize(n);
  std::iota(parent_.begin(), parent_.end(), 0U);
  const double link = settings_.group_link_m;
  const double link2 = link * link;
  const double cell = link / std::sqrt(3.0) * 0.999;
  Vec3 lo = swarm_pos_[0];
  for (const Vec3& p : swarm_pos_) {
    lo.x = std::min(lo.x, p.x);
    lo.y = std::min(lo.y, p.y);
    lo.z = std::min(lo.z, p.z);
  }
  constexpr std::uint64_t kMaxAxis = (1U << 20U) - 1;
  // NaN (a position that takes no part) and far-off positions go to the last cell; casting
  // them to an integer would be undefined behaviour (clang's UBSan: float-cast-overflow).
  auto axis = [&](double v, double o) {
    const double c = (v - o) / cell;
    return c < static_cast<double>(kMaxAxis) ? static_cast<std::uint64_t>(c) : kMaxAxis;
  };
  keyed_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec3& p = swarm_pos_[i];
    keyed_[i] = {(axis(p.x, lo.x) << 42U) | (axis(p.y, lo.y) << 21U) | axis(p.z, lo.z), i};
  }
  std::sort(keyed_.begin(), keyed_.end());
  cell_begin_.clear();
  for (std::uint32_t k = 0; k < n; ++k) {
    if (k == 0 || keyed_[k].first != keyed_[k - 1].first) {
      cell_begin_.push_back(k);
    } else {
      unite(parent_, keyed_[cell_begin_.back()].second, keyed_[k].second);
    }
  }
  const std::size_t cells = cell_begin_.size();
  cell_begin_.push_back(static_cast<std::uint32_t>(n));
  auto cell_of = [&](std::uint64_t key) -> std::ptrdiff_t {
    std::size_t a = 0, b = cells;
    while (a < b) {
      const std::size_t m = (a + b) / 2;
      if (keyed_[cell_begin_[m]].first < key) {
        a = m + 1;
      } else {
        b = m;
      }
    }
    return a < cells && keyed_[cell_begin_[a]].first == key ? static_cast<std::ptrdiff_t>(a) : -1;
  };
  for (std::size_t c = 0; c < cells; ++c) {
    const std::uint64_t key = keyed_[cell_begin_[c]].first;
    const auto cx = static_cast<std::int64_t>(key >> 42U);
    const auto cy = static_cast<std::int64_t>((key >> 21U) & kMaxAxis);
    const auto cz = static_cast<std::int64_t>(key & kMaxAxis);
    for (std::int64_t dx = -2; dx <= 2; ++dx) {
      for (std::int64_t dy = -2; dy <= 2; ++dy) {
        for (std::int64_t dz = -2; dz <= 2; ++dz) {
          const std::int64_t x = cx + dx, y = cy + dy, z = cz + dz;
          if (x < 0 || y < 0 || z < 0 || x > static_cast<std::int64_t>(kMaxAxis) ||
              y > static_cast<std::int64_t>(kMaxAxis) || z > static_cast<std::int64_t>(kMaxAxis)) {
            continue;
          }
          const std::uint64_t other = (static_cast<std::uint64_t>(x) << 42U) |
                                      (static_cast<std::uint64_t>(y) << 21U) |
                                      static_cast<std::uint64_t>(z);
          if (other <= key) continue;
          const std::ptrdiff_t o = cell_of(other);
          if (o < 0) continue;
          const auto oc = static_cast<std::size_t>(o);
          bool linked = find_root(parent_, keyed_[cell_begin_[c]].second) ==
                        find_root(parent_, keyed_[cell_begin_[oc]].second);
          for (std::uint32_t i = cell_begin_[c]; !linked && i < cell_begin_[c + 1]; ++i) {
            for (std::uint32_t j = cell_begin_[oc]; j < cell_begin_[oc + 1]; ++j) {
              if (norm_squared(swarm_pos_[keyed_[i].second] - swarm_pos_[keyed_[j].second]) <=
                  link2) {
                unite(parent_, keyed_[i].second, keyed_[j].second);
                linked = true;
                break;
              }
            }
          }
        }
      }
    }
  }
  int groups = 0;
  for (std::uint32_t i = 0; i < n; ++i) groups += find_root(parent_, i) == i ? 1 : 0;
  return groups;
}

nlohmann::json SwarmSummary::to_json() const {
  nlohmann::json j;
  j["frames"] = frames_;
  j["settings"] = {{"near_miss_m", settings_.near_miss_m},
                   {"group_link_m", settings_.group_link_m},
                   {"lost_range_m", settings_.lost_range_m},
                   {"sample_period_s", settings_.sample_period_s}};
  j["swarm_size"] = swarm_size_;
  j["navigators"] = navigator_ids_;
  if (min_sep_m_ >= 0.0) {
    j["min_separation"] = {
        {"distance_m", min_sep_m_}, {"pair", {min_a_, min_b_}}, {"time_s", min_sep_time_s_}};
  } else {
    j["min_separation"] = nullptr;
  }
  j["near_misses"] = {{"count", near_miss_count_}, {"events", nlohmann::json::array()}};
  for (const Event& e : near_miss_events_) {
    j["near_misses"]["events"].push_back(
        {{"time_s", e.time_s}, {"pair", {e.a, e.b}}, {"distance_m", e.distance_m}});
  }
  j["lost"] = {{"count", lost_.size()}, {"uavs", nlohmann::json::array()}};
  for (const Loss& l : lost_) {
    j["lost"]["uavs"].push_back({{"id", l.id}, {"time_s", l.time_s}, {"reason", l.reason}});
  }
  nlohmann::json series = nlohmann::json::array();
  for (const SummarySample& s : samples_) {
    series.push_back(
        {{"time_s", s.time_s},
         {"swarm_radius_m", s.swarm_radius_m},
         {"groups", s.groups},
         {"altitude_spread_m", s.altitude_spread_m},
         {"centroid_ned_m", {s.centroid_ned_m.x, s.centroid_ned_m.y, s.centroid_ned_m.z}},
         {"navigator_distance_m", s.navigator_distance_m}});
  }
  j["samples"] = std::move(series);
  if (!samples_.empty()) {
    j["swarm_radius_m"] = {{"start", samples_.front().swarm_radius_m},
                           {"end", samples_.back().swarm_radius_m}};
    j["groups_end"] = samples_.back().groups;
  }
  return j;
}

std::vector<std::pair<std::string, double>> SwarmSummary::metrics() const {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::pair<std::string, double>> m;
  const bool pair = min_sep_m_ >= 0.0;
  m.emplace_back("swarm_size", static_cast<double>(swarm_size_));
  m.emplace_back("frames", static_cast<double>(frames_));
  m.emplace_back("min_separation_m", pair ? min_sep_m_ : kNone);
  m.emplace_back("min_separation_time_s", pair ? min_sep_time_s_ : kNone);
  m.emplace_back("min_separation_uav_a", pair ? static_cast<double>(min_a_) : kNone);
  m.emplace_back("min_separation_uav_b", pair ? static_cast<double>(min_b_) : kNone);
  m.emplace_back("near_misses", static_cast<double>(near_miss_count_));
  m.emplace_back("uavs_lost", static_cast<double>(lost_.size()));
  const SummarySample* first = samples_.empty() ? nullptr : &samples_.front();
  const SummarySample* last = samples_.empty() ? nullptr : &samples_.back();
  m.emplace_back("radius_start_m", first ? first->swarm_radius_m : kNone);
  m.emplace_back("radius_end_m", last ? last->swarm_radius_m : kNone);
  m.emplace_back("groups_start", first ? first->groups : kNone);
  m.emplace_back("groups_end", last ? last->groups : kNone);
  // Converged: one group from this sample to the end of the run.
  double converge = kNone;
  for (auto it = samples_.rbegin(); it != samples_.rend() && it->groups == 1; ++it) {
    converge = it->time_s;
  }
  m.emplace_back("converge_time_s", converge);
  m.emplace_back("altitude_spread_end_m", last ? last->altitude_spread_m : kNone);
  double max_spread = last ? 0.0 : kNone;
  for (const SummarySample& s : samples_) max_spread = std::max(max_spread, s.altitude_spread_m);
  m.emplace_back("altitude_spread_max_m", max_spread);
  for (std::size_t k = 0; k < navigator_ids_.size(); ++k) {
    // Mean over the run of the centroid's distance to navigator k, and at the end.
    double sum = 0.0;
    std::size_t n = 0;
    for (const SummarySample& s : samples_) {
      if (k < s.navigator_distance_m.size() && s.navigator_distance_m[k] >= 0.0) {
        sum += s.navigator_distance_m[k];
        ++n;
      }
    }
    const std::string id = std::to_string(navigator_ids_[k]);
    const double end = last != nullptr && k < last->navigator_distance_m.size() &&
                               last->navigator_distance_m[k] >= 0.0
                           ? last->navigator_distance_m[k]
                           : kNone;
    m.emplace_back("navigator_" + id + "_distance_end_m", end);
    m.emplace_back("navigator_" + id + "_distance_mean_m",
                   n > 0 ? sum / static_cast<double>(n) : kNone);
  }
  return m;
}

std::string SwarmSummary::to_text() const {
  std::ostringstream o;
  char buf[256];
  o << "swarm summary: " << frames_ << " frames, " << swarm_size_ << " swarming UAVs, "
    << navigator_ids_.size() << " navigators\n";
  if (min_sep_m_ >= 0.0) {
    std::snprintf(buf, sizeof buf,
                  "  min separation %.1f m between UAV %lld and %lld at t=%.2f s\n", min_sep_m_,
                  static_cast<long long>(min_a_), static_cast<long long>(min_b_), min_sep_time_s_);
    o << buf;
  }
  std::snprintf(buf, sizeof buf, "  near misses (< %.1f m): %zu\n", settings_.near_miss_m,
                near_miss_count_);
  o << buf;
  if (!samples_.empty()) {
    const SummarySample& a = samples_.front();
    const SummarySample& b = samples_.back();
    std::snprintf(buf, sizeof buf,
                  "  swarm radius %.0f m at t=%.0f s -> %.0f m at t=%.0f s; groups %d -> %d\n",
                  a.swarm_radius_m, a.time_s, b.swarm_radius_m, b.time_s, a.groups, b.groups);
    o << buf;
    for (std::size_t k = 0; k < navigator_ids_.size() && k < b.navigator_distance_m.size(); ++k) {
      std::snprintf(buf, sizeof buf, "  centroid to navigator %lld: %.0f m\n",
                    static_cast<long long>(navigator_ids_[k]), b.navigator_distance_m[k]);
      o << buf;
    }
  }
  std::snprintf(buf, sizeof buf, "  UAVs lost: %zu\n", lost_.size());
  o << buf;
  for (std::size_t k = 0; k < lost_.size() && k < 10; ++k) {
    std::snprintf(buf, sizeof buf, "    UAV %lld at t=%.2f s: %s\n",
                  static_cast<long long>(lost_[k].id), lost_[k].time_s, lost_[k].reason.c_str());
    o << buf;
  }
  return o.str();
}

}  // namespace aerie::flight
