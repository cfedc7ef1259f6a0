#include "aerie/flight/navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aerie/core/factory.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/source.hpp"
#include "aerie/flight/waypoint.hpp"

namespace aerie::flight {

namespace {
const core::Registration<Navigation, core::System> kNavigationType{
    "Navigation",
    "A route of waypoints flown in order (and repeated with cycle: true); feeds the UAV's "
    "autopilot when no onboard control agent does."};
}  // namespace

void Navigation::declare_slots(core::SlotTable<Navigation>& t) {
  t.list("route", &Navigation::route_, "The waypoints, in the order flown");
  t.distance("capture", &Navigation::capture_m_,
             "A waypoint is reached within this horizontal distance")
      .range(1.0, 1e5);
  t.boolean("cycle", &Navigation::cycle_, "Repeat the route forever (else circle the last point)");
}

void Navigation::validate(edl::Diagnostics& diags) const {
  if (route_.empty()) diags.error(location(), "Navigation: the route needs at least one waypoint");
}

void Navigation::reset(core::Simulation& sim) {
  resolved_.clear();
  for (const Waypoint* w : route_) {
    DynamicWaypoint d;
    d.geodetic = w->resolve(sim.reference());
    d.ned_m = sim.reference().to_ned(d.geodetic);
    d.valid = true;
    resolved_.push_back(d);
  }
  leg_ = 0;
  laps_ = 0;
  handed_ = false;
  finished_ = false;
  closest_m_ = std::numeric_limits<double>::infinity();
}

void Navigation::steer(const core::PlayerState& own, SwarmAutopilot& pilot) {
  if (resolved_.empty()) return;
  const DynamicWaypoint& wp = resolved_[leg_];
  const double dn = wp.ned_m.x - own.pos_ned_m.x;
  const double de = wp.ned_m.y - own.pos_ned_m.y;
  const double d = std::hypot(dn, de);
  closest_m_ = std::min(closest_m_, d);
  // Reached: within the capture radius, or passed by within three capture radii (the UAV
  // turned too wide to get inside the radius; without this it would circle the point).
  const bool passed = closest_m_ <= 3.0 * capture_m_ && d > closest_m_ + 0.5 * capture_m_;
  if (!finished_ && (d <= capture_m_ || passed)) {
    closest_m_ = std::numeric_limits<double>::infinity();
    if (leg_ + 1 < resolved_.size()) {
      ++leg_;
      handed_ = false;
    } else if (cycle_) {
      leg_ = 0;
      ++laps_;
      handed_ = false;
    } else {
      finished_ = true;
      pilot.set_mode(AutopilotMode::Loiter);
    }
  }
  if (!handed_ || !pilot.waypoint().valid) {
    const DynamicWaypoint& next = resolved_[leg_];
    pilot.set_waypoint(next.geodetic.lat_rad, next.geodetic.lon_rad, next.geodetic.alt_m);
    handed_ = true;
  }
}

}  // namespace aerie::flight
