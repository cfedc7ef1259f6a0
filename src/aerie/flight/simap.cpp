#include "aerie/flight/simap.hpp"

#include <cmath>

#include "aerie/base/units.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"

namespace aerie::flight {

namespace {
const core::Registration<SimAP, SwarmAutopilot> kSimAPType{
    "SimAP",
    "Simulated PID autopilot (thesis 4.1.1): heading to the waypoint by bank (coordinated rudder), "
    "altitude by pitch, constant throttle or airspeed hold. Defaults tuned for the Rascal 110."};

constexpr double kLoiterLead_rad = 0.7;  // how far ahead on the circle the steer point leads
}  // namespace

void SimAP::declare_slots(core::SlotTable<SimAP>& t) {
  using units::kDegToRad;
  constexpr double kAngle = units::kPi / 2;
  t.number("headingGain", &SimAP::heading_to_bank, "Bank command per course error (rad/rad)")
      .range(0, 20);
  t.angle("maxBank", &SimAP::max_bank_rad, "Bank limit; bare: degrees")
      .range(0, 1.3)
      .bare("Degrees", kDegToRad);
  t.angle("maxRollRate", &SimAP::max_roll_rate_rad_s,
          "Limit on the bank command's rate, per second; bare: degrees per second")
      .range(0.01, 10)
      .bare("Degrees", kDegToRad);
  t.number("rollKp", &SimAP::roll_kp, "Aileron per rad of bank error").range(0, 50);
  t.number("rollKi", &SimAP::roll_ki, "Aileron per rad s of bank error").range(0, 50);
  t.number("rollKd", &SimAP::roll_kd, "Aileron per rad/s of roll rate").range(0, 50);
  t.number("yawKp", &SimAP::yaw_kp, "Rudder per rad/s of yaw-rate error (coordination)")
      .range(0, 50);
  t.number("altitudeGain", &SimAP::altitude_to_climb, "Climb rate per altitude error (1/s)")
      .range(0, 10);
  t.speed("maxClimbRate", &SimAP::max_climb_mps, "Limit on the commanded climb or sink rate")
      .range(0.1, 50);
  t.number("climbKp", &SimAP::climb_kp, "Pitch (rad) per m/s of climb-rate error").range(0, 10);
  t.number("climbKi", &SimAP::climb_ki, "Pitch (rad) per m of climb error").range(0, 10);
  t.angle("maxPitch", &SimAP::max_pitch_rad, "Pitch limit; bare: degrees")
      .range(0, kAngle)
      .bare("Degrees", kDegToRad);
  t.number("pitchKp", &SimAP::pitch_kp, "Elevator per rad of pitch error").range(0, 50);
  t.number("pitchKi", &SimAP::pitch_ki, "Elevator per rad s of pitch error").range(0, 50);
  t.number("pitchKd", &SimAP::pitch_kd, "Elevator per rad/s of pitch rate").range(0, 50);
  t.boolean("airspeedHold", &SimAP::airspeed_hold,
            "Hold `airspeed` with the throttle instead of a constant throttle");
  t.number("throttle", &SimAP::throttle, "Constant throttle, 0..1 (1: the thesis's 100 %)")
      .range(0, 1);
  t.speed("airspeed", &SimAP::airspeed_mps, "Airspeed held when airspeedHold is true")
      .range(1, 200);
  t.number("speedKp", &SimAP::speed_kp, "Throttle per m/s of airspeed error").range(0, 10);
  t.number("speedKi", &SimAP::speed_ki, "Throttle per m of airspeed error").range(0, 10);
  t.speed("referenceAirspeed", &SimAP::reference_airspeed_mps,
          "Airspeed the surface gains are tuned at; they scale with (reference/airspeed)^2")
      .range(1, 200);
}

void SimAP::engage(VehicleDynamics& vehicle) {
  SwarmAutopilot::engage(vehicle);
  memory_.reset(vehicle.trim_commands(), vehicle.trim_pitch_rad());
  commands_ = vehicle.trim_commands();
}

PilotTarget SimAP::steer_point(const VehicleState& own) {
  const DynamicWaypoint& wp = waypoint();
  if (!wp.valid) {
    // Nothing to fly to yet: straight ahead at the current altitude.
    return {own.position_ned_m.x + 1000.0 * std::cos(own.psi_rad),
            own.position_ned_m.y + 1000.0 * std::sin(own.psi_rad), own.position.alt_m};
  }
  const double dn = own.position_ned_m.x - wp.ned_m.x;
  const double de = own.position_ned_m.y - wp.ned_m.y;
  const double d = std::hypot(dn, de);
  const double r = loiter_radius_m();
  // Circle a loiter point, or a chased waypoint once reached, until the waypoint moves.
  if (mode() == AutopilotMode::Loiter) {
    loitering_ = true;
  } else if (mode() == AutopilotMode::Waypoint && d <= r) {
    loitering_ = true;
    loiter_centre_ = wp.ned_m;
  }
  if (loitering_ && mode() != AutopilotMode::Loiter && norm(wp.ned_m - loiter_centre_) > 1.0) {
    loitering_ = false;
  }
  if (!loitering_) return {wp.ned_m.x, wp.ned_m.y, wp.geodetic.alt_m};
  // A point on the circle ahead of the UAV (clockwise seen from above).
  const double a = (d > 1e-6 ? std::atan2(de, dn) : own.psi_rad) + kLoiterLead_rad;
  return {wp.ned_m.x + r * std::cos(a), wp.ned_m.y + r * std::sin(a), wp.geodetic.alt_m};
}

void SimAP::update_tc(const core::FrameContext& ctx) {
  VehicleDynamics* v = vehicle();
  if (v == nullptr || v->failed()) return;
  const VehicleState& own = v->vehicle_state();
  target_ = steer_point(own);
  PilotInput in;
  in.north_m = own.position_ned_m.x;
  in.east_m = own.position_ned_m.y;
  in.altitude_m = own.position.alt_m;
  in.phi_rad = own.phi_rad;
  in.theta_rad = own.theta_rad;
  in.psi_rad = own.psi_rad;
  in.p_rad_s = own.body_rates_rad_s.x;
  in.q_rad_s = own.body_rates_rad_s.y;
  in.r_rad_s = own.body_rates_rad_s.z;
  in.airspeed_mps = own.true_airspeed_mps;
  in.velocity_ned_mps = own.velocity_ned_mps;
  commands_ = simap_step(gains(), memory_, in, target_, ctx.dt_s);
  v->command(commands_);
}

}  // namespace aerie::flight
