#pragma once
// SwarmAutopilot: the contract of dynamic waypoint following (DWF, thesis 3.3.1). Every
// autopilot of a UAV derives from it, simulated (SimAP) or an interface to hardware
// (PixhawkAP), so swapping one for another is a one-word change in the scenario.
//
// Whoever plans the path (an onboard control agent, a Navigation route, a test) calls
// set_waypoint(); the autopilot flies toward the current waypoint in its mode:
//   waypoint - chase the dynamic waypoint ("a carrot on a stick"); once within the capture
//              radius of a waypoint that stopped moving, circle it;
//   route    - the same, the waypoints coming from the UAV's Navigation route;
//   loiter   - circle the waypoint at the loiter radius.
// The autopilot sees its vehicle only through the vehicle interface (vehicle.hpp): the
// vehicle state in, actuator commands out. Its time-critical work runs inside the UAV's
// update, after navigation, before the dynamics.

#include "aerie/base/geodesy.hpp"
#include "aerie/core/system.hpp"
#include "aerie/flight/vehicle.hpp"

namespace aerie::flight {

enum class AutopilotMode : std::uint8_t { Waypoint, Route, Loiter };

// A waypoint in both forms: geodetic (as set) and NED from the simulation's reference point.
struct DynamicWaypoint {
  geo::Geodetic geodetic;  // altitude above the ellipsoid (taken as MSL)
  Vec3 ned_m;
  bool valid = false;
};

class SwarmAutopilot : public core::System {
 public:
  static void declare_slots(core::SlotTable<SwarmAutopilot>& t);

  // DWF: the next place to fly to. Radians and metres (altitude above mean sea level).
  void set_waypoint(double lat_rad, double lon_rad, double alt_m);
  // The thesis's name for set_waypoint.
  void setWaypoint(double lat_rad, double lon_rad, double alt_m) {
    set_waypoint(lat_rad, lon_rad, alt_m);
  }
  // The same from an offset in the simulation's NED frame (z down from the reference point
  // at 0 m): the form agents compute in. Needs the owner to be initialised.
  void set_waypoint_ned(const Vec3& ned_m);
  const DynamicWaypoint& waypoint() const { return waypoint_; }

  AutopilotMode mode() const { return mode_; }
  void set_mode(AutopilotMode m) { mode_ = m; }
  double loiter_radius_m() const { return loiter_radius_m_; }

  // Called by the UAV once its dynamics are reset (trimmed): overrides start from the
  // vehicle's trim commands so the trimmed aircraft is not disturbed, and call the base.
  virtual void engage(VehicleDynamics& vehicle);

 protected:
  VehicleDynamics* vehicle() const { return vehicle_; }

 private:
  AutopilotMode mode_ = AutopilotMode::Waypoint;
  double loiter_radius_m_ = 150.0;
  DynamicWaypoint waypoint_;
  VehicleDynamics* vehicle_ = nullptr;
};

}  // namespace aerie::flight
