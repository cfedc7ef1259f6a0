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
// The autopilot reads its own player's state and commands its flight model; its
// time-critical work runs inside the UAV's update, after navigation, before the dynamics.

#include "aerie/base/geodesy.hpp"
#include "aerie/core/system.hpp"
#include "aerie/flight/simap_law.hpp"

namespace aerie::flight {

class FlightModel;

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
  void setWaypoint(double lat_rad, double lon_rad, double alt_m);
  // The same from an offset in the simulation's NED frame (z down from the reference point
  // at 0 m): the form agents compute in. Needs the owner to be initialised.
  void set_waypoint_ned(const Vec3& ned_m);
  const DynamicWaypoint& waypoint() const { return waypoint_; }

  AutopilotMode mode() const { return mode_; }
  void set_mode(AutopilotMode m) { mode_ = m; }
  double loiter_radius_m() const { return loiter_radius_m_; }

  // Called by the UAV once its flight model is trimmed: start from these controls so the
  // trimmed aircraft is not disturbed.
  virtual void engage(FlightModel& dynamics, const ControlCommands& trim, double trim_pitch_rad);

 protected:
  FlightModel* dynamics() const { return dynamics_; }

 private:
  AutopilotMode mode_ = AutopilotMode::Waypoint;
  double loiter_radius_m_ = 150.0;
  DynamicWaypoint waypoint_;
  FlightModel* dynamics_ = nullptr;
};

}  // namespace aerie::flight
