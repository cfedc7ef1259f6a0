// Physics building blocks against JSBSim's own figures for the reference state
// (../shared/reference/jsbsim-rascal/README.md) and against closed-form results.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "aerie/base/units.hpp"
#include "aerie/fdm/atmosphere.hpp"
#include "aerie/fdm/earth.hpp"
#include "aerie/fdm/eom.hpp"
#include "aerie/fdm/propulsion.hpp"

namespace aerie::fdm {
namespace {

constexpr double kD2R = units::kDegToRad;

TEST(Atmosphere, MatchesJsbsimAt14000ft) {
  const StandardAtmosphere atm;
  const AtmosphereSample s = atm.at(14000.0);
  EXPECT_NEAR(s.temperature_R, 468.77725217771916, 1e-9);
  EXPECT_NEAR(s.pressure_psf, 1243.6535202550438, 1e-8);
  EXPECT_NEAR(s.density_slug_ft3, 0.0015455199139118327, 1e-14);
  EXPECT_NEAR(s.sound_speed_fps, 1061.3934835680136, 1e-8);
}

TEST(Atmosphere, StandardLayers) {
  const StandardAtmosphere atm;
  const AtmosphereSample sl = atm.at(0.0);
  EXPECT_DOUBLE_EQ(sl.temperature_R, 518.67);
  EXPECT_DOUBLE_EQ(sl.pressure_psf, 2116.228);
  EXPECT_NEAR(sl.density_slug_ft3, 0.0023769, 1e-6);
  // The tropopause is isothermal at 389.97 R from 11 km geopotential.
  const double h_geometric = 40000.0;
  EXPECT_NEAR(atm.at(h_geometric).temperature_R, 389.97, 1e-9);
  EXPECT_LT(atm.at(h_geometric).pressure_psf, atm.at(36000.0).pressure_psf);
  // Below sea level the first lapse rate continues.
  EXPECT_GT(atm.at(-1000.0).temperature_R, 518.67);
}

TEST(Earth, ReferencePositionAndAltitude) {
  const Vec3 p = earth::from_geodetic_msl(39.0084648 * kD2R, -104.8887177 * kD2R, 14000.0);
  EXPECT_NEAR(p.x, -4186317.9904789925, 2e-3);
  EXPECT_NEAR(p.y, -15745816.741297077, 2e-3);
  EXPECT_NEAR(p.z, 13109360.871199146, 2e-3);
  EXPECT_NEAR(earth::altitude_msl(p), 14000.0, 1e-8);
  EXPECT_NEAR(earth::geocentric_latitude(p) / kD2R, 38.820491733094507, 1e-9);
  const earth::GeodeticPoint g = earth::to_geodetic(p);
  EXPECT_NEAR(g.lat_rad / kD2R, 39.0084648, 1e-10);
  EXPECT_NEAR(g.alt_ft, 13999.924606334385, 1e-5);
}

TEST(Earth, J2GravityMagnitude) {
  const Vec3 p{-4186317.9904789925, -15745816.741297077, 13109360.871199146};
  EXPECT_NEAR(norm(earth::gravity_j2(p)), 32.17927855609517, 1e-9);
  // At the same radius the equatorial bulge pulls harder at the equator: the J2 factors are
  // 1 + 1.5 J2 (equator) and 1 - 3 J2 (pole).
  const double r = earth::kSemiMajor_ft;
  EXPECT_NEAR(norm(earth::gravity_j2({r, 0, 0})) / norm(earth::gravity_j2({0, 0, r})),
              (1.0 + 1.5 * earth::kJ2) / (1.0 - 3.0 * earth::kJ2), 1e-12);
}

TEST(Earth, LocalFrameIsTheGeodeticVertical) {
  const double lat = 39.0 * kD2R, lon = -105.0 * kD2R;
  const Mat3 t = earth::local_to_ecef(earth::from_geodetic(lat, lon, 1000.0));
  const Vec3 down{t.m[0][2], t.m[1][2], t.m[2][2]};
  const Vec3 geodetic_down{-std::cos(lat) * std::cos(lon), -std::cos(lat) * std::sin(lon),
                           -std::sin(lat)};
  EXPECT_LT(norm(down - geodetic_down), 2e-5);
  EXPECT_NEAR(determinant(t), 1.0, 1e-12);
}

TEST(Eom, QuaternionFromMatrixRoundTrip) {
  for (double phi : {-2.0, 0.3, 3.0})
    for (double theta : {-1.2, 0.1, 1.4})
      for (double psi : {-3.0, 0.0, 2.5}) {
        const Quat q = Quat::from_euler(phi, theta, psi);
        const Quat r = quaternion_from_matrix(q.to_matrix());
        const double d = std::fabs(q.w * r.w + q.x * r.x + q.y * r.y + q.z * r.z);
        EXPECT_NEAR(d, 1.0, 1e-12);
        const Vec3 e = euler_angles(q.to_matrix());
        EXPECT_NEAR(e.x, phi, 1e-9);
        EXPECT_NEAR(e.y, theta, 1e-9);
        EXPECT_NEAR(std::remainder(e.z - psi, 2.0 * std::numbers::pi), 0.0, 1e-9);
      }
}

TEST(Eom, InitialStateRoundTrip) {
  EomState s;
  const Vec3 ecef = earth::from_geodetic_msl(39.0 * kD2R, -105.0 * kD2R, 5000.0);
  set_initial_state(s, ecef, 0.1, -0.2, 1.0, {80.0, 2.0, -3.0}, {0.01, -0.02, 0.03});
  const Kinematics k = compute_kinematics(s);
  const Vec3 e = euler_angles(k.tl2b);
  EXPECT_NEAR(e.x, 0.1, 1e-12);
  EXPECT_NEAR(e.y, -0.2, 1e-12);
  EXPECT_NEAR(e.z, 1.0, 1e-12);
  EXPECT_NEAR(k.uvw_fps.x, 80.0, 1e-9);
  EXPECT_NEAR(k.uvw_fps.y, 2.0, 1e-9);
  EXPECT_NEAR(k.uvw_fps.z, -3.0, 1e-9);
  EXPECT_NEAR(k.pqr_rad_s.z, 0.03, 1e-15);
}

// A step fills a Kinematics that the fleet's previous aircraft used (step_all) and adds the
// local frame only on demand: that must be every bit of compute_kinematics() of the state.
TEST(Eom, ReusedInertialKinematicsWithTheLocalFrameAreComputeKinematicsBitForBit) {
  EomState previous, s;
  set_initial_state(previous, earth::from_geodetic_msl(-20.0 * kD2R, 140.0 * kD2R, 300.0), -0.5,
                    0.3, 4.0, {30.0, -1.0, 7.0}, {-0.2, 0.1, 0.05});
  previous.epa_rad = 2.0;
  set_initial_state(s, earth::from_geodetic_msl(39.0 * kD2R, -105.0 * kD2R, 5000.0), 0.1, -0.2, 1.0,
                    {80.0, 2.0, -3.0}, {0.01, -0.02, 0.03});
  s.epa_rad = 0.7;
  const Kinematics expected = compute_kinematics(s);
  Kinematics reused = compute_kinematics(previous);
  compute_inertial_kinematics(s, reused);
  add_local_frame(reused);
  static_assert(sizeof(Kinematics) % sizeof(double) == 0);
  const auto* a = reinterpret_cast<const double*>(&expected);
  const auto* b = reinterpret_cast<const double*>(&reused);
  for (std::size_t i = 0; i < sizeof(Kinematics) / sizeof(double); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i]))
        << "double " << i << " of Kinematics";
  }
  const Vec3 g = earth::gravity_j2(expected.ecef_ft);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(g.x),
            std::bit_cast<std::uint64_t>(expected.gravity_ecef.x));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(g.z),
            std::bit_cast<std::uint64_t>(expected.gravity_ecef.z));
}

// compute_inertial_kinematics keeps the cos and sin of the last Earth angle it saw (per thread):
// whatever came before, the rotation is libm's cos and sin of this state's angle, and -0 is not
// taken for +0 (their sines differ in sign).
TEST(Eom, TheEarthRotationIsTheCosAndSinOfTheAngleWhateverCameBefore) {
  EomState s;
  set_initial_state(s, earth::from_geodetic_msl(39.0 * kD2R, -105.0 * kD2R, 5000.0), 0.1, -0.2, 1.0,
                    {80.0, 2.0, -3.0}, {0.01, -0.02, 0.03});
  Kinematics k;
  for (const double epa : {0.7, 0.7, 1.3, 0.7, 0.0, -0.0, -0.0, 0.0, 1e-300}) {
    s.epa_rad = epa;
    compute_inertial_kinematics(s, k);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(k.ti2ec.m[0][0]),
              std::bit_cast<std::uint64_t>(std::cos(epa)))
        << "cos of " << epa;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(k.ti2ec.m[0][1]),
              std::bit_cast<std::uint64_t>(std::sin(epa)))
        << "sin of " << epa;
  }
  s.epa_rad = -0.0;
  compute_inertial_kinematics(s, k);
  EXPECT_TRUE(std::signbit(k.ti2ec.m[0][1]));
  s.epa_rad = 0.0;
  compute_inertial_kinematics(s, k);
  EXPECT_FALSE(std::signbit(k.ti2ec.m[0][1]));
}

TEST(Eom, AdamsBashforthIntegratesPolynomialsExactly) {
  // With a constant inertial acceleration a, AB2 gives v exactly and AB3 the position exactly
  // once the history holds the true past values.
  EomState s;
  s.q_eci_to_body = Quat{};
  const Vec3 a{1.0, -2.0, 0.5};
  const double dt = 0.01;
  s.uvwi_dot = a;
  s.acc_hist = a;
  s.vel_eci_fps = {10.0, 0.0, 0.0};
  s.vel_hist[0] = s.vel_eci_fps - dt * a;
  s.vel_hist[1] = s.vel_eci_fps - 2.0 * dt * a;
  const Vec3 v0 = s.vel_eci_fps;
  for (int i = 0; i < 100; ++i) propagate(s, dt);
  const double t = 100 * dt;
  EXPECT_NEAR(s.vel_eci_fps.x, v0.x + a.x * t, 1e-12);
  // AB3 on a linear velocity is exact up to the start-up term of the method.
  EXPECT_NEAR(s.pos_eci_ft.x, v0.x * t + 0.5 * a.x * t * t, 1e-4);
  EXPECT_NEAR(s.pos_eci_ft.y, 0.5 * a.y * t * t, 1e-4);
}

TEST(Eom, ConstantRateRotation) {
  EomState s;
  s.q_eci_to_body = Quat{};
  s.pqr_eci_rad_s = {0.0, 0.0, 0.5};
  s.qdot = Quat{0.0, 0.0, 0.0, 0.25};
  for (int i = 0; i < 120; ++i) propagate(s, 1.0 / 120.0);
  const Vec3 e = euler_from_matrix(s.q_eci_to_body.to_matrix());
  EXPECT_NEAR(e.z, 0.5, 2e-4);  // rectangular Euler with normalisation
  EXPECT_NEAR(s.q_eci_to_body.norm(), 1.0, 1e-15);
}

TEST(Propulsion, LookupTableClampsAndInterpolates) {
  LookupTable t;
  t.row_bp = {0.0, 1.0, 2.0};
  t.values = {1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(t(-5.0), 1.0);
  EXPECT_DOUBLE_EQ(t(0.5), 2.0);
  EXPECT_DOUBLE_EQ(t(1.0), 3.0);
  EXPECT_DOUBLE_EQ(t(1.5), 2.5);
  EXPECT_DOUBLE_EQ(t(9.0), 2.0);
  LookupTable t2;
  t2.row_bp = {0.0, 1.0};
  t2.col_bp = {10.0, 20.0};
  t2.values = {0.0, 1.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(t2(0.5, 15.0), 1.5);
  EXPECT_DOUBLE_EQ(t2(2.0, 0.0), 2.0);
}

// The walk from the last row gives the same bits as the binary search, from any hint (stale,
// out of range, NaN), on and between the breakpoints and beyond the ends.
TEST(Propulsion, LookupNearTheLastRowIsTheSameLookup) {
  LookupTable t;
  t.row_bp = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.4};
  t.values = {0.0776, 0.0744, 0.0712, 0.0655,  0.0588, 0.0518,
              0.0419, 0.0318, 0.0172, -0.0058, -0.0549};
  const double hints[] = {0.0, 1.0, 5.0, 10.0, 11.0, -3.0, 1e300, std::nan("")};
  int compared = 0;
  for (const double start : hints) {
    double hint = start;
    for (int i = -20; i <= 170; ++i) {
      const double j = i * 0.01;
      const double expected = t(j);
      const double near = t.lookup_near(j, hint);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(near), std::bit_cast<std::uint64_t>(expected))
          << "J " << j << " from hint " << start;
      ASSERT_GE(hint, 1.0);
      ASSERT_LE(hint, 10.0);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 8 * 191);
}

// C_POWER's row position read in C_THRUST (same breakpoints, as a step does for a propeller
// whose two tables share them) is C_THRUST's own lookup, bit for bit, the hint becoming the row.
TEST(Propulsion, ARowPositionOfOneTableInterpolatesAnotherWithTheSameBreakpoints) {
  LookupTable power, thrust;
  power.row_bp = thrust.row_bp = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0, 1.4};
  power.values = {0.0902, 0.0893, 0.0880, 0.0860, 0.0810, 0.0742,
                  0.0681, 0.0572, 0.0467, 0.0167, -0.0803};
  thrust.values = {0.0776, 0.0744, 0.0712, 0.0655,  0.0588, 0.0518,
                   0.0419, 0.0318, 0.0172, -0.0058, -0.0549};
  double shared_hint = 4.0, own_hint = 7.0;
  for (int i = -20; i <= 170; ++i) {
    const double j = i * 0.01;
    const LookupTable::RowPosition at = power.row_near(j, shared_hint);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(power.at(at)), std::bit_cast<std::uint64_t>(power(j)));
    ASSERT_EQ(std::bit_cast<std::uint64_t>(thrust.at(at)),
              std::bit_cast<std::uint64_t>(thrust.lookup_near(j, own_hint)))
        << "J " << j;
    ASSERT_EQ(shared_hint, own_hint) << "J " << j;
  }
}

TEST(Propulsion, StructuralToBody) {
  const Vec3 b = structural_to_body({24.0, 12.0, 0.0}, {36.0, 0.0, 12.0});
  EXPECT_DOUBLE_EQ(b.x, 1.0);  // 12 in ahead of the CG is +x body
  EXPECT_DOUBLE_EQ(b.y, 1.0);
  EXPECT_DOUBLE_EQ(b.z, 1.0);  // 12 in below the CG is +z body
}

}  // namespace
}  // namespace aerie::fdm
