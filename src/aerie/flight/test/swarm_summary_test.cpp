#include "aerie/flight/swarm_summary.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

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
