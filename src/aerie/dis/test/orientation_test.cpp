#include "aerie/dis/orientation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aerie/base/random.hpp"

namespace aerie::dis {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Difference of two angles folded into (-pi, pi].
double angle_diff(double a, double b) {
  return std::remainder(a - b, 2.0 * kPi);
}

void expect_dis(const EulerAngles& got, double psi, double theta, double phi) {
  EXPECT_NEAR(angle_diff(got.psi_rad, psi), 0.0, 1e-12) << "psi " << got.psi_rad;
  EXPECT_NEAR(angle_diff(got.theta_rad, theta), 0.0, 1e-12) << "theta " << got.theta_rad;
  EXPECT_NEAR(angle_diff(got.phi_rad, phi), 0.0, 1e-12) << "phi " << got.phi_rad;
}

// At lat 0, lon 0 the NED axes in ECEF are N = +Z, E = +Y, D = -X.
// DIS angles rotate ECEF X, Y, Z onto the body axes: psi about Z, theta about Y', phi about X''.
// The body x axis is then (cos theta cos psi, cos theta sin psi, -sin theta).

// Level north: body x = N = +Z, so -sin theta = 1: theta = -90 deg. Body y = E = +Y, body
// z = D = -X. That is gimbal lock: the convention puts phi = 0, and with phi = 0 body y is
// (-sin psi, cos psi, 0) = (0, 1, 0): psi = 0.
TEST(DisOrientation, LevelNorthAtZeroZero) {
  expect_dis(dis_orientation_from_ned({0.0, 0.0, 0.0}, 0.0, 0.0), 0.0, -kPi / 2, 0.0);
}

// Level east: body x = E = +Y: theta = 0, psi = 90 deg. After psi, y' = (-1, 0, 0) = -X and
// z' = +Z; rolling by phi gives body y = cos phi y' + sin phi z' = (-cos phi, 0, sin phi),
// which must be S = -Z: sin phi = -1, phi = -90 deg. Check: body z = -sin phi y' + cos phi z'
// = (-1, 0, 0) = D.
TEST(DisOrientation, LevelEastAtZeroZero) {
  expect_dis(dis_orientation_from_ned({0.0, 0.0, kPi / 2}, 0.0, 0.0), kPi / 2, 0.0, -kPi / 2);
}

// North, banked 30 deg right: body x = N = +Z (theta = -90 deg, gimbal lock, phi = 0); body
// y = cos30 E + sin30 D = (-1/2, cos30, 0) = (-sin psi, cos psi, 0): psi = 30 deg.
TEST(DisOrientation, BankedRightNorthAtZeroZero) {
  const NedAttitude att{30.0 * kDeg, 0.0, 0.0};
  expect_dis(dis_orientation_from_ned(att, 0.0, 0.0), 30.0 * kDeg, -kPi / 2, 0.0);
  // The right wing really is where the hand reasoning put it.
  const Mat3 c = body_to_ecef_matrix(att, 0.0, 0.0);
  EXPECT_NEAR(c(0, 1), -0.5, 1e-15);
  EXPECT_NEAR(c(1, 1), std::cos(30.0 * kDeg), 1e-15);
  EXPECT_NEAR(c(2, 1), 0.0, 1e-15);
}

// East, banked 30 deg right (away from gimbal lock): body x = +Y (psi = 90, theta = 0), body
// y = cos30 S + sin30 D = (-1/2, 0, -cos30) = (-cos phi, 0, sin phi): phi = -60 deg.
TEST(DisOrientation, BankedRightEastAtZeroZero) {
  expect_dis(dis_orientation_from_ned({30.0 * kDeg, 0.0, kPi / 2}, 0.0, 0.0), kPi / 2, 0.0,
             -60.0 * kDeg);
}

TEST(DisOrientation, NedRoundTripAtColoradoForRandomAttitudes) {
  const double lat = 39.0 * kDeg;
  const double lon = -104.9 * kDeg;
  Random rng(20261216);
  for (int i = 0; i < 5000; ++i) {
    // Pitch kept off +-90 deg, where NED roll and heading are not separate.
    const NedAttitude att{rng.uniform(-kPi, kPi), rng.uniform(-1.5, 1.5), rng.uniform(-kPi, kPi)};
    const EulerAngles dis = dis_orientation_from_ned(att, lat, lon);
    const NedAttitude back = ned_attitude_from_dis(dis, lat, lon);
    ASSERT_NEAR(angle_diff(back.roll_rad, att.roll_rad), 0.0, 1e-9) << i;
    ASSERT_NEAR(back.pitch_rad - att.pitch_rad, 0.0, 1e-9) << i;
    ASSERT_NEAR(angle_diff(back.heading_rad, att.heading_rad), 0.0, 1e-9) << i;
  }
}

TEST(DisOrientation, EulerMatrixRoundTripsThroughGimbalLock) {
  // Angles from a gimbal-locked matrix rebuild the same matrix.
  const Mat3 t = euler_321_matrix(0.4, kPi / 2, 1.1);
  const Vec3 a = euler_321_angles(t);
  const Mat3 again = euler_321_matrix(a.x, a.y, a.z);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(again(r, c), t(r, c), 1e-12) << r << c;
}

TEST(DisLocation, EquatorPrimeMeridianIsSemiMajorAxis) {
  const Vec3 p = location_from_geodetic({0.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(p.x, 6378137.0);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_NEAR(p.z, 0.0, 1e-9);
  const Vec3 pole = location_from_geodetic({kPi / 2, 0.0, 100.0});
  EXPECT_NEAR(pole.z, geo::kWgs84SemiMinor_m + 100.0, 1e-6);
  const geo::Geodetic g = geodetic_from_location(location_from_geodetic({0.68, -1.83, 1609.0}));
  EXPECT_NEAR(g.lat_rad, 0.68, 1e-12);
  EXPECT_NEAR(g.lon_rad, -1.83, 1e-12);
  EXPECT_NEAR(g.alt_m, 1609.0, 1e-6);
}

TEST(DisVelocity, NedToEcefAtZeroZero) {
  // N = +Z, E = +Y, D = -X.
  const Vec3 v = ned_to_ecef_velocity({10.0, 20.0, 30.0}, 0.0, 0.0);
  EXPECT_NEAR(v.x, -30.0, 1e-12);
  EXPECT_NEAR(v.y, 20.0, 1e-12);
  EXPECT_NEAR(v.z, 10.0, 1e-12);
  const Vec3 back =
      ecef_to_ned_velocity(ned_to_ecef_velocity({3.0, -4.0, 5.0}, 0.7, -1.8), 0.7, -1.8);
  EXPECT_NEAR(back.x, 3.0, 1e-12);
  EXPECT_NEAR(back.y, -4.0, 1e-12);
  EXPECT_NEAR(back.z, 5.0, 1e-12);
}

}  // namespace
}  // namespace aerie::dis
