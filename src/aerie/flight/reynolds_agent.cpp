#include "aerie/flight/reynolds_agent.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/flight/uav_detail.hpp"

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
  staged_vectors_ = reynolds(view.index, view.self, params());
  staged_result_m_ = staged_vectors_.waypoint_ned_m - view.own.pos_ned_m;
  waypoint_ned_m = staged_vectors_.waypoint_ned_m;
  return true;
}

void ReynoldsAgent::reset(core::Simulation& sim) {
  OnboardControlAgent::reset(sim);
  vectors_ = {};
  result_m_ = {};
  has_vectors_ = false;
}

void ReynoldsAgent::publish_staged() {
  vectors_ = staged_vectors_;
  result_m_ = staged_result_m_;
  has_vectors_ = true;
}

void ReynoldsAgent::hot_memory(core::HotMemory& out) const {
  const OnboardControlAgent& base = *this;
  out.add(&base, sizeof(OnboardControlAgent));
  // The published members are the object's last (reynolds_agent.hpp).
  const auto* published = reinterpret_cast<const std::byte*>(&vectors_);
  const auto* end = reinterpret_cast<const std::byte*>(this) + sizeof(*this);
  out.add(published, static_cast<std::size_t>(end - published));
}

void ReynoldsAgent::write_detail(UavDetail& detail) const {
  if (!has_vectors_) return;
  detail.flags |= detail_flags::kVectorsValid;
  detail.neighbours = vectors_.neighbours;
  detail.separation_neighbours = vectors_.separation_neighbours;
  detail.separation_m = vectors_.separation_m;
  detail.alignment_mps = vectors_.alignment_mps;
  detail.cohesion_m = vectors_.cohesion_m;
  detail.result_m = result_m_;
}

}  // namespace aerie::flight
