#pragma once
// UAV: an air vehicle with the three systems of the thesis's swarm framework (Figure 17):
// `dynamicsModel` (a FlightModel), `pilot` (any SwarmAutopilot) and `oca` (any
// OnboardControlAgent), plus `nav` (a Navigation route). Marked as a UAV in the snapshot so
// agents can ask for UAVs only.
//
// Each frame, in this order: the route feeds the autopilot (when there is no agent, or the
// agent has not produced a waypoint yet); the systems of the `systems` list that run before
// the dynamics (System::tc_phase() == Phase::BeforeDynamics, e.g. a wind or a failure
// injector); the autopilot computes the commands from the vehicle state; the dynamics step
// and publish the new state; then the other systems of the `systems` list (sensors, links).
// The agent works in the background pass (see onboard_control_agent.hpp). Without a
// dynamics model the UAV moves at constant velocity.

#include <memory>
#include <string>
#include <vector>

#include "aerie/core/player.hpp"

namespace aerie::flight {

class VehicleDynamics;
class SwarmAutopilot;
class OnboardControlAgent;
class Navigation;

class UAV final : public core::Player {
 public:
  static void declare_slots(core::SlotTable<UAV>& t);

  std::uint8_t tags() const override;
  // The autopilot's mode and waypoint and the agent's vectors (uav_detail.hpp).
  void write_detail(std::span<std::byte> detail) const override;
  // What the UAV is in a swarm run, for outputs, plots and the views: "swarm" (a
  // ReynoldsAgent), the type of any other agent, "navigator" (a route and no agent), or "uav".
  std::string role() const override;
  void reset(core::Simulation& sim, std::size_t index, std::uint16_t type_index) override;
  // The UAV object and what its systems add (the flight model's state block among them).
  void hot_memory(core::HotMemory& out) const override;

  VehicleDynamics* dynamics() const { return dynamics_; }
  SwarmAutopilot* pilot() const { return pilot_; }
  OnboardControlAgent* agent() const { return oca_; }
  Navigation* navigation() const { return nav_; }

  // One frame, for a stage that runs several UAVs' frames together (lockstep hardware in the
  // loop, from their players' StateSource): as update_tc, but false when the dynamics held a
  // step (StepObserver); then continue_tc() until it returns true ends the frame (the held
  // steps, then the systems after the dynamics), on the same thread and before the scheduler
  // copies this UAV's state.
  bool begin_tc(const core::FrameContext& ctx);
  bool continue_tc(const core::FrameContext& ctx);

 protected:
  void update_tc(const core::FrameContext& ctx) override { (void)begin_tc(ctx); }
  // Three stages (core/player.hpp, tc_stages): the route, the systems before the dynamics,
  // the autopilot and the agent; the dynamics' steps (VehicleDynamics::advance_tc); their
  // publication and the systems after them. The scheduler runs a claimed chunk's autopilots,
  // then its flight models' steps, then their publications, which keeps each one's code
  // (the flight model's alone is larger than the instruction cache) and tables hot.
  unsigned update_tc_stages() const override { return 3; }
  void update_tc_stage(const core::FrameContext& ctx, unsigned stage) override;
  // Stage 0 is "autopilot" in phases_ms, the others "dynamics".
  core::PhaseId update_tc_stage_phase(unsigned stage) const override;

 private:
  // begin_tc's three stages; the last is false when the dynamics held a step.
  void run_before_dynamics(const core::FrameContext& ctx);
  void advance_dynamics(const core::FrameContext& ctx);
  bool finish_dynamics(const core::FrameContext& ctx);

  VehicleDynamics* dynamics_ = nullptr;
  SwarmAutopilot* pilot_ = nullptr;
  OnboardControlAgent* oca_ = nullptr;
  Navigation* nav_ = nullptr;
  std::vector<core::System*> before_dynamics_;  // of the `systems` list, in order
  std::vector<core::System*> after_dynamics_;
};

}  // namespace aerie::flight
