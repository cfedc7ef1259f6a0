#pragma once
// ReynoldsAgent: Reynolds flocking in an onboard control agent (thesis 4.1.1, eq. 2-3; the
// maths and its signs are in reynolds.hpp). Slots: desiredSeparation (DS, 1000 m),
// neighbourRange (10 km, so the navigators across the waypoint field are in range),
// separationWeight / alignmentWeight / cohesionWeight (0.5 / 10 / 1), uavsOnly.
// The last vectors are kept for the views (S, A, C and the dynamic waypoint).

#include "aerie/flight/onboard_control_agent.hpp"
#include "aerie/flight/reynolds.hpp"

namespace aerie::flight {

// The parameters are a private base so that their members can be bound as slots directly.
class ReynoldsAgent final : public OnboardControlAgent, private ReynoldsParams {
 public:
  static void declare_slots(core::SlotTable<ReynoldsAgent>& t);

  const ReynoldsVectors& vectors() const { return vectors_; }
  const ReynoldsParams& params() const { return *this; }

 protected:
  bool decide(const AgentView& view, Vec3& waypoint_ned_m) override;
  double preferred_cell_m() const override { return desired_separation_m; }

 private:
  bool uavs_only_ = false;
  ReynoldsVectors vectors_;
};

}  // namespace aerie::flight
