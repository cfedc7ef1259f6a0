#include "aerie/flight/simap_law.hpp"

#include <algorithm>
#include <cmath>

#include "aerie/base/units.hpp"

namespace aerie::flight {
namespace {
constexpr double kGravity_mps2 = units::kStandardGravity_mps2;
}

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * units::kPi);
  return a <= -units::kPi ? a + 2.0 * units::kPi : a;
}

void SimAPMemory::reset(const ControlCommands& trim, double trim_pitch_rad) {
  aileron_integral = trim.aileron;
  elevator_integral = trim.elevator;
  rudder_trim = trim.rudder;
  throttle_integral = trim.throttle;
  pitch_integral_rad = 0.0;
  bank_command_rad = 0.0;
  pitch_trim_rad = trim_pitch_rad;
  started = true;
}

ControlCommands simap_step(const SimAPGains& g, SimAPMemory& m, const PilotInput& in,
                           const PilotTarget& target, double dt) {
  const bool finite = std::isfinite(in.phi_rad) && std::isfinite(in.theta_rad) &&
                      std::isfinite(in.altitude_m) && std::isfinite(in.airspeed_mps) &&
                      std::isfinite(in.north_m) && std::isfinite(in.east_m) &&
                      std::isfinite(target.north_m) && std::isfinite(target.east_m) &&
                      std::isfinite(target.altitude_m);
  if (!finite || !(dt > 0.0)) {
    return {m.aileron_integral, m.elevator_integral, m.rudder_trim,
            g.airspeed_hold ? m.throttle_integral : g.throttle};
  }
  const double v = std::max(in.airspeed_mps, 5.0);
  const double schedule = std::clamp(std::pow(g.reference_airspeed_mps / v, 2.0), 0.15, 2.0);

  // Lateral: course error -> bank command -> aileron; yaw damper on the coordinated rate.
  const double ground_speed = std::hypot(in.velocity_ned_mps.x, in.velocity_ned_mps.y);
  const double track =
      ground_speed > 1.0 ? std::atan2(in.velocity_ned_mps.y, in.velocity_ned_mps.x) : in.psi_rad;
  const double dn = target.north_m - in.north_m;
  const double de = target.east_m - in.east_m;
  const double course = (dn == 0.0 && de == 0.0) ? track : std::atan2(de, dn);
  const double course_error = wrap_pi(course - track);
  const double bank_wanted =
      std::clamp(g.heading_to_bank * course_error, -g.max_bank_rad, g.max_bank_rad);
  const double max_step = g.max_roll_rate_rad_s * dt;
  m.bank_command_rad += std::clamp(bank_wanted - m.bank_command_rad, -max_step, max_step);
  const double bank_error = m.bank_command_rad - in.phi_rad;
  m.aileron_integral =
      std::clamp(m.aileron_integral + g.roll_ki * schedule * bank_error * dt, -0.5, 0.5);
  const double aileron =
      g.roll_kp * schedule * bank_error - g.roll_kd * schedule * in.p_rad_s + m.aileron_integral;
  const double r_wanted = kGravity_mps2 * std::sin(in.phi_rad) / v;
  const double rudder = m.rudder_trim - g.yaw_kp * schedule * (r_wanted - in.r_rad_s);

  // Longitudinal: altitude -> climb rate -> pitch -> elevator (positive elevator: nose down).
  const double climb = -in.velocity_ned_mps.z;
  const double climb_wanted = std::clamp(g.altitude_to_climb * (target.altitude_m - in.altitude_m),
                                         -g.max_climb_mps, g.max_climb_mps);
  const double climb_error = climb_wanted - climb;
  m.pitch_integral_rad = std::clamp(m.pitch_integral_rad + g.climb_ki * climb_error * dt,
                                    -g.max_pitch_rad, g.max_pitch_rad);
  const double pitch_wanted =
      std::clamp(m.pitch_trim_rad + g.climb_kp * climb_error + m.pitch_integral_rad,
                 -g.max_pitch_rad, g.max_pitch_rad);
  const double pitch_error = pitch_wanted - in.theta_rad;
  m.elevator_integral =
      std::clamp(m.elevator_integral - g.pitch_ki * schedule * pitch_error * dt, -0.8, 0.8);
  const double elevator = m.elevator_integral - g.pitch_kp * schedule * pitch_error +
                          g.pitch_kd * schedule * in.q_rad_s;

  double throttle = g.throttle;
  if (g.airspeed_hold) {
    const double speed_error = g.airspeed_mps - in.airspeed_mps;
    m.throttle_integral = std::clamp(m.throttle_integral + g.speed_ki * speed_error * dt, 0.0, 1.0);
    throttle = m.throttle_integral + g.speed_kp * speed_error;
  }
  return {std::clamp(aileron, -1.0, 1.0), std::clamp(elevator, -1.0, 1.0),
          std::clamp(rudder, -1.0, 1.0), std::clamp(throttle, 0.0, 1.0)};
}

}  // namespace aerie::flight
