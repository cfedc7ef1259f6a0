#include "aerie/flight/reynolds.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace aerie::flight {
namespace {

void expect_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Reynolds, HandCalculationWithExplicitSigns) {
  // Own UAV at the origin flying north; one neighbour 500 m east (inside DS), one 3 km north
  // (outside DS, inside the range), one 20 km away (outside the range).
  const std::vector<Vec3> pos = {{0, 0, 0}, {0, 500, 0}, {3000, 0, 0}, {20000, 0, 0}};
  const std::vector<Vec3> vel = {{20, 0, 0}, {0, 10, 0}, {0, -30, 0}, {99, 99, 99}};
  const std::vector<std::uint8_t> uav(4, 1), side(4, 0);
  NeighbourIndex index;
  index.build({pos, vel, uav, side}, 1000.0);
  const ReynoldsParams p;  // DS 1000 m, range 10 km, weights 0.5 / 10 / 1
  const ReynoldsVectors r = reynolds(index, 0, p);
  EXPECT_EQ(r.neighbours, 2U);
  EXPECT_EQ(r.separation_neighbours, 1U);
  // p_1 = own - neighbour = (0, -500, 0); S = p_1 * (1000/500)^2 = (0, -2000, 0): away.
  expect_near(r.separation_m, {0, -2000, 0}, 1e-9);
  expect_near(r.alignment_mps, {0, -10, 0}, 1e-12);
  expect_near(r.cohesion_m, {1500, 250, 0}, 1e-9);
  // 0.5 * S + 10 * A + 1 * C
  expect_near(r.waypoint_ned_m, {1500, -1000 - 100 + 250, 0}, 1e-9);
}

TEST(Reynolds, CoincidentNeighbourStaysFinite) {
  const std::vector<Vec3> pos = {{5, 5, 5}, {5, 5, 5}};
  const std::vector<Vec3> vel = {{20, 0, 0}, {20, 0, 0}};
  const std::vector<std::uint8_t> uav(2, 1), side(2, 0);
  NeighbourIndex index;
  index.build({pos, vel, uav, side}, 100.0);
  const ReynoldsVectors r = reynolds(index, 0, ReynoldsParams{});
  EXPECT_TRUE(std::isfinite(r.waypoint_ned_m.x));
  EXPECT_EQ(r.separation_neighbours, 1U);
}

TEST(Reynolds, AloneKeepsFlyingAhead) {
  const std::vector<Vec3> pos = {{0, 0, -4000}};
  const std::vector<Vec3> vel = {{0, 25, 0}};
  const std::vector<std::uint8_t> uav(1, 1), side(1, 0);
  NeighbourIndex index;
  index.build({pos, vel, uav, side}, 1000.0);
  const ReynoldsVectors r = reynolds(index, 0, ReynoldsParams{});
  EXPECT_EQ(r.neighbours, 0U);
  expect_near(r.waypoint_ned_m, {0, 250, -4000}, 1e-12);
}

TEST(Reynolds, IndexedEqualsBruteForce) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> h(-3700.0, 3700.0), z(-4360.0, -4170.0), s(-25, 25);
  std::vector<Vec3> pos, vel;
  for (int i = 0; i < 2000; ++i) {
    pos.push_back({h(rng), h(rng), z(rng)});
    vel.push_back({s(rng), s(rng), 0.0});
  }
  std::vector<std::uint8_t> uav(pos.size(), 1), side(pos.size(), 0);
  NeighbourIndex index;
  index.build({pos, vel, uav, side}, 1000.0);
  for (double range : {10000.0, 2000.0}) {
    ReynoldsParams p;
    p.neighbour_range_m = range;
    for (std::uint32_t i = 0; i < pos.size(); i += 37) {
      const ReynoldsVectors a = reynolds(index, i, p);
      const ReynoldsVectors b = reynolds_brute_force(index, i, p);
      ASSERT_EQ(a.neighbours, b.neighbours);
      ASSERT_EQ(a.separation_neighbours, b.separation_neighbours);
      expect_near(a.separation_m, b.separation_m, 1e-6);
      expect_near(a.alignment_mps, b.alignment_mps, 1e-9);
      expect_near(a.cohesion_m, b.cohesion_m, 1e-6);
      expect_near(a.waypoint_ned_m, b.waypoint_ned_m, 1e-5);
    }
  }
}

}  // namespace
}  // namespace aerie::flight
