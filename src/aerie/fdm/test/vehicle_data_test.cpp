// AircraftModel::vehicle_data(), the cheap read of what a vehicle interface publishes, against
// the full data() it stands in for (and the atmosphere sampled again at data()'s h-sl): the
// same bits after every step of flights that climb, bank, fly near the ground, in wind, over a
// pole and across the antimeridian, for the Rascal and for a Rascal whose functions read the
// derived slots (so that its steps store them and data() reads them back).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "aerie/fdm/aircraft.hpp"
#include "rascal_model.hpp"

namespace aerie::fdm {
namespace {

constexpr double kDt = 1.0 / 120.0;

::testing::AssertionResult same_bits(const char* what, double expected, double actual) {
  if (std::bit_cast<std::uint64_t>(expected) == std::bit_cast<std::uint64_t>(actual)) {
    return ::testing::AssertionSuccess();
  }
  std::ostringstream out;
  out.precision(17);
  out << what << ": data() gives " << expected << ", vehicle_data() " << actual;
  return ::testing::AssertionFailure() << out.str();
}

::testing::AssertionResult same_bits(const char* what, const Vec3& expected, const Vec3& actual) {
  for (int i = 0; i < 3; ++i) {
    const std::string axis = std::string(what) + "[" + std::to_string(i) + "]";
    auto r = same_bits(axis.c_str(), expected[i], actual[i]);
    if (!r) return r;
  }
  return ::testing::AssertionSuccess();
}

// Every field of `v` against data() and the atmosphere at data()'s h-sl; the step's number in
// the message.
void expect_same(const AircraftModel& m, const AircraftState& s, int step) {
  const FlightData d = m.data(s);
  const AtmosphereSample air = m.atmosphere().at(d.alt_msl_ft);
  const VehicleData v = m.vehicle_data(s);
  SCOPED_TRACE("after step " + std::to_string(step));
  EXPECT_TRUE(same_bits("time_s", d.time_s, v.time_s));
  EXPECT_TRUE(same_bits("lat_deg", d.lat_deg, v.lat_deg));
  EXPECT_TRUE(same_bits("lon_deg", d.lon_deg, v.lon_deg));
  EXPECT_TRUE(same_bits("alt_msl_ft", d.alt_msl_ft, v.alt_msl_ft));
  EXPECT_TRUE(same_bits("alt_geod_ft", d.alt_geod_ft, v.alt_geod_ft));
  EXPECT_TRUE(same_bits("phi_deg", d.phi_deg, v.phi_deg));
  EXPECT_TRUE(same_bits("theta_deg", d.theta_deg, v.theta_deg));
  EXPECT_TRUE(same_bits("psi_deg", d.psi_deg, v.psi_deg));
  EXPECT_TRUE(same_bits("pqr_rad_s", d.pqr_rad_s, v.pqr_rad_s));
  EXPECT_TRUE(same_bits("vned_fps", d.vned_fps, v.vned_fps));
  EXPECT_TRUE(same_bits("vtrue_kts", d.vtrue_kts, v.vtrue_kts));
  EXPECT_TRUE(same_bits("alpha_deg", d.alpha_deg, v.alpha_deg));
  EXPECT_TRUE(same_bits("beta_deg", d.beta_deg, v.beta_deg));
  EXPECT_TRUE(same_bits("qbar_psf", d.qbar_psf, v.qbar_psf));
  EXPECT_TRUE(same_bits("force_body_lbf", d.force_body_lbf, v.force_body_lbf));
  EXPECT_TRUE(same_bits("temperature_R", air.temperature_R, v.air.temperature_R));
  EXPECT_TRUE(same_bits("pressure_psf", air.pressure_psf, v.air.pressure_psf));
  EXPECT_TRUE(same_bits("density", air.density_slug_ft3, v.air.density_slug_ft3));
  EXPECT_TRUE(same_bits("sound_speed", air.sound_speed_fps, v.air.sound_speed_fps));
}

struct Flight {
  const char* name;
  double lat_deg, lon_deg, alt_msl_ft;
  double phi_deg, theta_deg, psi_deg;
  Controls controls;
  double wind_north_fps = 0.0;
};

// Flies `f` for 3 s from its initial state, comparing after initialize() and after every step.
// Returns the data() of the end, for the flight's own checks.
FlightData fly_and_compare(const AircraftModel& m, const Flight& f) {
  SCOPED_TRACE(f.name);
  InitialState ic;
  ic.lat_deg = f.lat_deg;
  ic.lon_deg = f.lon_deg;
  ic.alt_msl_ft = f.alt_msl_ft;
  ic.phi_rad = f.phi_deg * std::numbers::pi / 180.0;
  ic.theta_rad = f.theta_deg * std::numbers::pi / 180.0;
  ic.psi_rad = f.psi_deg * std::numbers::pi / 180.0;
  ic.uvw_fps = {75.0, 0.0, 2.0};
  ic.prop_rpm = 4000.0;
  ic.controls = f.controls;
  AircraftState s = m.make_state();
  m.initialize(s, ic);
  if (f.wind_north_fps != 0.0) {
    m.set_property(s, *m.find_property("atmosphere/wind-north-fps"), f.wind_north_fps);
    m.evaluate(s);  // the slots of the windy state, as initialize() leaves them
  }
  expect_same(m, s, 0);
  for (int i = 1; i <= 360 && !s.failed; ++i) {
    m.step(s, kDt);
    expect_same(m, s, i);
  }
  EXPECT_FALSE(s.failed) << describe(s.failure);
  return m.data(s);
}

const Flight kFlights[] = {
    {"level at 14,000 ft", 39.0084648, -104.8887177, 14000.0, 0.0, 2.0, 30.0, {0, 0, 0, 0.6}},
    {"climbing at full throttle", 39.0, -105.0, 5000.0, 0.0, 12.0, 200.0, {0, -0.3, 0, 1.0}},
    {"banked and rolling", 39.0, -105.0, 5000.0, 45.0, 0.0, 300.0, {0.2, -0.1, 0.05, 0.7}},
    {"near the ground (h-sl under 1,000 ft)",
     39.0,
     -105.0,
     300.0,
     10.0,
     -3.0,
     90.0,
     {0, 0, 0, 0.5}},
    {"in wind", -33.9, 151.2, 3000.0, -20.0, 5.0, 10.0, {-0.1, 0, 0, 0.6}, 25.0},
    // 90 - 89.9997 deg is about 110 ft: the aircraft crosses the pole in the first 2 s.
    {"over the north pole", 89.9997, 20.0, 8000.0, 0.0, 0.0, 0.0, {0, 0, 0, 0.6}},
    {"over the south pole", -89.9997, -60.0, 8000.0, 0.0, 0.0, 180.0, {0, 0, 0, 0.6}},
    // 0.0002 deg of longitude at the equator is 73 ft: east across 180 deg in about 1 s.
    {"across the antimeridian", 0.1, 179.9998, 8000.0, 5.0, 0.0, 90.0, {0, 0, 0, 0.6}},
};

TEST(VehicleData, SameBitsAsDataInEveryFlight) {
  auto m = testing::rascal();
  ASSERT_NE(m, nullptr);
  for (const Flight& f : kFlights) (void)fly_and_compare(*m, f);
}

// The flights do reach what they are named for (else the comparison proves less).
TEST(VehicleData, FlightsCrossThePoleAndTheAntimeridian) {
  auto m = testing::rascal();
  ASSERT_NE(m, nullptr);
  const FlightData north = fly_and_compare(*m, kFlights[5]);
  // Past the pole, near the opposite meridian (the track passes some feet beside the pole).
  EXPECT_NEAR(north.lon_deg, 20.0 - 180.0, 10.0);
  const FlightData antimeridian = fly_and_compare(*m, kFlights[7]);
  EXPECT_LT(antimeridian.lon_deg, -179.99);  // east of 180 deg: -180 and up
  const FlightData climbing = fly_and_compare(*m, kFlights[1]);
  EXPECT_LT(climbing.vned_fps.z, -5.0);
  const FlightData banked = fly_and_compare(*m, kFlights[2]);
  EXPECT_GT(std::fabs(banked.phi_deg), 20.0);
}

// A Rascal whose aerodynamics read one slot of every derived group (and the attitude): its
// steps store those groups, and data() reads the stored slots where the plain Rascal's
// property() works them out; vehicle_data() gives the same either way.
TEST(VehicleData, SameBitsWhenTheModelReadsTheDerivedSlots) {
  auto m = testing::rascal_reading(
      "<function name='aero/probe-derived'><sum>"
      "<property>velocities/vtrue-kts</property><property>aero/alpha-deg</property>"
      "<property>forces/fbx-total-lbs</property><property>velocities/v-north-fps</property>"
      "<property>atmosphere/sigma</property><property>aero/qbar-area</property>"
      "<property>attitude/phi-rad</property></sum></function>");
  ASSERT_NE(m, nullptr);
  ASSERT_LT(*m->find_property("velocities/vtrue-kts"), m->per_aircraft_slots())
      << "the model reads the slot, so each aircraft stores it";
  ASSERT_LT(*m->find_property("forces/fbx-total-lbs"), m->per_aircraft_slots());
  for (const Flight& f : {kFlights[1], kFlights[2], kFlights[4]}) (void)fly_and_compare(*m, f);
}

}  // namespace
}  // namespace aerie::fdm
