#include "aerie/flight/onboard_control_agent.hpp"

#include <stdexcept>

#include "aerie/core/errors.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/flight/swarm_autopilot.hpp"
#include "aerie/flight/swarm_world.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {

namespace {
const core::Registration<OnboardControlAgent, core::System> kOcaType{
    "OnboardControlAgent",
    "Base of the onboard control agents, where swarm algorithms live: runs in the background "
    "pass at `rate`, sees snapshot k-1 and a neighbour query, sets the dynamic waypoint."};
}  // namespace

const core::PlayerState& AgentView::player(std::uint32_t slot) const {
  return snapshot[world.snapshot_index(slot)];
}

void OnboardControlAgent::declare_slots(core::SlotTable<OnboardControlAgent>& t) {
  t.frequency("rate", &OnboardControlAgent::rate_hz_, "How often the agent decides")
      .range(0.2, 50.0);
  t.time("firstDecisionWithin", &OnboardControlAgent::first_decision_within_s_,
         "The first decision comes within this time of the start, spread over its frames by "
         "player index (at most one period; 0: at the regular phase, up to a period in)")
      .range(0.0, 3600.0);
}

void OnboardControlAgent::reset(core::Simulation& sim) {
  uav_ = dynamic_cast<UAV*>(owner());
  if (uav_ == nullptr) {
    throw core::ScenarioError(*this, std::string(type_name()) +
                                         " is an onboard control agent: it needs a UAV owner "
                                         "(the `oca` slot of a UAV), not a " +
                                         std::string(owner()->type_name()));
  }
  world_ = &sim.service<SwarmWorld>();
  world_->use_neighbours(preferred_cell_m());
  staged_valid_ = false;
  applied_ = false;
  decisions_ = 0;
}

void OnboardControlAgent::update_data(const core::FrameContext& ctx) {
  const SwarmWorld& world = *world_;
  // Built in this frame's stage (SwarmWorld::before_background) from the same snapshot.
  if (world.neighbours_frame() != ctx.previous.frame()) return;
  const NeighbourIndex& index = world.neighbours();
  const std::uint32_t self = world.slot_of(owner()->index());
  if (self == kNoNeighbour) return;  // not alive in the snapshot
  const AgentView view{ctx.previous[owner()->index()], ctx.previous, index, self, world,
                       ctx.previous.time_s()};
  Vec3 wp;
  if (decide(view, wp)) {
    staged_ = wp;
    staged_valid_ = true;
    last_ = wp;
    ++decisions_;
  }
}

void OnboardControlAgent::apply_staged(const core::FrameContext& /*ctx*/) {
  if (!staged_valid_) return;
  staged_valid_ = false;
  publish_staged();
  if (SwarmAutopilot* ap = uav_->pilot()) {
    ap->set_waypoint_ned(staged_);
    applied_ = true;
  }
}

}  // namespace aerie::flight
