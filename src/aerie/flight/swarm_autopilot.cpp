#include "aerie/flight/swarm_autopilot.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"

namespace aerie::flight {

namespace {
const core::Registration<SwarmAutopilot, core::System> kSwarmAutopilotType{
    "SwarmAutopilot",
    "Base of every UAV autopilot: dynamic waypoint following (set_waypoint) in a mode (waypoint, "
    "route, loiter). Abstract in use: give a SimAP (or another autopilot)."};
}  // namespace

void SwarmAutopilot::declare_slots(core::SlotTable<SwarmAutopilot>& t) {
  t.identifier("mode", &SwarmAutopilot::mode_,
               {{"waypoint", AutopilotMode::Waypoint},
                {"route", AutopilotMode::Route},
                {"loiter", AutopilotMode::Loiter}},
               "How the waypoint is flown: chase it, follow the route, or circle it");
  t.distance("loiterRadius", &SwarmAutopilot::loiter_radius_m_,
             "Radius of the circle flown around a reached (or loiter) waypoint")
      .range(20.0, 1e5);
}

void SwarmAutopilot::set_waypoint(double lat_rad, double lon_rad, double alt_m) {
  waypoint_.geodetic = {lat_rad, lon_rad, alt_m};
  waypoint_.ned_m =
      simulation() != nullptr ? simulation()->reference().to_ned(waypoint_.geodetic) : Vec3{};
  waypoint_.valid = true;
}

void SwarmAutopilot::set_waypoint_ned(const Vec3& ned_m) {
  waypoint_.ned_m = ned_m;
  waypoint_.geodetic = simulation()->reference().to_geodetic(ned_m);
  waypoint_.valid = true;
}

void SwarmAutopilot::engage(VehicleDynamics& vehicle) {
  vehicle_ = &vehicle;
}

}  // namespace aerie::flight
