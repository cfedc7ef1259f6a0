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
constexpr double kFirstSearch_m = 100.0;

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
  for (std::size_t i = 0; i < n; ++i) {
    const char* reason = nullptr;
    if (f.failed[i]) {
      reason = "flight model failed";
    } else if (f.altitude_agl_m[i] <= 0.0) {
      reason = "ground contact";
    } else if (std::hypot(f.positions_ned_m[i].x, f.positions_ned_m[i].y) >
               settings_.lost_range_m) {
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

void SwarmSummary::separation(const SummaryFrame& f) {
  const std::size_t n = f.ids.size();
  if (n < 2) return;
  flag_uav_.assign(n, 1);
  flag_side_.assign(n, 0);
  index_.build({f.positions_ned_m, f.velocities_ned_mps, flag_uav_, flag_side_}, kFirstSearch_m);
  double best2 = -1.0;
  std::uint32_t ba = 0, bb = 0;
  const double nm2 = settings_.near_miss_m * settings_.near_miss_m;
  conflict_now_.clear();
  // Widen the search until some pair is found: the frame's minimum is then exact, as every
  // pair closer than the range has been seen.
  for (double range = std::max(kFirstSearch_m, settings_.near_miss_m); best2 < 0.0; range *= 4.0) {
    for (std::uint32_t i = 0; i < n; ++i) {
      index_.for_each_within({f.positions_ned_m[i], range, {}, i}, [&](const Neighbour& nb) {
        if (nb.index < i) return;
        if (best2 < 0.0 || nb.distance_squared_m2 < best2) {
          best2 = nb.distance_squared_m2;
          ba = i;
          bb = nb.index;
        }
        if (nb.distance_squared_m2 < nm2)
          conflict_now_.push_back(pair_key(f.ids[i], f.ids[nb.index]));
      });
    }
    if (range > 1e8) break;
    if (best2 < 0.0) conflict_now_.clear();
  }
  for (std::uint64_t key : conflict_now_) {
    if (in_conflict_.insert(key).second) {
      ++near_miss_count_;
      if (near_miss_events_.size() < kEventsKept) {
        const auto a = static_cast<std::int64_t>(key >> 32U);
        const auto b = static_cast<std::int64_t>(key & 0xffffffffU);
        const std::size_t ia =
            static_cast<std::size_t>(std::find(f.ids.begin(), f.ids.end(), a) - f.ids.begin());
        const std::size_t ib =
            static_cast<std::size_t>(std::find(f.ids.begin(), f.ids.end(), b) - f.ids.begin());
        near_miss_events_.push_back(
            {f.time_s, a, b, norm(f.positions_ned_m[ia] - f.positions_ned_m[ib])});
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
  const double d = std::sqrt(best2);
  if (min_sep_m_ < 0.0 || d < min_sep_m_) {
    min_sep_m_ = d;
    min_a_ = std::min(f.ids[ba], f.ids[bb]);
    min_b_ = std::max(f.ids[ba], f.ids[bb]);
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
  auto axis = [&](double v, double o) {
    return std::min(static_cast<std::uint64_t>((v - o) / cell), kMaxAxis);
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
