#pragma once
// ReynoldsAgent: Reynolds flocking in an onboard control agent (thesis 4.1.1, eq. 2-3; the
// maths and its signs are in reynolds.hpp). Slots: desiredSeparation (DS, 1000 m),
// neighbourRange (10 km, so the navigators across the waypoint field are in range),
// separationWeight / alignmentWeight / cohesionWeight (0.5 / 10 / 1), uavsOnly.
// The vectors of the decision the autopilot flies are published for the views (S, A, C and
// the dynamic waypoint, uav_detail.hpp): decide() writes them to a staging copy in the
// background pass, publish_staged() makes them current when the waypoint takes effect.

#include "aerie/flight/onboard_control_agent.hpp"
#include "aerie/flight/reynolds.hpp"

namespace aerie::flight {

// The parameters are a private base so that their members can be bound as slots directly.
class ReynoldsAgent final : public OnboardControlAgent, private ReynoldsParams {
 public:
  static void declare_slots(core::SlotTable<ReynoldsAgent>& t);

  // The vectors of the waypoint in effect (zero before the first one); main thread or the
  // UAV's own time-critical step.
  const ReynoldsVectors& vectors() const { return vectors_; }
  bool has_vectors() const { return has_vectors_; }
  const ReynoldsParams& params() const { return *this; }
  void write_detail(UavDetail& detail) const override;
  void reset(core::Simulation& sim) override;
  // The UAV's frame asks has_waypoint() and write_detail() of every agent: the agent's base
  // and the published vectors, not the parameters and staging copies of the background pass.
  void hot_memory(core::HotMemory& out) const override;

 protected:
  bool decide(const AgentView& view, Vec3& waypoint_ned_m) override;
  void publish_staged() override;
  double preferred_cell_m() const override { return desired_separation_m; }

 private:
  bool uavs_only_ = false;
  ReynoldsVectors staged_vectors_;  // background pass only
  Vec3 staged_result_m_;
  // Published: main thread writes, time-critical pass reads. Kept last: hot_memory lists
  // them from vectors_ to the object's end.
  ReynoldsVectors vectors_;
  Vec3 result_m_;
  bool has_vectors_ = false;
};

}  // namespace aerie::flight
