#include "aerie/flight/flight_model.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

#include "aerie/base/units.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/swarm_world.hpp"
#include "aerie/flight/uav.hpp"

#ifndef AERIE_FLIGHT_SOURCE_DATA_DIR
#define AERIE_FLIGHT_SOURCE_DATA_DIR ""
#endif
#ifndef AERIE_FLIGHT_INSTALL_DATA_DIR
#define AERIE_FLIGHT_INSTALL_DATA_DIR ""
#endif

namespace aerie::flight {

namespace {
const core::Registration<FlightModel, core::System> kFlightModelType{
    "FlightModel",
    "The UAV's flight dynamics: a JSBSim-format aircraft stepped at `rate` (120 Hz), starting "
    "trimmed in level flight at the player's initial altitude, heading and speed."};

constexpr double kFtToM = units::kFootToMeter;
}  // namespace

void FlightModel::declare_slots(core::SlotTable<FlightModel>& t) {
  t.string("aircraft", &FlightModel::aircraft_,
           "Aircraft file or folder, relative to the scenario, then to the aerie data folders");
  t.frequency("rate", &FlightModel::rate_hz_, "Integration rate of the flight model")
      .range(10, 10000);
  t.speed("cruise", &FlightModel::cruise_mps_, "Trim airspeed when the player's initVelocity is 0")
      .range(1, 300);
}

std::filesystem::path FlightModel::scenario_file_of(const core::Component& c) {
  // origin() is "file:line:col ..." for the innermost file; cut at the first ":<digit>".
  const std::string& o = c.origin();
  for (std::size_t i = 0; i + 1 < o.size(); ++i) {
    if (o[i] == ':' && std::isdigit(static_cast<unsigned char>(o[i + 1])) != 0) {
      return std::filesystem::path(o.substr(0, i));
    }
  }
  return {};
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

void FlightModel::reset(core::Simulation& /*sim*/) {
  core::Player* p = owner();
  auto* uav = dynamic_cast<UAV*>(p);
  if (uav == nullptr) throw std::runtime_error(origin() + ": FlightModel needs a UAV owner");
  SwarmWorld& world = uav->world();
  resolved_ = resolve_aircraft(aircraft_, scenario_file_of(*this).parent_path());
  std::filesystem::path file = resolved_;
  if (!std::filesystem::exists(file) && std::filesystem::exists(file.string() + ".xml")) {
    file = file.string() + ".xml";
  }
  model_ = world.model(file);

  const core::PlayerState& init = p->state();
  const double speed_mps = p->init_velocity_mps() > 0.0 ? p->init_velocity_mps() : cruise_mps_;
  const double lat_deg = units::rad_to_deg(init.lat_rad);
  const double lon_deg = units::rad_to_deg(init.lon_rad);
  const fdm::TrimResult& trim = world.trim(*model_, units::mps_to_kt(speed_mps),
                                           units::m_to_ft(init.alt_m), lat_deg, lon_deg);
  fdm::InitialState ic = trim.state;
  ic.lat_deg = lat_deg;
  ic.lon_deg = lon_deg;
  ic.alt_msl_ft = units::m_to_ft(init.alt_m);
  ic.psi_rad = init.psi_rad;
  state_ = model_->make_state();
  model_->initialize(state_, ic);
  trim_controls_ = {ic.controls.aileron, ic.controls.elevator, ic.controls.rudder,
                    ic.controls.throttle};
  trim_pitch_rad_ = ic.theta_rad;
  controls_ = trim_controls_;
  steps_ = 0;
  publish();
}

void FlightModel::set_controls(const ControlCommands& c) {
  controls_ = c;
  model_->set_controls(state_, {c.aileron, c.elevator, c.rudder, c.throttle});
}

void FlightModel::update_tc(const core::FrameContext& ctx) {
  if (!model_ || state_.failed) return;
  const double dt = 1.0 / rate_hz_;
  // Frame k ends at t_k = k / frameRate; step until the engine's time reaches it.
  while (static_cast<double>(steps_) * dt < ctx.time_s - 1e-9) {
    model_->step(state_, dt);
    ++steps_;
    if (state_.failed) break;
  }
  publish();
}

void FlightModel::publish() {
  core::PlayerState& s = owner()->state();
  if (state_.failed) {
    s.flags = static_cast<std::uint8_t>(s.flags & ~core::player_flags::kAlive);
    return;
  }
  data_ = model_->data(state_);
  const geo::Geodetic g{units::deg_to_rad(data_.lat_deg), units::deg_to_rad(data_.lon_deg),
                        data_.alt_geod_ft * kFtToM};
  s.lat_rad = g.lat_rad;
  s.lon_rad = g.lon_rad;
  s.alt_m = g.alt_m;
  s.pos_ned_m = owner()->simulation()->reference().to_ned(g);
  s.vel_ned_mps = data_.vned_fps * kFtToM;
  s.phi_rad = units::deg_to_rad(data_.phi_deg);
  s.theta_rad = units::deg_to_rad(data_.theta_deg);
  s.psi_rad = units::deg_to_rad(data_.psi_deg);
  s.tas_mps = units::kt_to_mps(data_.vtrue_kts);
}

}  // namespace aerie::flight
