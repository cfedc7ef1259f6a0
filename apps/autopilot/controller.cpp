#include "controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aerie::autopilot {
namespace {

constexpr double kGravity_m_s2 = 9.80665;

}  // namespace

double Controller::desired_course_rad(const Estimate& estimate, const Target& target) const {
  const double dn = estimate.position_ned_m.x - target.position_ned_m.x;
  const double de = estimate.position_ned_m.y - target.position_ned_m.y;
  const double distance = std::hypot(dn, de);
  const double radius = target.loiter_radius_m;
  if (radius <= 0.0 || distance < 1e-6) return std::atan2(-de, -dn);
  const double from_target = std::atan2(de, dn);
  return wrap_pi(from_target + std::numbers::pi / 2.0 +
                 std::atan(options_.orbit_gain * (distance - radius) / radius));
}

SurfaceCommands Controller::attitude(const Estimate& estimate, double roll_rad,
                                     double pitch_rad) const {
  SurfaceCommands out;
  out.roll = std::clamp(options_.roll_gain * wrap_pi(roll_rad - estimate.roll_rad) -
                            options_.roll_rate_gain * estimate.rates_rad_s.x,
                        -1.0, 1.0);
  out.pitch = std::clamp(options_.pitch_gain * (pitch_rad - estimate.pitch_rad) -
                             options_.pitch_rate_gain * estimate.rates_rad_s.y,
                         -1.0, 1.0);
  out.yaw = std::clamp(-options_.yaw_damper_gain * estimate.rates_rad_s.z, -1.0, 1.0);
  return out;
}

SurfaceCommands Controller::fly(const Estimate& estimate, const Target& target, double dt_s) {
  const double speed = std::max(estimate.airspeed_m_s, 5.0);
  // Lateral.
  const double course_error = wrap_pi(desired_course_rad(estimate, target) - estimate.course_rad);
  double bank = std::atan(speed * options_.course_gain_per_s * course_error / kGravity_m_s2);
  if (target.loiter_radius_m > 0.0) {
    const double dn = estimate.position_ned_m.x - target.position_ned_m.x;
    const double de = estimate.position_ned_m.y - target.position_ned_m.y;
    const double off_circle = std::fabs(std::hypot(dn, de) - target.loiter_radius_m);
    const double weight = std::clamp(1.0 - off_circle / target.loiter_radius_m, 0.0, 1.0);
    bank += weight * std::atan(speed * speed / (kGravity_m_s2 * target.loiter_radius_m));
  }
  bank = std::clamp(bank, -options_.max_bank_rad, options_.max_bank_rad);
  // Longitudinal.
  const double climb_wanted =
      std::clamp(options_.altitude_gain_per_s * (target.altitude_amsl_m - estimate.altitude_amsl_m),
                 -options_.max_climb_m_s, options_.max_climb_m_s);
  const double climb = -estimate.velocity_ned_m_s.z;
  // A banked wing needs more lift: raise the nose by the load factor's share.
  const double turn_pitch = (1.0 / std::max(std::cos(bank), 0.5) - 1.0) * 0.15;
  const double pitch = std::clamp(options_.trim_pitch_rad + std::atan2(climb_wanted, speed) +
                                      0.03 * (climb_wanted - climb) + turn_pitch,
                                  -options_.max_pitch_rad, options_.max_pitch_rad);
  const double airspeed_wanted =
      target.airspeed_m_s > 0.0 ? target.airspeed_m_s : options_.cruise_airspeed_m_s;
  const double speed_error = airspeed_wanted - estimate.airspeed_m_s;
  if (dt_s > 0.0) {
    speed_integral_ =
        std::clamp(speed_integral_ + options_.speed_integral_gain * speed_error * dt_s, -0.3, 0.3);
  }
  SurfaceCommands out = attitude(estimate, bank, pitch);
  out.throttle = std::clamp(options_.trim_throttle + options_.speed_gain * speed_error +
                                speed_integral_ + options_.climb_throttle_gain * climb_wanted,
                            0.0, 1.0);
  return out;
}

SurfaceCommands Controller::take_off(const Estimate& estimate, double /*dt_s*/) {
  const bool flying = estimate.airspeed_m_s > 0.7 * options_.cruise_airspeed_m_s;
  SurfaceCommands out = attitude(estimate, 0.0, flying ? 0.17 : 0.03);
  out.throttle = 1.0;
  return out;
}

std::array<float, 16> to_px4_outputs(const SurfaceCommands& commands) {
  std::array<float, 16> out{};
  out[2] = static_cast<float>(commands.yaw);
  out[4] = static_cast<float>(commands.throttle);
  out[5] = static_cast<float>(-commands.roll);
  out[6] = static_cast<float>(commands.roll);
  out[7] = static_cast<float>(commands.pitch);
  return out;
}

}  // namespace aerie::autopilot
