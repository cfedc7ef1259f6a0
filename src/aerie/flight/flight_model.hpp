#pragma once
// FlightModel: the UAV's dynamics system (the thesis's JSBSimModel), a thin adapter from the
// flight dynamics engine (aerie/fdm) to the simulation tree.
//
//  - `aircraft` names a JSBSim-format aircraft (file X.xml or folder X/), resolved relative
//    to the scenario file that names it, then to the aerie data directories (the source
//    tree and the install prefix's share/aerie). Each aircraft is loaded once per
//    simulation and shared, immutable, by every UAV that flies it.
//  - At reset the aircraft starts trimmed for level flight at its player's initial
//    altitude, heading and speed (initVelocity; when 0, the `cruise` slot).
//  - It steps at `rate` (120 Hz by default, as the reference): frame k steps until the
//    engine's time reaches k / frameRate, i.e. 2 or 3 steps a frame at 50 Hz.
//  - After stepping it writes its owner's published state (position, velocity, attitude,
//    airspeed). A non-finite state marks the aircraft failed and the player not alive; the
//    others fly on.

#include <filesystem>
#include <memory>
#include <string>

#include "aerie/core/slot.hpp"
#include "aerie/core/system.hpp"
#include "aerie/fdm/aircraft.hpp"
#include "aerie/flight/simap_law.hpp"

namespace aerie::flight {

class SwarmWorld;

class FlightModel final : public core::System {
 public:
  static void declare_slots(core::SlotTable<FlightModel>& t);

  void reset(core::Simulation& sim) override;
  void update_tc(const core::FrameContext& ctx) override;

  // Pilot commands for the next steps (aileron, elevator, rudder -1..1; throttle 0..1).
  void set_controls(const ControlCommands& c);
  const ControlCommands& controls() const { return controls_; }
  const ControlCommands& trim_controls() const { return trim_controls_; }
  double trim_pitch_rad() const { return trim_pitch_rad_; }

  bool failed() const { return state_.failed; }
  // Body rates relative to the Earth (p, q, r), rad/s.
  Vec3 body_rates_rad_s() const { return data_.pqr_rad_s; }
  const fdm::AircraftModel& model() const { return *model_; }
  const fdm::AircraftState& aircraft_state() const { return state_; }
  // The engine's report after the last frame (reference units: ft, deg, kt).
  const fdm::FlightData& flight_data() const { return data_; }
  std::uint64_t steps() const { return steps_; }
  double step_rate_hz() const { return rate_hz_; }

  // Where `aircraft` was found (after reset).
  const std::filesystem::path& aircraft_path() const { return resolved_; }

  // The file a component's form came from (the first "file:line:col" of its origin).
  static std::filesystem::path scenario_file_of(const core::Component& c);
  // Resolves an aircraft name against `scenario_dir` and the data directories.
  static std::filesystem::path resolve_aircraft(const std::string& name,
                                                const std::filesystem::path& scenario_dir);

 private:
  void publish();

  std::string aircraft_ = "aircraft/rascal110";
  double rate_hz_ = 120.0;
  double cruise_mps_ = 23.15;  // 45 kt

  std::filesystem::path resolved_;
  std::shared_ptr<const fdm::AircraftModel> model_;
  fdm::AircraftState state_;
  fdm::FlightData data_;
  ControlCommands controls_;
  ControlCommands trim_controls_;
  double trim_pitch_rad_ = 0.0;
  std::uint64_t steps_ = 0;
};

}  // namespace aerie::flight
