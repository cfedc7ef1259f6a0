#pragma once
// The stand-in's fixed-wing flight controller: guidance to a target point, then attitude,
// altitude and airspeed loops, giving normalised surface and throttle commands.
//
// - Lateral guidance: a vector field toward the target that becomes a clockwise orbit of
//   `loiter_radius_m` (0 flies straight at the point): desired course = bearing from the
//   point + 90 degrees + atan(k (d - R) / R); the course error (GPS course) gives a bank
//   angle, limited to max_bank_rad, with the orbit's bank as feed-forward.
// - Longitudinal ("TECS-lite"): altitude error gives a climb rate, limited, and a pitch angle;
//   airspeed error and climb give throttle around its trim, with a slow integrator.
// - Attitude: proportional-derivative loops on the estimated roll and pitch, a yaw damper.
//
// Outputs follow the usual positive senses: roll right, pitch up, yaw right, in [-1, 1];
// throttle in [0, 1]. to_px4_outputs() puts them on PX4 airframe 1033's outputs.

#include <array>

#include "aerie/base/vec3.hpp"
#include "estimator.hpp"

namespace aerie::autopilot {

struct ControllerOptions {
  double cruise_airspeed_m_s = 20.0;
  double trim_throttle = 0.55;
  double trim_pitch_rad = 0.04;
  double max_bank_rad = 0.6;    // about 35 degrees
  double max_pitch_rad = 0.35;  // about 20 degrees
  double max_climb_m_s = 4.0;
  double course_gain_per_s = 0.6;
  double orbit_gain = 1.5;
  double altitude_gain_per_s = 0.3;
  double roll_gain = 0.9;
  double roll_rate_gain = 0.15;
  double pitch_gain = 1.4;
  double pitch_rate_gain = 0.25;
  double yaw_damper_gain = 0.3;
  double speed_gain = 0.08;
  double speed_integral_gain = 0.02;
  double climb_throttle_gain = 0.06;
};

struct Target {
  Vec3 position_ned_m;  // z is ignored: altitude below
  double altitude_amsl_m = 0.0;
  double loiter_radius_m = 80.0;  // 0: fly straight at the point
  double airspeed_m_s = 0.0;      // 0: cruise
};

struct SurfaceCommands {
  double roll = 0.0;      // [-1, 1], positive rolls right
  double pitch = 0.0;     // [-1, 1], positive pitches up
  double yaw = 0.0;       // [-1, 1], positive yaws right
  double throttle = 0.0;  // [0, 1]
};

class Controller {
 public:
  explicit Controller(ControllerOptions options = {}) : options_(options) {}

  // Flies toward `target`; dt_s since the previous call (0 skips the integrators).
  SurfaceCommands fly(const Estimate& estimate, const Target& target, double dt_s);
  // Takeoff: wings level on the current course, full throttle, nose up once flying.
  SurfaceCommands take_off(const Estimate& estimate, double dt_s);
  void reset() { speed_integral_ = 0.0; }

  double desired_course_rad(const Estimate& estimate, const Target& target) const;
  const ControllerOptions& options() const { return options_; }

 private:
  SurfaceCommands attitude(const Estimate& estimate, double roll_rad, double pitch_rad) const;

  ControllerOptions options_;
  double speed_integral_ = 0.0;
};

// PX4 airframe 1033 (JSBSim Rascal) outputs, 0-based: 2 rudder, 4 throttle, 5 left aileron,
// 6 right aileron, 7 elevator, with PX4's torque signs (left aileron opposite to roll), so that
// a simulator applying rudder = -out[2], aileron = -out[5], elevator = -out[7],
// throttle = out[4] (px4-jsbsim-bridge's Rascal) sees JSBSim's senses.
std::array<float, 16> to_px4_outputs(const SurfaceCommands& commands);

}  // namespace aerie::autopilot
