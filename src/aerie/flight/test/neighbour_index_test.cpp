#include "aerie/flight/neighbour_index.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace aerie::flight {
namespace {

struct Swarm {
  std::vector<Vec3> pos, vel;
  std::vector<std::uint8_t> uav, side;
  NeighbourInput input() const { return {pos, vel, uav, side}; }
};

Swarm random_swarm(unsigned seed, std::size_t n, double half_width_m, double half_height_m) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> h(-half_width_m, half_width_m);
  std::uniform_real_distribution<double> v(-half_height_m, half_height_m);
  std::uniform_real_distribution<double> s(-30.0, 30.0);
  std::uniform_int_distribution<int> side(0, 2);
  std::bernoulli_distribution uav(0.8);
  Swarm w;
  for (std::size_t i = 0; i < n; ++i) {
    w.pos.push_back({h(rng), h(rng), -4200.0 + v(rng)});
    w.vel.push_back({s(rng), s(rng), s(rng) * 0.1});
    w.uav.push_back(uav(rng) ? 1 : 0);
    w.side.push_back(static_cast<std::uint8_t>(side(rng)));
  }
  // A few exact duplicates and an outlier far away, the cases grids get wrong.
  w.pos[1] = w.pos[0];
  w.pos[n - 1] = {250000.0, -180000.0, -100.0};
  return w;
}

std::vector<std::uint32_t> brute(const Swarm& w, const NeighbourQuery& q) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t j = 0; j < w.pos.size(); ++j) {
    const std::uint8_t cat = static_cast<std::uint8_t>((w.side[j] << 1) | w.uav[j]);
    const Vec3 d = w.pos[j] - q.centre_ned_m;
    if (j != q.exclude && q.filter.accepts(cat) && dot(d, d) <= q.range_m * q.range_m) {
      out.push_back(j);
    }
  }
  return out;
}

TEST(NeighbourIndex, EqualsBruteForceOnRandomSwarms) {
  const NeighbourFilter filters[] = {{false, -1}, {true, -1}, {false, 1}, {true, 2}};
  const double ranges[] = {0.0, 50.0, 400.0, 1000.0, 2500.0, 10000.0, 1e6};
  for (unsigned seed : {1U, 2U, 3U, 42U}) {
    const Swarm w = random_swarm(seed, 1500, 4000.0, 100.0);
    NeighbourIndex index;
    for (double cell : {100.0, 1000.0}) {
      index.build(w.input(), cell);
      ASSERT_EQ(index.size(), w.pos.size());
      std::mt19937 pick(seed);
      std::vector<std::uint32_t> got;
      for (int k = 0; k < 40; ++k) {
        const std::uint32_t self = pick() % w.pos.size();
        for (double range : ranges) {
          for (const NeighbourFilter& f : filters) {
            // Centre on a member (excluded) and on a free point (nothing excluded).
            for (const NeighbourQuery& q :
                 {NeighbourQuery{w.pos[self], range, f, self},
                  NeighbourQuery{w.pos[self] + Vec3{333.0, -77.0, 12.0}, range, f}}) {
              const auto want = brute(w, q);
              index.collect_within(q, got);
              std::sort(got.begin(), got.end());
              ASSERT_EQ(got, want) << "seed " << seed << " range " << range;
              const NeighbourSums s = index.sums_within(q);
              ASSERT_EQ(s.count, want.size()) << "seed " << seed << " range " << range;
              Vec3 ps, vs;
              for (std::uint32_t j : want) {
                ps += w.pos[j];
                vs += w.vel[j];
              }
              const double tol_p = 1e-9 * (1.0 + 250000.0 * static_cast<double>(w.pos.size()));
              EXPECT_NEAR(s.position_sum_ned_m.x, ps.x, tol_p);
              EXPECT_NEAR(s.position_sum_ned_m.y, ps.y, tol_p);
              EXPECT_NEAR(s.position_sum_ned_m.z, ps.z, tol_p);
              EXPECT_NEAR(s.velocity_sum_ned_mps.x, vs.x, 1e-7);
              EXPECT_NEAR(s.velocity_sum_ned_mps.y, vs.y, 1e-7);
              EXPECT_NEAR(s.velocity_sum_ned_mps.z, vs.z, 1e-7);
            }
          }
        }
      }
    }
  }
}

TEST(NeighbourIndex, OutlierDoesNotBlowUpTheGrid) {
  Swarm w = random_swarm(7, 200, 1000.0, 50.0);
  w.pos[5] = {4.0e7, 4.0e7, 0.0};
  NeighbourIndex index;
  index.build(w.input(), 10.0);
  EXPECT_GT(index.cell_size_m(), 10.0);
  std::vector<std::uint32_t> got;
  const NeighbourQuery q{w.pos[5], 1.0, {}, kNoNeighbour};
  index.collect_within(q, got);
  EXPECT_EQ(got, std::vector<std::uint32_t>{5});
}

TEST(NeighbourIndex, OrderIsDeterministicAndRebuildReusesState) {
  const Swarm w = random_swarm(9, 500, 3000.0, 100.0);
  NeighbourIndex a, b;
  a.build(w.input(), 500.0);
  b.build(random_swarm(10, 800, 9000.0, 100.0).input(), 200.0);
  b.build(w.input(), 500.0);  // rebuilt over other data
  std::vector<std::uint32_t> ga, gb;
  const NeighbourQuery q{w.pos[3], 1500.0, {}, 3};
  a.collect_within(q, ga);
  b.collect_within(q, gb);
  EXPECT_EQ(ga, gb);
  EXPECT_FALSE(ga.empty());
}

TEST(NeighbourIndex, EmptyAndBadInput) {
  NeighbourIndex index;
  index.build({}, 100.0);
  EXPECT_EQ(index.sums_within({{0, 0, 0}, 1e9, {}, kNoNeighbour}).count, 0U);
  Swarm w = random_swarm(1, 10, 100.0, 10.0);
  EXPECT_THROW(index.build(w.input(), 0.0), std::invalid_argument);
  w.side[2] = kMaxSides;
  EXPECT_THROW(index.build(w.input(), 10.0), std::invalid_argument);
  w.side[2] = 0;
  w.pos[3].x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(index.build(w.input(), 10.0), std::invalid_argument);
  w.vel.pop_back();
  EXPECT_THROW(index.build(w.input(), 10.0), std::invalid_argument);
}

}  // namespace
}  // namespace aerie::flight
