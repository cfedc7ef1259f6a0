#include "estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sensors.hpp"

namespace aerie::autopilot {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(Estimator, LevelAtRestReadsLevelAndNorth) {
  Estimator estimator;
  EXPECT_FALSE(estimator.attitude_valid());
  estimator.on_sensor(test::sensor(4000));
  ASSERT_TRUE(estimator.attitude_valid());
  EXPECT_NEAR(estimator.estimate().roll_rad, 0.0, 1e-6);
  EXPECT_NEAR(estimator.estimate().pitch_rad, 0.0, 1e-6);
  EXPECT_NEAR(estimator.estimate().yaw_rad, 0.0, 1e-6);
}

TEST(Estimator, DeclinationShiftsTheHeading) {
  EstimatorOptions options;
  options.declination_rad = 3.0 * kDeg;
  Estimator estimator(options);
  estimator.on_sensor(test::sensor(4000));
  EXPECT_NEAR(estimator.estimate().yaw_rad, 3.0 * kDeg, 1e-6);
}

TEST(Estimator, SteadyTurnKeepsItsBank) {
  // A coordinated level turn at 30 degrees of bank and 20 m/s: the accelerometer reads only
  // along body z. Without the centripetal correction the filter would level the wings.
  const double bank = 30.0 * kDeg, v = 20.0;
  const double turn_rate = test::kG * std::tan(bank) / v;
  Estimator estimator;
  estimator.on_sensor(test::sensor(4000, bank, v, 0.0, turn_rate * std::sin(bank),
                                   turn_rate * std::cos(bank), false));
  for (std::uint64_t k = 2; k < 250 * 60; ++k) {
    estimator.on_sensor(test::sensor(k * 4000, bank, v, 0.0, turn_rate * std::sin(bank),
                                     turn_rate * std::cos(bank), false));
  }
  EXPECT_NEAR(estimator.estimate().roll_rad, bank, 1.5 * kDeg);
  EXPECT_NEAR(estimator.estimate().pitch_rad, 0.0, 1.5 * kDeg);
  EXPECT_NEAR(estimator.estimate().airspeed_m_s, v, 0.1);
}

TEST(Estimator, GyroDriftIsPulledBackByTheAccelerometer) {
  // Start wrongly banked by 20 degrees (a gyro bias integrated): level sensors bring it back.
  Estimator estimator;
  mavlink::HilSensor banked = test::sensor(4000, 20.0 * kDeg);
  banked.yacc = static_cast<float>(-test::kG * std::sin(20.0 * kDeg));  // at rest: -gravity
  banked.zacc = static_cast<float>(-test::kG * std::cos(20.0 * kDeg));
  estimator.on_sensor(banked);
  EXPECT_NEAR(estimator.estimate().roll_rad, 20.0 * kDeg, 1e-6);
  for (std::uint64_t k = 2; k < 250 * 20; ++k) estimator.on_sensor(test::sensor(k * 4000));
  EXPECT_NEAR(estimator.estimate().roll_rad, 0.0, 0.5 * kDeg);
}

TEST(Estimator, GpsGivesHomeAndLocalPosition) {
  Estimator estimator;
  estimator.on_sensor(test::sensor(4000));
  EXPECT_FALSE(estimator.position_valid());
  mavlink::HilGps no_fix = test::gps(4000);
  no_fix.fix_type = 1;
  estimator.on_gps(no_fix);
  EXPECT_FALSE(estimator.home().has_value());
  estimator.on_gps(test::gps(4000));
  ASSERT_TRUE(estimator.position_valid());
  EXPECT_NEAR(estimator.estimate().altitude_amsl_m, 500.0, 1e-6);
  estimator.on_sensor(test::sensor(100000));
  estimator.on_gps(test::gps(100000, 100.0, -50.0, 500.0, 20.0, 0.0));
  EXPECT_NEAR(estimator.estimate().position_ned_m.x, 100.0, 0.5);
  EXPECT_NEAR(estimator.estimate().position_ned_m.y, -50.0, 0.5);
  EXPECT_NEAR(estimator.estimate().course_rad, 0.0, 1e-3);
  // Dead reckoning between fixes: 0.1 s later, 2 m further north.
  estimator.on_sensor(test::sensor(200000));
  EXPECT_NEAR(estimator.estimate().position_ned_m.x, 102.0, 0.5);
  // No fix for more than 2 s of sensor time: position no longer valid.
  estimator.on_sensor(test::sensor(2400000));
  EXPECT_FALSE(estimator.position_valid());
}

TEST(Estimator, BarometerFollowsAltitudeChanges) {
  Estimator estimator;
  estimator.on_sensor(test::sensor(4000));
  estimator.on_gps(test::gps(4000));
  mavlink::HilSensor climbed = test::sensor(8000);
  climbed.pressure_alt = 130.0F;  // 30 m above what it read at home
  estimator.on_sensor(climbed);
  EXPECT_NEAR(estimator.estimate().altitude_amsl_m, 530.0, 0.1);
}

TEST(Estimator, NonFiniteReadingsAreIgnored) {
  Estimator estimator;
  estimator.on_sensor(test::sensor(4000));
  mavlink::HilSensor bad = test::sensor(8000, 0.5);
  bad.xgyro = std::nanf("");
  estimator.on_sensor(bad);
  EXPECT_NEAR(estimator.estimate().roll_rad, 0.0, 1e-9);
  EXPECT_TRUE(std::isfinite(estimator.estimate().yaw_rad));
}

}  // namespace
}  // namespace aerie::autopilot
