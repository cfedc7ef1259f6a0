#pragma once
// The control laws of SimAP, the simulated PID autopilot of the thesis (4.1.1), as pure
// functions of (aircraft state, waypoint, gains, controller memory, dt), so they can be
// tuned and tested on the flight model without the simulation tree.
//
// Lateral: the course to the waypoint sets a bank command (limited in angle and rate); a PI
// loop with roll-rate damping turns the bank error into aileron; the rudder follows the yaw
// rate of a coordinated turn (g sin(phi) / V) as a yaw damper.
// Longitudinal: the altitude error sets a climb-rate command (limited); a PI loop on climb
// rate gives a pitch command (limited, plus the extra pitch a banked turn needs); a PI loop
// with pitch-rate damping turns the pitch error into elevator.
// Throttle: constant (100 % by default, as in the thesis) or a PI airspeed hold.
// Surface gains scale with (reference airspeed / airspeed)^2, as control power grows with
// dynamic pressure. Signs are those of the Rascal 110 (and JSBSim's usual convention):
// positive aileron rolls right, positive elevator pitches the nose down, positive rudder
// yaws the nose left.

#include "aerie/base/vec3.hpp"
#include "aerie/fdm/aircraft.hpp"

namespace aerie::flight {

// What the autopilot reads from its aircraft. Angles in radians, rates in rad/s (body).
struct PilotInput {
  double north_m = 0.0;  // from the simulation reference point
  double east_m = 0.0;
  double altitude_m = 0.0;  // above mean sea level
  double phi_rad = 0.0;
  double theta_rad = 0.0;
  double psi_rad = 0.0;
  double p_rad_s = 0.0;
  double q_rad_s = 0.0;
  double r_rad_s = 0.0;
  double airspeed_mps = 0.0;
  Vec3 velocity_ned_mps;
};

// Normalised commands: aileron, elevator, rudder in [-1, 1]; throttle in [0, 1] (the engine's
// own struct, as the vehicle interface has it).
using ControlCommands = fdm::Controls;

struct SimAPGains {
  // Lateral
  double heading_to_bank = 1.2;      // rad of bank per rad of course error
  double max_bank_rad = 0.5236;      // 30 deg
  double max_roll_rate_rad_s = 0.7;  // limit on the bank command's rate of change
  double roll_kp = 1.2;              // aileron per rad of bank error
  double roll_ki = 0.3;              // aileron per rad s
  double roll_kd = 0.12;             // aileron per rad/s of roll rate
  double yaw_kp = 0.4;               // rudder per rad/s of yaw-rate error
  // Longitudinal
  double altitude_to_climb = 0.25;  // m/s of climb per m of altitude error
  double max_climb_mps = 3.0;
  double climb_kp = 0.03;         // rad of pitch per m/s of climb-rate error
  double climb_ki = 0.01;         // rad of pitch per m
  double max_pitch_rad = 0.2618;  // 15 deg
  double pitch_kp = 1.5;          // elevator per rad of pitch error
  double pitch_ki = 0.8;          // elevator per rad s
  double pitch_kd = 0.15;         // elevator per rad/s of pitch rate
  // Throttle
  bool airspeed_hold = false;
  double throttle = 1.0;        // constant throttle when airspeed_hold is false
  double airspeed_mps = 23.15;  // airspeed target when airspeed_hold is true (45 kt)
  double speed_kp = 0.08;       // throttle per m/s
  double speed_ki = 0.02;       // throttle per m
  // Gain scheduling
  double reference_airspeed_mps = 23.15;
};

// The controller's memory: integrators and the rate-limited bank command. reset() starts it
// from trimmed controls, so a trimmed aircraft is not kicked on the first step.
struct SimAPMemory {
  double aileron_integral = 0.0;   // aileron offset (normalised)
  double elevator_integral = 0.0;  // elevator offset (normalised)
  double rudder_trim = 0.0;
  double pitch_integral_rad = 0.0;
  double throttle_integral = 0.0;
  double bank_command_rad = 0.0;
  double pitch_trim_rad = 0.0;
  bool started = false;

  void reset(const ControlCommands& trim, double trim_pitch_rad);
};

// The target the autopilot flies to: a horizontal point and an altitude.
struct PilotTarget {
  double north_m = 0.0;
  double east_m = 0.0;
  double altitude_m = 0.0;
};

// One control step of duration dt_s. Never returns a non-finite command: a non-finite input
// gives the memory's trim commands.
ControlCommands simap_step(const SimAPGains& gains, SimAPMemory& memory, const PilotInput& in,
                           const PilotTarget& target, double dt_s);

// Wraps an angle to (-pi, pi].
double wrap_pi(double angle_rad);

}  // namespace aerie::flight
