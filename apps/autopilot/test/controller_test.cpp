#include "controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace aerie::autopilot {
namespace {

constexpr double kPi = std::numbers::pi;

Estimate flying_north(double north = 0.0, double east = 0.0, double alt = 100.0) {
  Estimate e;
  e.position_ned_m = {north, east, 0.0};
  e.velocity_ned_m_s = {20.0, 0.0, 0.0};
  e.airspeed_m_s = 20.0;
  e.ground_speed_m_s = 20.0;
  e.course_rad = 0.0;
  e.altitude_amsl_m = alt;
  return e;
}

TEST(Controller, CourseFieldPointsAtTheTargetFromAfarAndOrbitsClockwise) {
  Controller controller;
  Target target;
  target.loiter_radius_m = 80.0;
  // Far north of the point: fly south, at it.
  EXPECT_NEAR(std::fabs(controller.desired_course_rad(flying_north(5000.0), target)), kPi, 0.05);
  // On the circle, east of the point: clockwise tangent is south.
  EXPECT_NEAR(std::fabs(controller.desired_course_rad(flying_north(0.0, 80.0), target)), kPi, 1e-9);
  // On the circle, north of it: east.
  EXPECT_NEAR(controller.desired_course_rad(flying_north(80.0, 0.0), target), kPi / 2, 1e-9);
  // No radius: straight at the point.
  target.loiter_radius_m = 0.0;
  EXPECT_NEAR(controller.desired_course_rad(flying_north(0.0, -300.0), target), kPi / 2, 1e-9);
}

TEST(Controller, TurnsTowardTheTargetWithinTheBankLimit) {
  Controller controller;
  Target target;
  target.position_ned_m = {0.0, 2000.0, 0.0};  // east: turn right
  target.altitude_amsl_m = 100.0;
  const SurfaceCommands right = controller.fly(flying_north(), target, 0.0);
  EXPECT_GT(right.roll, 0.0);
  target.position_ned_m = {0.0, -2000.0, 0.0};
  const SurfaceCommands left = controller.fly(flying_north(), target, 0.0);
  EXPECT_LT(left.roll, 0.0);
  // The bank asked for is limited: already banked at the limit, no more roll demanded.
  Estimate banked = flying_north();
  banked.roll_rad = controller.options().max_bank_rad;
  target.position_ned_m = {0.0, 2000.0, 0.0};
  EXPECT_NEAR(controller.fly(banked, target, 0.0).roll, 0.0, 1e-9);
}

TEST(Controller, ClimbsAndSpeedsUpWhenLowAndSlow) {
  Controller controller;
  Target target;
  target.position_ned_m = {5000.0, 0.0, 0.0};
  target.altitude_amsl_m = 150.0;
  Estimate low = flying_north(0.0, 0.0, 100.0);
  const SurfaceCommands climb = controller.fly(low, target, 0.0);
  EXPECT_GT(climb.pitch, 0.0);
  EXPECT_GT(climb.throttle, controller.options().trim_throttle);
  target.altitude_amsl_m = 50.0;
  const SurfaceCommands descend = controller.fly(low, target, 0.0);
  EXPECT_LT(descend.pitch, 0.0);
  EXPECT_LT(descend.throttle, controller.options().trim_throttle);
  target.altitude_amsl_m = 100.0;
  low.airspeed_m_s = 15.0;
  EXPECT_GT(controller.fly(low, target, 0.0).throttle, controller.options().trim_throttle);
}

TEST(Controller, Px4Airframe1033OutputsAndSigns) {
  SurfaceCommands c;
  c.roll = 0.5;
  c.pitch = 0.3;
  c.yaw = -0.2;
  c.throttle = 0.7;
  const auto out = to_px4_outputs(c);
  EXPECT_FLOAT_EQ(out[2], -0.2F);
  EXPECT_FLOAT_EQ(out[4], 0.7F);
  EXPECT_FLOAT_EQ(out[5], -0.5F);
  EXPECT_FLOAT_EQ(out[6], 0.5F);
  EXPECT_FLOAT_EQ(out[7], 0.3F);
  for (const int unused : {0, 1, 3, 8, 9, 10, 11, 12, 13, 14, 15}) EXPECT_EQ(out[unused], 0.0F);
  // What the simulator applies (px4-jsbsim-bridge's Rascal): aileron = -out[5] is the roll
  // command, elevator = -out[7] is nose down for a pitch-up command (JSBSim's sense).
  EXPECT_FLOAT_EQ(-out[5], 0.5F);
  EXPECT_FLOAT_EQ(-out[7], -0.3F);
}

// A kinematic aircraft: roll rate follows the aileron, course follows the bank. The loop
// through the controller must bring it onto its orbit of the target.
TEST(Controller, ClosedLoopReachesAndOrbitsTheTarget) {
  Controller controller;
  Target target;
  target.position_ned_m = {1500.0, 800.0, 0.0};
  target.altitude_amsl_m = 100.0;
  target.loiter_radius_m = 80.0;
  Estimate e = flying_north();
  const double dt = 0.02, v = 20.0;
  double min_d = 1e9, max_d = 0.0;
  for (int k = 0; k < static_cast<int>(240.0 / dt); ++k) {
    const SurfaceCommands c = controller.fly(e, target, dt);
    e.rates_rad_s.x = 3.0 * c.roll;
    e.roll_rad += e.rates_rad_s.x * dt;
    e.course_rad = wrap_pi(e.course_rad + 9.80665 * std::tan(e.roll_rad) / v * dt);
    e.velocity_ned_m_s = {v * std::cos(e.course_rad), v * std::sin(e.course_rad), 0.0};
    e.position_ned_m += e.velocity_ned_m_s * dt;
    if (k * dt > 180.0) {
      const Vec3 d = e.position_ned_m - target.position_ned_m;
      min_d = std::min(min_d, std::hypot(d.x, d.y));
      max_d = std::max(max_d, std::hypot(d.x, d.y));
    }
  }
  EXPECT_GT(min_d, 50.0);
  EXPECT_LT(max_d, 110.0);
}

}  // namespace
}  // namespace aerie::autopilot
