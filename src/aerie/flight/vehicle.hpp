#pragma once
// The vehicle interface: what a vehicle's dynamics give an autopilot, and what they take from
// it (compare ArduPilot SITL's fill_fdm() / update(sitl_input)). Every autopilot, simulated
// (SimAP) or a bridge to hardware (PixhawkAP), stands on this and never on a concrete flight
// model, so a new dynamics model or a new autopilot plugs in without touching the other.
//
// Units are SI and carried in the names; frames are the simulation's local NED (from its
// reference point) and the body axes (x forward, y right, z down).

#include "aerie/base/geodesy.hpp"
#include "aerie/base/vec3.hpp"
#include "aerie/core/system.hpp"
#include "aerie/fdm/aircraft.hpp"

namespace aerie::flight {

// Normalised actuator commands, the flight dynamics engine's own struct: aileron, elevator,
// rudder in [-1, 1] (positive: roll right, nose down, nose left), throttle in [0, 1].
using ActuatorCommands = fdm::Controls;

// What the vehicle gives an autopilot after each step.
struct VehicleState {
  double time_s = 0.0;
  geo::Geodetic position;       // latitude, longitude (rad), altitude above the ellipsoid (m)
  double altitude_msl_m = 0.0;  // above mean sea level
  Vec3 position_ned_m;          // from the simulation's reference point
  Vec3 velocity_ned_mps;        // relative to the Earth
  double phi_rad = 0.0;         // roll, pitch, heading (true) of the body in the NED frame
  double theta_rad = 0.0;
  double psi_rad = 0.0;
  Vec3 body_rates_rad_s;          // p, q, r relative to the Earth, body axes (gyroscope)
  Vec3 specific_force_body_mps2;  // non-gravitational force per mass, body axes (accelerometer)
  // Air data (still air: airspeed is ground speed relative to the air mass at rest).
  double true_airspeed_mps = 0.0;
  double equivalent_airspeed_mps = 0.0;
  double alpha_rad = 0.0;  // angle of attack
  double beta_rad = 0.0;   // sideslip
  double dynamic_pressure_pa = 0.0;
  double static_pressure_pa = 0.0;
  double air_temperature_k = 0.0;
  double air_density_kg_m3 = 0.0;
  bool failed = false;  // the vehicle no longer flies (crashed, or left its envelope)
};

class VehicleDynamics;

// Sees every step of a vehicle's dynamics, for an autopilot that runs at the dynamics' rate
// rather than the frame's: PixhawkAP sends its sensors and applies the autopilot's answer at
// every step, as PX4's simulators do.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // Before each step, with the state that step starts from; may call vehicle.command().
  // Returns true to take the step now. False holds it: the dynamics' update_tc returns with
  // the step not taken (step_held()), and whoever drives the observer finishes the frame later
  // in the same frame, on the same thread, with continue_steps(). Hardware in the loop holds
  // a step while its autopilot answers, so that several UAVs' round trips overlap; an observer
  // that nobody drives so must return true.
  virtual bool before_step(VehicleDynamics& vehicle, const VehicleState& state) = 0;
};

// A vehicle's dynamics system (the UAV's `dynamicsModel`). FlightModel is one.
class VehicleDynamics : public core::System {
 public:
  static void declare_slots(core::SlotTable<VehicleDynamics>& t);  // none of its own

  // The state after the last step (valid after reset).
  virtual const VehicleState& vehicle_state() const = 0;
  // Commands for the following steps.
  virtual void command(const ActuatorCommands& commands) = 0;
  virtual const ActuatorCommands& commands() const = 0;
  // The commands and pitch the vehicle started trimmed with, so that an autopilot engaging at
  // the start does not kick it.
  virtual const ActuatorCommands& trim_commands() const = 0;
  virtual double trim_pitch_rad() const = 0;

  bool failed() const { return vehicle_state().failed; }

  // One observer (or none) called before each step; set during set-up (engage).
  void set_step_observer(StepObserver* observer) { step_observer_ = observer; }

  // After the observer held a step (before_step returned false): takes that step and the
  // frame's remaining ones, asking the observer before each. False when it held one again;
  // true when the frame's steps are done and the state is published.
  virtual bool continue_steps() { return true; }
  bool step_held() const { return step_held_; }

  // update_tc in two halves, for a player that runs its players' dynamics stage by stage
  // (UAV, core/player.hpp tc_stages): advance_tc takes the frame's steps, publish_tc then
  // fills the vehicle state and the owner's state, so that the steps of a chunk of players
  // run back to back, then their publications. Nothing may read the vehicle state between
  // the two. The default: advance_tc is update_tc and publish_tc does nothing.
  virtual void advance_tc(const core::FrameContext& ctx) { update_tc(ctx); }
  virtual void publish_tc() {}

 protected:
  StepObserver* step_observer_ = nullptr;
  bool step_held_ = false;
};

}  // namespace aerie::flight
