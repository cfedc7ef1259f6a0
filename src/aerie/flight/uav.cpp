#include "aerie/flight/uav.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/flight_model.hpp"
#include "aerie/flight/navigation.hpp"
#include "aerie/flight/onboard_control_agent.hpp"
#include "aerie/flight/swarm_autopilot.hpp"
#include "aerie/flight/swarm_world.hpp"

namespace aerie::flight {

namespace {
const core::Registration<UAV, core::Player> kUavType{
    "UAV",
    "An unmanned air vehicle: dynamicsModel (FlightModel), pilot (a SwarmAutopilot such as "
    "SimAP), oca (an OnboardControlAgent such as ReynoldsAgent) and nav (a Navigation route)."};
}  // namespace

void UAV::declare_slots(core::SlotTable<UAV>& t) {
  t.component("dynamicsModel", &UAV::dynamics_,
              "Flight dynamics, e.g. ( FlightModel aircraft: \"aircraft/rascal110\" )");
  t.component("pilot", &UAV::pilot_, "The autopilot (any SwarmAutopilot, e.g. SimAP)");
  t.component("oca", &UAV::oca_, "The onboard control agent (any OnboardControlAgent)");
  t.component("nav", &UAV::nav_, "A Navigation route, flown when no agent sets the waypoint");
}

void UAV::reset(core::Simulation& sim, std::size_t index, std::uint16_t type_index) {
  // Share one SwarmWorld per simulation: take the first earlier UAV's, or start it.
  world_.reset();
  for (core::Player* p : sim.players()) {
    if (p == this) break;
    if (auto* u = dynamic_cast<UAV*>(p); u != nullptr && u->world_) {
      world_ = u->world_;
      break;
    }
  }
  if (!world_) world_ = std::make_shared<SwarmWorld>();

  core::Player::reset(sim, index, type_index);  // resets every system (trims the dynamics)
  extra_.clear();
  for (const auto& child : children()) {
    auto* s = dynamic_cast<core::System*>(child.get());
    if (s != nullptr && s != dynamics_ && s != pilot_ && s != oca_ && s != nav_) {
      extra_.push_back(s);
    }
  }
  if (pilot_ != nullptr && dynamics_ != nullptr) {
    pilot_->engage(*dynamics_, dynamics_->trim_controls(), dynamics_->trim_pitch_rad());
    if (nav_ != nullptr && oca_ == nullptr && pilot_->mode() == AutopilotMode::Waypoint) {
      pilot_->set_mode(AutopilotMode::Route);
    }
  }
}

void UAV::update_tc(const core::FrameContext& ctx) {
  if (nav_ != nullptr && pilot_ != nullptr && (oca_ == nullptr || !oca_->has_waypoint())) {
    nav_->steer(state(), *pilot_);
  }
  if (pilot_ != nullptr) pilot_->update_tc(ctx);
  if (oca_ != nullptr) oca_->update_tc(ctx);
  if (dynamics_ != nullptr) {
    dynamics_->update_tc(ctx);
  } else {
    integrate_constant_velocity(ctx.dt_s);
  }
  for (core::System* s : extra_) s->update_tc(ctx);
}

}  // namespace aerie::flight
