#pragma once
// UAV: an air vehicle with the three systems of the thesis's swarm framework (Figure 17):
// `dynamicsModel` (a FlightModel), `pilot` (any SwarmAutopilot) and `oca` (any
// OnboardControlAgent), plus `nav` (a Navigation route). Marked as a UAV in the snapshot so
// agents can ask for UAVs only.
//
// Each frame, in this order: the route feeds the autopilot (when there is no agent, or the
// agent has not produced a waypoint yet), the autopilot computes the controls from the
// UAV's own state, the flight model steps and publishes the new state; then any systems of
// the `systems` list run. The agent works in the background pass (see
// onboard_control_agent.hpp). Without a flight model the UAV moves at constant velocity.

#include <memory>
#include <vector>

#include "aerie/core/player.hpp"

namespace aerie::flight {

class FlightModel;
class SwarmAutopilot;
class OnboardControlAgent;
class Navigation;
class SwarmWorld;

class UAV final : public core::Player {
 public:
  static void declare_slots(core::SlotTable<UAV>& t);

  bool is_uav() const override { return true; }
  void reset(core::Simulation& sim, std::size_t index, std::uint16_t type_index) override;

  FlightModel* dynamics() const { return dynamics_; }
  SwarmAutopilot* pilot() const { return pilot_; }
  OnboardControlAgent* agent() const { return oca_; }
  Navigation* navigation() const { return nav_; }
  // What the simulation's UAVs share (created by the first UAV to reset).
  SwarmWorld& world() const { return *world_; }

 protected:
  void update_tc(const core::FrameContext& ctx) override;

 private:
  FlightModel* dynamics_ = nullptr;
  SwarmAutopilot* pilot_ = nullptr;
  OnboardControlAgent* oca_ = nullptr;
  Navigation* nav_ = nullptr;
  std::vector<core::System*> extra_;
  std::shared_ptr<SwarmWorld> world_;
};

}  // namespace aerie::flight
