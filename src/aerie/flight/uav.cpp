#include "aerie/flight/uav.hpp"

#include <array>
#include <cstring>

#include "aerie/core/factory.hpp"
#include "aerie/core/phase_timer.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/navigation.hpp"
#include "aerie/flight/onboard_control_agent.hpp"
#include "aerie/flight/swarm_autopilot.hpp"
#include "aerie/flight/tags.hpp"
#include "aerie/flight/uav_detail.hpp"
#include "aerie/flight/vehicle.hpp"

namespace aerie::flight {

namespace {
const core::Registration<UAV, core::Player> kUavType{
    "UAV",
    "An unmanned air vehicle: dynamicsModel (FlightModel), pilot (a SwarmAutopilot such as "
    "SimAP), oca (an OnboardControlAgent such as ReynoldsAgent) and nav (a Navigation route)."};
static_assert(static_cast<int>(AutopilotMode::Waypoint) + 1 ==
                  static_cast<int>(PublishedMode::Waypoint) &&
              static_cast<int>(AutopilotMode::Loiter) + 1 ==
                  static_cast<int>(PublishedMode::Loiter));
// The phases of a UAV's frame in the stats' phases_ms (core/phase_timer.hpp).
const core::PhaseId kDynamicsPhase = core::register_phase("dynamics");
const core::PhaseId kAutopilotPhase = core::register_phase("autopilot");
}  // namespace

void UAV::declare_slots(core::SlotTable<UAV>& t) {
  t.component(
      "dynamicsModel", &UAV::dynamics_,
      "The dynamics (any VehicleDynamics), e.g. ( FlightModel aircraft: \"aircraft/rascal110\" )");
  t.component("pilot", &UAV::pilot_, "The autopilot (any SwarmAutopilot, e.g. SimAP)");
  t.component("oca", &UAV::oca_, "The onboard control agent (any OnboardControlAgent)");
  t.component("nav", &UAV::nav_, "A Navigation route, flown when no agent sets the waypoint");
}

std::uint8_t UAV::tags() const {
  return kUavTag;
}

std::string UAV::role() const {
  if (oca_ != nullptr) {
    const std::string_view type = oca_->type_name();
    return type == "ReynoldsAgent" ? std::string("swarm") : std::string(type);
  }
  return nav_ != nullptr ? "navigator" : "uav";
}

void UAV::write_detail(std::span<std::byte> detail) const {
  if (detail.size() < sizeof(UavDetail)) return;
  UavDetail d;
  if (pilot_ != nullptr) {
    d.mode = static_cast<PublishedMode>(static_cast<std::uint8_t>(pilot_->mode()) + 1U);
    const DynamicWaypoint& wp = pilot_->waypoint();
    if (wp.valid) {
      d.flags |= detail_flags::kWaypointValid;
      d.waypoint_ned_m = wp.ned_m;
    }
  }
  if (oca_ != nullptr) oca_->write_detail(d);
  std::memcpy(detail.data(), &d, sizeof d);
}

void UAV::reset(core::Simulation& sim, std::size_t index, std::uint16_t type_index) {
  sim.reserve_player_detail(sizeof(UavDetail));
  core::Player::reset(sim, index, type_index);  // resets every system (trims the dynamics)
  before_dynamics_.clear();
  after_dynamics_.clear();
  for (const auto& child : children()) {
    auto* s = dynamic_cast<core::System*>(child.get());
    if (s == nullptr || s == dynamics_ || s == pilot_ || s == oca_ || s == nav_) continue;
    (s->tc_phase() == core::System::Phase::BeforeDynamics ? before_dynamics_ : after_dynamics_)
        .push_back(s);
  }
  if (pilot_ != nullptr && dynamics_ != nullptr) {
    pilot_->engage(*dynamics_);
    if (nav_ != nullptr && oca_ == nullptr && pilot_->mode() == AutopilotMode::Waypoint) {
      pilot_->set_mode(AutopilotMode::Route);
    }
  }
}

void UAV::hot_memory(core::HotMemory& out) const {
  out.add_object(*this);
  const std::array<const core::System*, 4> own{nav_, pilot_, oca_, dynamics_};
  for (const core::System* s : own) {
    if (s != nullptr) s->hot_memory(out);
  }
  for (const core::System* s : before_dynamics_) s->hot_memory(out);
  for (const core::System* s : after_dynamics_) s->hot_memory(out);
}

bool UAV::begin_tc(const core::FrameContext& ctx) {
  core::lap(update_tc_stage_phase(0));
  run_before_dynamics(ctx);
  core::lap(update_tc_stage_phase(1));
  advance_dynamics(ctx);
  const bool done = finish_dynamics(ctx);
  core::lap(core::phases::kOther);
  return done;
}

core::PhaseId UAV::update_tc_stage_phase(unsigned stage) const {
  return stage == 0 ? kAutopilotPhase : kDynamicsPhase;
}

void UAV::update_tc_stage(const core::FrameContext& ctx, unsigned stage) {
  if (stage == 0) {
    run_before_dynamics(ctx);
  } else if (stage == 1) {
    advance_dynamics(ctx);
  } else {
    (void)finish_dynamics(ctx);
  }
}

void UAV::run_before_dynamics(const core::FrameContext& ctx) {
  if (nav_ != nullptr && pilot_ != nullptr && (oca_ == nullptr || !oca_->has_waypoint())) {
    nav_->steer(state(), *pilot_);
  }
  for (core::System* s : before_dynamics_) s->update_tc(ctx);
  if (pilot_ != nullptr) pilot_->update_tc(ctx);
  if (oca_ != nullptr) oca_->update_tc(ctx);
}

void UAV::advance_dynamics(const core::FrameContext& ctx) {
  if (dynamics_ != nullptr) {
    dynamics_->advance_tc(ctx);
  } else {
    integrate_constant_velocity(ctx.dt_s);
  }
}

bool UAV::finish_dynamics(const core::FrameContext& ctx) {
  if (dynamics_ != nullptr) {
    dynamics_->publish_tc();
    if (dynamics_->step_held()) return false;
  }
  for (core::System* s : after_dynamics_) s->update_tc(ctx);
  return true;
}

bool UAV::continue_tc(const core::FrameContext& ctx) {
  if (dynamics_ == nullptr || !dynamics_->step_held()) return true;  // the frame is done
  if (!dynamics_->continue_steps()) return false;
  for (core::System* s : after_dynamics_) s->update_tc(ctx);
  return true;
}

}  // namespace aerie::flight
