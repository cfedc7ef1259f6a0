#include "aerie/hil/sensors.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "aerie/base/units.hpp"

namespace aerie::hil {
namespace {

flight::VehicleState level_flight(double altitude_m = 1000.0) {
  flight::VehicleState s;
  s.position = {units::deg_to_rad(47.0), units::deg_to_rad(8.0), altitude_m};
  s.altitude_msl_m = altitude_m;
  s.velocity_ned_mps = {25.0, 0.0, 0.0};
  s.specific_force_body_mps2 = {0.0, 0.0, -units::kStandardGravity_mps2};
  s.true_airspeed_mps = 25.0;
  return s;
}

TEST(Sensors, LevelFlightReadsMinusOneGOnZ) {
  SensorSynth synth(2026.0);
  const mavlink::HilSensor s = synth.sensor(level_flight(), 4000);
  EXPECT_EQ(s.time_usec, 4000U);
  EXPECT_FLOAT_EQ(s.xacc, 0.0F);
  EXPECT_FLOAT_EQ(s.yacc, 0.0F);
  EXPECT_NEAR(s.zacc, -9.80665, 1e-5);
  EXPECT_EQ(s.fields_updated, 0x1FFFU);  // all 13 bits: every group fresh
}

TEST(Sensors, GyroscopeReadsBodyRates) {
  SensorSynth synth(2026.0);
  flight::VehicleState state = level_flight();
  state.body_rates_rad_s = {0.1, -0.2, 0.3};
  const mavlink::HilSensor s = synth.sensor(state, 0);
  EXPECT_FLOAT_EQ(s.xgyro, 0.1F);
  EXPECT_FLOAT_EQ(s.ygyro, -0.2F);
  EXPECT_FLOAT_EQ(s.zgyro, 0.3F);
}

// An axial dipole gives a field due north at the equator; heading east turns it onto the
// body's -y (the right wing points south), rolling 90 degrees right then puts it on -z... each
// by hand.
TEST(Sensors, MagnetometerRotatesTheFieldIntoBodyAxes) {
  const MagneticModel dipole =
      MagneticModel::parse_cof("2025.0 DIPOLE\n 1 0 -30000 0 0 0\n 1 1 0 0 0 0\n", "d");
  const double north_gauss = 30000.0 * std::pow(6371200.0 / geo::kWgs84SemiMajor_m, 3) * 1e-5;
  flight::VehicleState state = level_flight(0.0);
  state.position = {0.0, 0.0, 0.0};

  SensorSynth level(2025.0, {}, {}, 0, 0, dipole);
  mavlink::HilSensor s = level.sensor(state, 0);
  EXPECT_NEAR(s.xmag, north_gauss, 1e-6);
  EXPECT_NEAR(s.ymag, 0.0, 1e-6);
  EXPECT_NEAR(s.zmag, 0.0, 1e-6);

  state.psi_rad = units::kPi / 2.0;  // heading east
  SensorSynth east(2025.0, {}, {}, 0, 0, dipole);
  s = east.sensor(state, 0);
  EXPECT_NEAR(s.xmag, 0.0, 1e-6);
  EXPECT_NEAR(s.ymag, -north_gauss, 1e-6);
  EXPECT_NEAR(s.zmag, 0.0, 1e-6);

  state.phi_rad = units::kPi / 2.0;  // and rolled 90 degrees right: the right wing points down
  SensorSynth rolled(2025.0, {}, {}, 0, 0, dipole);
  s = rolled.sensor(state, 0);
  EXPECT_NEAR(s.xmag, 0.0, 1e-6);
  EXPECT_NEAR(s.ymag, 0.0, 1e-6);
  EXPECT_NEAR(s.zmag, north_gauss, 1e-6);  // body z points north

  state = level_flight(0.0);
  state.position = {0.0, 0.0, 0.0};
  state.theta_rad = units::deg_to_rad(30.0);  // nose up 30 degrees
  SensorSynth pitched(2025.0, {}, {}, 0, 0, dipole);
  s = pitched.sensor(state, 0);
  EXPECT_NEAR(s.xmag, north_gauss * std::cos(units::deg_to_rad(30.0)), 1e-6);
  EXPECT_NEAR(s.zmag, north_gauss * std::sin(units::deg_to_rad(30.0)), 1e-6);
}

// The WMM field magnitude survives the rotation (the body-axis reading keeps F).
TEST(Sensors, MagnetometerKeepsTheWmmTotalField) {
  SensorSynth synth(2026.0);
  flight::VehicleState state = level_flight();
  state.phi_rad = 0.3;
  state.theta_rad = -0.2;
  state.psi_rad = 2.0;
  const mavlink::HilSensor s = synth.sensor(state, 0);
  const double f = MagneticModel::wmm2025().field(state.position, 2026.0).total_nT * 1e-5;
  EXPECT_NEAR(std::sqrt(s.xmag * s.xmag + s.ymag * s.ymag + s.zmag * s.zmag), f, 1e-6);
}

// 1976 U.S. Standard Atmosphere table at 1000 m geometric: 898.76 hPa, 281.651 K.
TEST(Sensors, BarometerFollowsTheStandardAtmosphere) {
  SensorSynth synth(2026.0);
  const mavlink::HilSensor s = synth.sensor(level_flight(1000.0), 0);
  EXPECT_NEAR(s.abs_pressure, 898.76, 0.02);
  EXPECT_NEAR(s.temperature, 281.651 - 273.15, 0.01);
  EXPECT_NEAR(s.pressure_alt, 999.84, 0.2);  // 1000 m geometric is 999.84 m geopotential
  const mavlink::HilSensor sea = synth.sensor(level_flight(0.0), 0);
  EXPECT_NEAR(sea.abs_pressure, 1013.25, 0.01);
  EXPECT_NEAR(sea.temperature, 15.0, 0.01);
  EXPECT_NEAR(sea.pressure_alt, 0.0, 0.05);
}

TEST(Sensors, PressureAltitudeInvertsBothLayers) {
  EXPECT_NEAR(pressure_altitude_m(101325.0), 0.0, 1e-9);
  EXPECT_NEAR(pressure_altitude_m(22632.06), 11000.0, 0.5);  // tropopause
  EXPECT_NEAR(pressure_altitude_m(5474.89), 20000.0, 1.0);   // top of the isothermal layer
}

// At sea level, 30 m/s: 0.5 rho V^2 = 0.5 * 1.225 * 900 = 551.25 Pa; the compressible impact
// pressure is larger by about M^2/4 (M = 0.088): 552.3 Pa.
TEST(Sensors, DifferentialPressureFromAirspeed) {
  SensorSynth synth(2026.0);
  flight::VehicleState state = level_flight(0.0);
  state.true_airspeed_mps = 30.0;
  const mavlink::HilSensor s = synth.sensor(state, 0);
  EXPECT_GT(s.diff_pressure, 5.5125);
  EXPECT_NEAR(s.diff_pressure, 5.523, 0.002);
  state.true_airspeed_mps = 0.0;
  EXPECT_FLOAT_EQ(synth.sensor(state, 0).diff_pressure, 0.0F);
}

TEST(Sensors, OnlyFreshGroupsAreWrittenAndFlagged) {
  SensorSynth synth(2026.0);
  flight::VehicleState state = level_flight();
  (void)synth.sensor(state, 0);
  state.specific_force_body_mps2 = {1.0, 2.0, 3.0};
  state.body_rates_rad_s = {0.5, 0.5, 0.5};
  const mavlink::HilSensor s = synth.sensor(
      state, 4000, mavlink::hil_sensor_updated::kGyro | mavlink::hil_sensor_updated::kBaro);
  EXPECT_EQ(s.fields_updated, 0x1A38U);
  EXPECT_FLOAT_EQ(s.xgyro, 0.5F);
  EXPECT_NEAR(s.zacc, -9.80665, 1e-5);  // stale accelerometer keeps its last value
}

TEST(Sensors, GpsGivesAThreeDimensionalFixInMavlinkUnits) {
  SensorSynth synth(2026.0);
  flight::VehicleState state = level_flight(1234.5678);
  state.position.lat_rad = units::deg_to_rad(-33.8688197);
  state.position.lon_rad = units::deg_to_rad(151.2092955);
  state.velocity_ned_mps = {0.0, 20.0, -1.5};  // east, climbing
  const mavlink::HilGps g = synth.gps(state, 100000);
  EXPECT_EQ(g.fix_type, 3);
  EXPECT_EQ(g.lat, -338688197);
  EXPECT_EQ(g.lon, 1512092955);
  EXPECT_EQ(g.alt, 1234568);
  EXPECT_EQ(g.vn, 0);
  EXPECT_EQ(g.ve, 2000);
  EXPECT_EQ(g.vd, -150);
  EXPECT_EQ(g.vel, 2000);
  EXPECT_EQ(g.cog, 9000);
  EXPECT_EQ(g.eph, 100);
  EXPECT_GE(g.satellites_visible, 6);
  state.velocity_ned_mps = {-10.0, -10.0, 0.0};  // south-west
  EXPECT_EQ(synth.gps(state, 200000).cog, 22500);
  state.velocity_ned_mps = {0.1, 0.1, 0.0};  // too slow for a course
  EXPECT_EQ(synth.gps(state, 300000).cog, 65535);
}

TEST(Sensors, ErrorsAreOffByDefaultAndSeededWhenOn) {
  SensorErrors errors;
  errors.accel_mps2 = {0.05, 0.1, 0.01};
  errors.baro_hpa = {0.02, 0.0, 0.0};
  errors.gps_position_m = {1.0, 0.0, 0.1};
  const flight::VehicleState state = level_flight();
  const auto run = [&](std::uint64_t seed) {
    SensorSynth synth(2026.0, errors, {}, seed, 7);
    std::vector<float> out;
    for (int i = 0; i < 50; ++i) {
      const mavlink::HilSensor s = synth.sensor(state, i * 4000ULL);
      out.push_back(s.zacc);
      out.push_back(s.abs_pressure);
      out.push_back(static_cast<float>(synth.gps(state, i * 4000ULL).lat));
    }
    return out;
  };
  EXPECT_EQ(run(1), run(1));
  EXPECT_NE(run(1), run(2));
  // The bias shows through the noise on average.
  const auto a = run(3);
  double mean = 0.0;
  for (std::size_t i = 0; i < a.size(); i += 3) mean += a[i];
  mean /= 50.0;
  EXPECT_NEAR(mean, -9.80665 + 0.1, 0.05);
  SensorSynth ideal(2026.0);
  EXPECT_NEAR(ideal.sensor(state, 0).zacc, -9.80665, 1e-5);
}

}  // namespace
}  // namespace aerie::hil

namespace aerie::hil {
namespace {

// Heading east is a 90-degree turn about down: q = (cos 45, 0, 0, sin 45).
TEST(Sensors, TruthCarriesTheAttitudeQuaternionAndStateInMavlinkUnits) {
  flight::VehicleState state = level_flight(1000.0);
  state.psi_rad = units::kPi / 2.0;
  state.velocity_ned_mps = {0.0, 25.0, 1.0};
  state.true_airspeed_mps = 25.0;
  state.equivalent_airspeed_mps = 24.0;
  const mavlink::HilStateQuaternion m = SensorSynth::truth(state, 7000);
  EXPECT_EQ(m.time_usec, 7000U);
  EXPECT_NEAR(m.attitude_quaternion[0], std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(m.attitude_quaternion[1], 0.0, 1e-6);
  EXPECT_NEAR(m.attitude_quaternion[2], 0.0, 1e-6);
  EXPECT_NEAR(m.attitude_quaternion[3], std::sqrt(0.5), 1e-6);
  EXPECT_EQ(m.vy, 2500);
  EXPECT_EQ(m.vz, 100);
  EXPECT_EQ(m.alt, 1000000);
  EXPECT_EQ(m.true_airspeed, 2500);
  EXPECT_EQ(m.ind_airspeed, 2400);
  EXPECT_EQ(m.zacc, -1000);  // -1 g in mG
}

}  // namespace
}  // namespace aerie::hil
