#pragma once
// Navigation: a route of waypoints that feeds the UAV's autopilot when no onboard agent does
// (the thesis's "piloted" navigators). The route is flown in order; a waypoint counts as
// reached when the UAV comes within the capture radius horizontally (or passes it within
// three capture radii, so a turn too wide for the radius does not circle it); with `cycle` (the
// default) the route repeats forever, otherwise the autopilot circles the last waypoint.

#include <limits>
#include <vector>

#include "aerie/core/slot.hpp"
#include "aerie/core/snapshot.hpp"
#include "aerie/core/system.hpp"
#include "aerie/flight/swarm_autopilot.hpp"

namespace aerie::flight {

class Waypoint;

class Navigation final : public core::System {
 public:
  static void declare_slots(core::SlotTable<Navigation>& t);

  void reset(core::Simulation& sim) override;
  // Advances the route if the UAV reached its current waypoint and hands the current one to
  // the autopilot when it changed (or the autopilot has none). Called by the UAV each frame.
  void steer(const core::PlayerState& own, SwarmAutopilot& pilot);

  std::size_t size() const { return resolved_.size(); }
  std::size_t leg() const { return leg_; }
  std::size_t laps() const { return laps_; }
  const DynamicWaypoint& current() const { return resolved_[leg_]; }
  const std::vector<DynamicWaypoint>& route() const { return resolved_; }  // after reset
  double capture_radius_m() const { return capture_m_; }

  void validate(edl::Diagnostics& diags) const override;
  void hot_memory(core::HotMemory& out) const override {
    out.add_object(*this);
    out.add(resolved_.data(), resolved_.size() * sizeof(DynamicWaypoint));
  }

 private:
  std::vector<Waypoint*> route_;
  double capture_m_ = 200.0;
  bool cycle_ = true;
  std::vector<DynamicWaypoint> resolved_;
  std::size_t leg_ = 0;
  std::size_t laps_ = 0;
  bool handed_ = false;
  bool finished_ = false;
  double closest_m_ = std::numeric_limits<double>::infinity();  // to the current waypoint
};

}  // namespace aerie::flight
