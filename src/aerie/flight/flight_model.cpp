#include "aerie/flight/flight_model.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "aerie/base/units.hpp"
#include "aerie/core/errors.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/swarm_world.hpp"

#ifndef AERIE_FLIGHT_SOURCE_DATA_DIR
#define AERIE_FLIGHT_SOURCE_DATA_DIR ""
#endif
#ifndef AERIE_FLIGHT_INSTALL_DATA_DIR
#define AERIE_FLIGHT_INSTALL_DATA_DIR ""
#endif

namespace aerie::flight {

namespace {
const core::Registration<VehicleDynamics, core::System> kVehicleDynamicsType{
    "VehicleDynamics",
    "Base of a vehicle's dynamics (the vehicle interface an autopilot sees); abstract in use: "
    "give a FlightModel."};
const core::Registration<FlightModel, VehicleDynamics> kFlightModelType{
    "FlightModel",
    "The UAV's flight dynamics: a JSBSim-format aircraft stepped at `rate` (120 Hz), starting "
    "trimmed in level flight at the player's initial altitude, heading and speed."};

constexpr double kFtToM = units::kFootToMeter;
constexpr double kPsfToPa = 47.880258980335840;      // lbf/ft^2 -> Pa
constexpr double kSlugFt3ToKgM3 = 515.378818393197;  // slug/ft^3 -> kg/m^3
}  // namespace

void VehicleDynamics::declare_slots(core::SlotTable<VehicleDynamics>& /*t*/) {}

void FlightModel::declare_slots(core::SlotTable<FlightModel>& t) {
  t.string("aircraft", &FlightModel::aircraft_,
           "Aircraft file or folder, relative to the scenario, then to the aerie data folders");
  t.frequency("rate", &FlightModel::rate_hz_, "Integration rate of the flight model")
      .range(10, 10000);
  t.speed("cruise", &FlightModel::cruise_mps_, "Trim airspeed when the player's initVelocity is 0")
      .range(1, 300);
  t.identifier(
      "stepPhase", &FlightModel::step_phase_,
      {{"auto", StepPhase::Auto}, {"aligned", StepPhase::Aligned}, {"spread", StepPhase::Spread}},
      "aligned: every engine steps up to each frame's end; spread: staggered by player, "
      "up to one step short, so that every frame carries the same number of steps; "
      "auto (the default): spread in a simulation of 500 players or more");
}

std::filesystem::path FlightModel::resolve_aircraft(const std::string& name,
                                                    const std::filesystem::path& scenario_dir) {
  namespace fs = std::filesystem;
  fs::path p(name);
  std::error_code ec;
  auto usable = [&](const fs::path& candidate) {
    return fs::exists(candidate, ec) || fs::exists(fs::path(candidate.string() + ".xml"), ec);
  };
  if (p.is_absolute()) return p;
  if (!scenario_dir.empty() && usable(scenario_dir / p)) return scenario_dir / p;
  // The data folders: $AERIE_DATA_DIR, the install prefix's share/aerie, the source tree.
  std::string looked = scenario_dir.empty() ? std::string(".") : scenario_dir.string();
  const char* env = std::getenv("AERIE_DATA_DIR");
  for (const char* dir : {env, AERIE_FLIGHT_INSTALL_DATA_DIR, AERIE_FLIGHT_SOURCE_DATA_DIR}) {
    if (dir == nullptr || *dir == '\0') continue;
    if (usable(fs::path(dir) / p)) return fs::path(dir) / p;
    looked += std::string(", ") + dir;
  }
  if (usable(p)) return p;
  throw std::runtime_error("aircraft '" + name + "' not found (looked in " + looked + ")");
}

void FlightModel::reset(core::Simulation& sim) {
  core::Player* p = owner();
  SwarmWorld& world = sim.service<SwarmWorld>();
  try {
    resolved_ = resolve_aircraft(aircraft_, source_dir());
    std::filesystem::path file = resolved_;
    if (!std::filesystem::exists(file) && std::filesystem::exists(file.string() + ".xml")) {
      file = file.string() + ".xml";
    }
    model_ = world.model(file);
  } catch (const std::runtime_error& e) {
    throw core::ScenarioError(*this, e.what());
  }

  const core::PlayerState& init = p->state();
  const double speed_mps = p->init_velocity_mps() > 0.0 ? p->init_velocity_mps() : cruise_mps_;
  const double lat_deg = units::rad_to_deg(init.lat_rad);
  const double lon_deg = units::rad_to_deg(init.lon_rad);
  const fdm::TrimResult* trim = nullptr;
  try {
    trim = &world.trim(*model_, units::mps_to_kt(speed_mps), units::m_to_ft(init.alt_m), lat_deg,
                       lon_deg);
  } catch (const std::runtime_error& e) {
    // The player's initial state is what cannot be flown: say so where the player is.
    std::string why = std::string(e.what()) + " (the initial state of player " +
                      std::to_string(p->id()) + ": initAlt, initVelocity)";
    if (init.alt_m < 1.0) why += "; initAlt is 0 (the default): a UAV starts in flight";
    throw core::ScenarioError(*p, why);
  }
  fdm::InitialState ic = trim->state;
  ic.lat_deg = lat_deg;
  ic.lon_deg = lon_deg;
  ic.alt_msl_ft = units::m_to_ft(init.alt_m);
  ic.psi_rad = init.psi_rad;
  state_ = model_->make_state();
  model_->initialize(state_, ic);
  trim_commands_ = ic.controls;
  trim_pitch_rad_ = ic.theta_rad;
  commands_ = trim_commands_;
  steps_ = 0;
  // The golden ratio's fractions spread any number of players evenly over a step.
  constexpr double kGoldenFraction = 0.6180339887498949;
  const double spread = std::fmod(static_cast<double>(p->index()) * kGoldenFraction, 1.0);
  const bool spreads = step_phase_ == StepPhase::Spread ||
                       (step_phase_ == StepPhase::Auto &&
                        sim.players().size() >= core::Simulation::kPlayersPerWorker);
  step_lag_s_ = spreads ? spread / rate_hz_ : 0.0;
  publish();
}

void FlightModel::hot_memory(core::HotMemory& out) const {
  // The members from aircraft_ on are set-up only (flight_model.hpp): their lines need no fetch.
  const auto* self = reinterpret_cast<const std::byte*>(this);
  out.add(self, static_cast<std::size_t>(reinterpret_cast<const std::byte*>(&aircraft_) - self));
  out.add(state_.props.data(), state_.props.size() * sizeof(double));
}

void FlightModel::command(const ActuatorCommands& c) {
  commands_ = c;
  model_->set_controls(state_, c);
}

void FlightModel::update_tc(const core::FrameContext& ctx) {
  start_frame(ctx, true);
}

void FlightModel::advance_tc(const core::FrameContext& ctx) {
  start_frame(ctx, step_observer_ != nullptr);
}

void FlightModel::start_frame(const core::FrameContext& ctx, bool publish_at_end) {
  step_held_ = false;
  if (!model_ || state_.failed) return;
  // Frame k ends at t_k = k / frameRate; step until the engine's time reaches it.
  frame_end_s_ = ctx.time_s;
  fresh_ = true;  // vehicle_ holds the state the first step starts from
  (void)run_steps(publish_at_end);
}

void FlightModel::publish_tc() {
  if (!publish_pending_) return;
  publish_pending_ = false;
  publish();
}

bool FlightModel::continue_steps() {
  if (!step_held_) return true;
  step_held_ = false;
  model_->step(state_, 1.0 / rate_hz_);  // the held step
  ++steps_;
  if (state_.failed) {
    publish();
    return true;
  }
  return run_steps();
}

bool FlightModel::run_steps(bool publish_at_end) {
  const double dt = 1.0 / rate_hz_;
  while (static_cast<double>(steps_) * dt + step_lag_s_ < frame_end_s_ - 1e-9) {
    if (step_observer_ != nullptr) {
      if (!fresh_) publish();
      fresh_ = false;
      if (!step_observer_->before_step(*this, vehicle_)) {
        step_held_ = true;
        return false;
      }
    }
    model_->step(state_, dt);
    ++steps_;
    if (state_.failed) break;
  }
  if (publish_at_end) {
    publish();
  } else {
    publish_pending_ = true;
  }
  return true;
}

void FlightModel::publish() {
  core::PlayerState& s = owner()->state();
  if (state_.failed) {
    vehicle_.failed = true;
    s.flags = static_cast<std::uint8_t>(s.flags & ~core::player_flags::kAlive);
    return;
  }
  const fdm::VehicleData d = model_->vehicle_data(state_);
  VehicleState& v = vehicle_;
  v.time_s = d.time_s;
  v.position = {units::deg_to_rad(d.lat_deg), units::deg_to_rad(d.lon_deg), d.alt_geod_ft * kFtToM};
  v.altitude_msl_m = d.alt_msl_ft * kFtToM;
  v.position_ned_m = owner()->simulation()->reference().to_ned(v.position);
  v.velocity_ned_mps = d.vned_fps * kFtToM;
  v.phi_rad = units::deg_to_rad(d.phi_deg);
  v.theta_rad = units::deg_to_rad(d.theta_deg);
  v.psi_rad = units::deg_to_rad(d.psi_deg);
  v.body_rates_rad_s = d.pqr_rad_s;
  v.specific_force_body_mps2 = d.force_body_lbf * (kFtToM / model_->mass_slug());
  v.true_airspeed_mps = units::kt_to_mps(d.vtrue_kts);
  v.alpha_rad = units::deg_to_rad(d.alpha_deg);
  v.beta_rad = units::deg_to_rad(d.beta_deg);
  v.dynamic_pressure_pa = d.qbar_psf * kPsfToPa;
  v.static_pressure_pa = d.air.pressure_psf * kPsfToPa;
  v.air_temperature_k = d.air.temperature_R / 1.8;
  v.air_density_kg_m3 = d.air.density_slug_ft3 * kSlugFt3ToKgM3;
  // EAS from the dynamic pressure and sea-level density: sqrt(2 q / rho0).
  v.equivalent_airspeed_mps = std::sqrt(
      2.0 * v.dynamic_pressure_pa / (model_->atmosphere().sea_level_density() * kSlugFt3ToKgM3));
  v.failed = false;

  s.lat_rad = v.position.lat_rad;
  s.lon_rad = v.position.lon_rad;
  s.alt_m = v.position.alt_m;
  s.pos_ned_m = v.position_ned_m;
  s.vel_ned_mps = v.velocity_ned_mps;
  s.phi_rad = v.phi_rad;
  s.theta_rad = v.theta_rad;
  s.psi_rad = v.psi_rad;
  s.tas_mps = v.true_airspeed_mps;
}

}  // namespace aerie::flight
