#pragma once
// FlightModel: the UAV's dynamics system (the thesis's JSBSimModel), a thin adapter from the
// flight dynamics engine (aerie/fdm) to the vehicle interface (vehicle.hpp).
//
//  - `aircraft` names a JSBSim-format aircraft (file X.xml or folder X/), resolved relative
//    to the folder of the scenario file that names it, then to the aerie data directories
//    ($AERIE_DATA_DIR, the install prefix's share/aerie, the source tree). Each aircraft is
//    loaded once per simulation and shared, immutable, by every UAV that flies it (the
//    simulation's SwarmWorld service).
//  - At reset the aircraft starts trimmed for level flight at its player's initial
//    altitude, heading and speed (initVelocity; when 0, the `cruise` slot). An aircraft that
//    cannot be found, loaded or trimmed there is a scenario error at this component.
//  - It steps at `rate` (120 Hz by default, as the reference): frame k steps until the
//    engine's time reaches k / frameRate, i.e. 2 or 3 steps a frame at 50 Hz.
//  - `stepPhase: spread` staggers that schedule by player: player i's engine stops each frame
//    up to one step short of the frame's end, by a fraction frac(0.618.. i) of a step. At 50 Hz
//    every UAV still takes 2 or 3 steps a frame, but no longer all in the same frames: a
//    frame's total work is the same in every frame instead of 1.5 times larger in the
//    two frames in five that take 3 steps for every UAV (what bounds a large swarm's
//    worst frame). The state a UAV publishes is at its engine's time, within one step of the
//    frame's end either way; the engine itself steps exactly as with `aligned`. The default,
//    `auto`, spreads in a simulation of 500 players or more (where the worst frame bounds
//    real time, and where a second TC worker is chosen) and aligns below, so a small swarm
//    flies exactly as before.
//  - After stepping it fills the vehicle state (SI) and its owner's published state. A
//    failed aircraft (non-finite, or out of the engine's envelope) marks the player not
//    alive; the others fly on.

#include <filesystem>
#include <memory>
#include <string>

#include "aerie/core/slot.hpp"
#include "aerie/fdm/aircraft.hpp"
#include "aerie/flight/vehicle.hpp"

namespace aerie::flight {

class FlightModel final : public VehicleDynamics {
 public:
  static void declare_slots(core::SlotTable<FlightModel>& t);

  void reset(core::Simulation& sim) override;
  void update_tc(const core::FrameContext& ctx) override;
  bool continue_steps() override;
  // With a step observer, advance_tc is update_tc (each step is published for the observer)
  // and publish_tc does nothing.
  void advance_tc(const core::FrameContext& ctx) override;
  void publish_tc() override;
  // This object's frame members (not its set-up ones) and the engine's property array (its
  // per-aircraft state beside the EOM).
  void hot_memory(core::HotMemory& out) const override;

  // The vehicle interface.
  const VehicleState& vehicle_state() const override { return vehicle_; }
  void command(const ActuatorCommands& c) override;
  const ActuatorCommands& commands() const override { return commands_; }
  const ActuatorCommands& trim_commands() const override { return trim_commands_; }
  double trim_pitch_rad() const override { return trim_pitch_rad_; }

  // The engine behind it, for tools and tests that compare with the reference (its units).
  const fdm::AircraftModel& model() const { return *model_; }
  const fdm::AircraftState& aircraft_state() const { return state_; }
  std::uint64_t steps() const { return steps_; }
  double step_rate_hz() const { return rate_hz_; }
  // Where `aircraft` was found (after reset).
  const std::filesystem::path& aircraft_path() const { return resolved_; }

  // Resolves an aircraft name against `scenario_dir` and the data directories; throws
  // std::runtime_error naming the places it looked.
  static std::filesystem::path resolve_aircraft(const std::string& name,
                                                const std::filesystem::path& scenario_dir);

 private:
  void publish();
  // Frame k's steps (update_tc, advance_tc).
  void start_frame(const core::FrameContext& ctx, bool publish_at_end);
  // Steps until frame_end_s_ or until the observer holds a step; true when done. Publishes
  // at the end unless `publish_at_end` is false (then publish_pending_ says it is due).
  bool run_steps(bool publish_at_end = true);

  enum class StepPhase : std::uint8_t { Auto, Aligned, Spread };

  // What a frame reads or writes, first: hot_memory lists the object up to aircraft_.
  std::shared_ptr<const fdm::AircraftModel> model_;
  double rate_hz_ = 120.0;
  double step_lag_s_ = 0.0;  // how far short of each frame's end this engine stops
  fdm::AircraftState state_;
  VehicleState vehicle_;
  ActuatorCommands commands_;
  std::uint64_t steps_ = 0;
  double frame_end_s_ = 0.0;      // the frame being stepped ends here
  bool fresh_ = true;             // vehicle_ holds the state the next step starts from
  bool publish_pending_ = false;  // advance_tc stepped: publish_tc publishes

  // Set-up only (slots, reset, the autopilot's engage): no frame reads these.
  std::string aircraft_ = "aircraft/rascal110";
  StepPhase step_phase_ = StepPhase::Auto;
  double cruise_mps_ = 23.15;  // 45 kt
  std::filesystem::path resolved_;
  ActuatorCommands trim_commands_;
  double trim_pitch_rad_ = 0.0;
};

}  // namespace aerie::flight
