#include "aerie/flight/swarm_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <utility>

namespace aerie::flight {
namespace {

SummaryFrame frame_of(const std::vector<Vec3>& pos, double t) {
  SummaryFrame f;
  f.resize(pos.size());
  f.time_s = t;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    f.ids[i] = static_cast<std::int64_t>(i + 1);
    f.positions_ned_m[i] = pos[i];
    f.altitude_agl_m[i] = 4000.0;
    f.swarming[i] = 1;
  }
  return f;
}

int brute_groups(const std::vector<Vec3>& p, double link) {
  std::vector<int> comp(p.size());
  std::iota(comp.begin(), comp.end(), 0);
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = 0; j < p.size(); ++j)
        if (norm(p[i] - p[j]) <= link && comp[j] > comp[i]) {
          comp[j] = comp[i];
          changed = true;
        }
  }
  std::sort(comp.begin(), comp.end());
  return static_cast<int>(std::unique(comp.begin(), comp.end()) - comp.begin());
}

TEST(SwarmSummary, MinimumSeparationIsExactAndNamesThePair) {
  SwarmSummary s;
  // Far apart: the search must widen beyond its first range to find the pair.
  s.observe(frame_of({{0, 0, 0}, {5000, 0, 0}, {0, 7000, 0}}, 0.0));
  EXPECT_DOUBLE_EQ(s.min_separation_m(), 5000.0);
  EXPECT_EQ(s.min_pair_a(), 1);
  EXPECT_EQ(s.min_pair_b(), 2);
  s.observe(frame_of({{0, 0, 0}, {5000, 0, 0}, {0, 30, 40}}, 0.02));
  EXPECT_DOUBLE_EQ(s.min_separation_m(), 50.0);
  EXPECT_EQ(s.min_pair_b(), 3);
  EXPECT_DOUBLE_EQ(s.min_separation_time_s(), 0.02);
  EXPECT_EQ(s.near_misses(), 0U);
}

TEST(SwarmSummary, NearMissCountsEachEncounterOnce) {
  SwarmSummary s;
  s.observe(frame_of({{0, 0, 0}, {5, 0, 0}}, 0.0));    // encounter 1 starts
  s.observe(frame_of({{0, 0, 0}, {3, 0, 0}}, 0.02));   // same encounter
  s.observe(frame_of({{0, 0, 0}, {50, 0, 0}}, 0.04));  // separated
  s.observe(frame_of({{0, 0, 0}, {9, 0, 0}}, 0.06));   // encounter 2
  EXPECT_EQ(s.near_misses(), 2U);
  EXPECT_DOUBLE_EQ(s.min_separation_m(), 3.0);
  EXPECT_EQ(s.to_json()["near_misses"]["events"].size(), 2U);
}

TEST(SwarmSummary, GroupsMatchBruteForce) {
  for (unsigned seed : {1U, 2U, 3U}) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> h(-15000, 15000), z(-300, 300);
    std::vector<Vec3> pos;
    pos.reserve(400);
    for (int i = 0; i < 400; ++i) pos.push_back({h(rng), h(rng), z(rng)});
    for (double link : {500.0, 2000.0}) {
      SummarySettings set;
      set.group_link_m = link;
      set.lost_range_m = 1e9;
      SwarmSummary s(set);
      s.observe(frame_of(pos, 0.0));
      ASSERT_EQ(s.samples().size(), 1U);
      EXPECT_EQ(s.samples()[0].groups, brute_groups(pos, link)) << seed << " " << link;
    }
  }
}

// The separation part of the summary by brute force over every pair i < j of a frame: the
// reference the grid search must match exactly (value, pair, time, near misses, events).
struct BruteSeparation {
  double near_miss_m = 10.0;
  double min_m = -1.0;
  std::int64_t a = -1, b = -1;
  double time_s = 0.0;
  std::size_t near_misses = 0;
  std::set<std::pair<std::int64_t, std::int64_t>> in_conflict;
  nlohmann::json events = nlohmann::json::array();

  void observe(const SummaryFrame& f) {
    const auto& p = f.positions_ned_m;
    auto finite = [](const Vec3& v) {
      return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    double best = -1.0;
    std::size_t bi = 0, bj = 0;
    std::set<std::pair<std::int64_t, std::int64_t>> now;
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        if (!finite(p[i]) || !finite(p[j])) continue;
        const double d2 = norm_squared(p[j] - p[i]);
        if (best < 0.0 || d2 < best) {
          best = d2;
          bi = i;
          bj = j;
        }
        if (d2 < near_miss_m * near_miss_m) {
          const auto key = std::minmax(f.ids[i], f.ids[j]);
          now.insert(key);
          if (!in_conflict.contains(key)) {
            ++near_misses;
            if (events.size() < 20) {
              events.push_back({{"time_s", f.time_s},
                                {"pair", {key.first, key.second}},
                                {"distance_m", norm(p[i] - p[j])}});
            }
          }
        }
      }
    }
    if (best < 0.0) return;
    in_conflict = now;
    if (min_m < 0.0 || std::sqrt(best) < min_m) {
      min_m = std::sqrt(best);
      std::tie(a, b) = std::minmax(f.ids[bi], f.ids[bj]);
      time_s = f.time_s;
    }
  }
};

// Random frames of a few kinds, each run as a short flight (small random moves, so that
// encounters begin and end), against the brute force after every frame.
TEST(SwarmSummary, SeparationMatchesBruteForce) {
  enum Kind { Dense, Lattice, Sparse, Outlier, Coincident };
  for (Kind kind : {Dense, Lattice, Sparse, Outlier, Coincident}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      std::mt19937_64 rng(seed * 7919U + static_cast<unsigned>(kind));
      std::uniform_real_distribution<double> u(0.0, 1.0);
      const std::size_t n = kind == Sparse ? 12 : 160;
      std::vector<Vec3> pos(n);
      for (Vec3& q : pos) {
        switch (kind) {
          case Dense:  // many pairs under 10 m, some exactly equal distances by chance only
            q = {200.0 * u(rng), 200.0 * u(rng), 40.0 * u(rng)};
            break;
          case Lattice:  // multiples of 5 m: exact ties, pairs at exactly 10 m and 5 m
          case Coincident:
            q = {5.0 * std::floor(12.0 * u(rng)), 5.0 * std::floor(12.0 * u(rng)),
                 5.0 * std::floor(3.0 * u(rng))};
            break;
          case Sparse:  // the nearest pair is kilometres apart: the search widens
            q = {50000.0 * u(rng), 50000.0 * u(rng), 1000.0 * u(rng)};
            break;
          case Outlier:  // a cluster and far points: the stripes wrap around
            q = {300.0 * u(rng), 300.0 * u(rng), 30.0 * u(rng)};
            break;
        }
      }
      if (kind == Outlier) {
        pos[0] = {1.0e7, -3.0e6, 0.0};
        pos[1] = {-2.5e5, 4.0e4, 100.0};
        pos[2] = {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};  // takes no part
      }
      if (kind == Coincident) pos[5] = pos[4];  // distance 0
      SummaryFrame f = frame_of(pos, 0.0);
      // Ids not in index order, so that "the pair" and the tie-break by index differ.
      std::vector<std::int64_t> ids(n);
      std::iota(ids.begin(), ids.end(), 1000);
      std::shuffle(ids.begin(), ids.end(), rng);
      f.ids = ids;
      SwarmSummary s;
      BruteSeparation ref;
      for (int frame = 0; frame < 30; ++frame) {
        f.time_s = 0.02 * frame;
        s.observe(f);
        ref.observe(f);
        ASSERT_EQ(s.min_separation_m(), ref.min_m) << kind << " " << seed << " " << frame;
        ASSERT_EQ(s.min_pair_a(), ref.a) << kind << " " << seed << " " << frame;
        ASSERT_EQ(s.min_pair_b(), ref.b) << kind << " " << seed << " " << frame;
        ASSERT_EQ(s.min_separation_time_s(), ref.time_s);
        ASSERT_EQ(s.near_misses(), ref.near_misses) << kind << " " << seed << " " << frame;
        for (std::size_t i = 3; i < n; ++i) {
          const double step = kind == Lattice || kind == Coincident ? 5.0 : 3.0;
          // Lattice moves stay on the lattice (ties again); others drift a few metres.
          const double dx = u(rng) < 0.2 ? step * (u(rng) < 0.5 ? -1.0 : 1.0) : 0.0;
          f.positions_ned_m[i].x += kind == Lattice || kind == Coincident ? dx : dx * u(rng);
        }
      }
      EXPECT_EQ(s.to_json()["near_misses"]["events"], ref.events) << kind << " " << seed;
      if (kind == Dense || kind == Lattice) {
        EXPECT_GT(ref.near_misses, 0U);
      }
    }
  }
}

// The search's stripes wrap around when the field is wide (about 2 stripes per UAV, 10 m at
// first): with 4 UAVs, 24 stripes of 10 m, so UAVs at 2399.8 and 2400.2 stripe widths from the
// westmost one sit in the last stripe and the first, which the search must also compare.
// The search's stripes wrap around when the field is wide (about 2 stripes per UAV, 10 m at
// first): with 6 UAVs, 28 stripes of 10 m, so UAVs 3 and 4, at 2799.8 and 2800.2 stripe
// widths from the westmost one, sit in the last stripe and the first, which the search must
// compare too: the pair 5-6 in between, 8 m apart, would otherwise pass for the closest.
TEST(SwarmSummary, SeparationAcrossTheStripeWrap) {
  const double period = 28 * 10.0 * (1.0 + 1e-6);
  SwarmSummary s;
  s.observe(frame_of({{0, 0, 0},
                      {1.0e6, 0, 0},
                      {100 * period - 2, 50, 0},
                      {100 * period + 2, 50, 0},
                      {500, 0, 0},
                      {500, 8, 0}},
                     0.0));
  EXPECT_DOUBLE_EQ(s.min_separation_m(), 4.0);
  EXPECT_EQ(s.min_pair_a(), 3);
  EXPECT_EQ(s.min_pair_b(), 4);
  EXPECT_EQ(s.near_misses(), 2U);
}

TEST(SwarmSummary, RadiusNavigatorsAndLosses) {
  SwarmSummary s;
  SummaryFrame f = frame_of({{100, 0, 0}, {-100, 0, 0}, {0, 300, 0}, {0, 0, 0}}, 0.0);
  f.swarming[2] = 0;           // navigator id 3
  f.altitude_agl_m[3] = -0.1;  // id 4 crashed
  s.observe(f);
  ASSERT_EQ(s.samples().size(), 1U);
  // Swarm = ids 1, 2, 4 minus the lost id 4: centroid (0,0,0), radius 100.
  EXPECT_DOUBLE_EQ(s.samples()[0].swarm_radius_m, 100.0);
  EXPECT_EQ(s.samples()[0].groups, 1);
  ASSERT_EQ(s.navigator_ids(), std::vector<std::int64_t>{3});
  EXPECT_DOUBLE_EQ(s.samples()[0].navigator_distance_m[0], 300.0);
  EXPECT_EQ(s.lost(), 1U);
  f.time_s = 0.5;  // before the next sample; the far UAV is lost at once
  f.positions_ned_m[0] = {25000, 0, 0};
  s.observe(f);
  EXPECT_EQ(s.lost(), 2U);
  EXPECT_EQ(s.samples().size(), 1U);
  const auto j = s.to_json();
  EXPECT_EQ(j["lost"]["uavs"][1]["reason"], "beyond the lost range");
  EXPECT_NE(s.to_text().find("UAVs lost: 2"), std::string::npos);
}

}  // namespace
}  // namespace aerie::flight
