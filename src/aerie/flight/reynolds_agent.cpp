#include "aerie/flight/reynolds_agent.hpp"

#include "aerie/core/factory.hpp"

namespace aerie::flight {

namespace {
const core::Registration<ReynoldsAgent, OnboardControlAgent> kReynoldsType{
    "ReynoldsAgent",
    "Reynolds flocking (separation, alignment, cohesion; thesis eq. 2-3): waypoint = own position "
    "+ 0.5 S + 10 A + 1 C by default."};
}  // namespace

void ReynoldsAgent::declare_slots(core::SlotTable<ReynoldsAgent>& t) {
  t.distance("desiredSeparation", &ReynoldsAgent::desired_separation_m,
             "DS: neighbours closer than this push the UAV away (separation)")
      .range(1.0, 1e5);
  t.distance("neighbourRange", &ReynoldsAgent::neighbour_range_m,
             "Neighbours within this range count for alignment and cohesion")
      .range(1.0, 1e7);
  t.number("separationWeight", &ReynoldsAgent::separation_weight, "Weight of S in the waypoint");
  t.number("alignmentWeight", &ReynoldsAgent::alignment_weight,
           "Weight of A in the waypoint, in seconds (A is a velocity)");
  t.number("cohesionWeight", &ReynoldsAgent::cohesion_weight, "Weight of C in the waypoint");
  t.distance("minDistance", &ReynoldsAgent::min_distance_m,
             "Floor of the neighbour distance in S, so coincident UAVs stay finite")
      .range(1e-3, 1e4);
  t.boolean("uavsOnly", &ReynoldsAgent::uavs_only_, "Count only UAVs as neighbours");
}

bool ReynoldsAgent::decide(const AgentView& view, Vec3& waypoint_ned_m) {
  filter.uavs_only = uavs_only_;
  vectors_ = reynolds(view.index, view.self, params());
  waypoint_ned_m = vectors_.waypoint_ned_m;
  return true;
}

}  // namespace aerie::flight
