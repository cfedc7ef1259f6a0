// A swarm algorithm of your own, in one file, outside the aerie tree: each UAV follows the
// nearest other UAV within `range`, aiming at a point `trail` metres behind it. Build it
// against an installed aerie (see CMakeLists.txt) and load it with
//   aerie run scenario.epp --plugin ./libfollow_agent.so
#include <cmath>
#include <limits>

#include "aerie/core/factory.hpp"
#include "aerie/flight/onboard_control_agent.hpp"

namespace example {

class FollowNearestAgent final : public aerie::flight::OnboardControlAgent {
 public:
  // The scenario's settings: one statement per slot, with a unit kind and a range.
  static void declare_slots(aerie::core::SlotTable<FollowNearestAgent>& t) {
    t.distance("range", &FollowNearestAgent::range_m_, "Look for a leader within this range")
        .range(1.0, 1e6);
    t.distance("trail", &FollowNearestAgent::trail_m_, "Aim this far behind the leader")
        .range(0.0, 1e4);
  }

 protected:
  // Called in the background pass at the agent's `rate`, with the world as published at the
  // end of the previous frame. Set the dynamic waypoint and return true, or return false.
  bool decide(const aerie::flight::AgentView& view, aerie::Vec3& waypoint_ned_m) override {
    double best = std::numeric_limits<double>::infinity();
    aerie::Vec3 leader, leader_velocity;
    view.for_each_neighbour(range_m_, {.uavs_only = true}, [&](const aerie::flight::Neighbour& n) {
      if (n.distance_squared_m2 < best) {
        best = n.distance_squared_m2;
        leader = n.position_ned_m;
        leader_velocity = n.velocity_ned_mps;
      }
    });
    if (!std::isfinite(best)) return false;  // nobody in range: keep the current waypoint
    waypoint_ned_m = leader - aerie::normalized(leader_velocity) * trail_m_;
    return true;
  }
  double preferred_cell_m() const override { return range_m_; }

 private:
  double range_m_ = 5000.0;
  double trail_m_ = 200.0;
};

// Registering the type is the one statement that makes it usable from a scenario.
const aerie::core::Registration<FollowNearestAgent, aerie::flight::OnboardControlAgent>
    kFollowNearestAgent{"FollowNearestAgent",
                        "Follows the nearest UAV within `range`, `trail` metres behind it."};

}  // namespace example
