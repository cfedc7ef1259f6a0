#pragma once
// Trim: the controls, attitude and propeller RPM for steady level flight (or a steady level
// turn) at a given true airspeed, altitude and heading.
//
// Unknowns: alpha, phi, throttle, elevator, aileron, rudder and propeller RPM. With beta = 0 and
// a flight-path angle of 0, theta follows from alpha and phi; in a turn the body rates follow
// from the turn rate. The residuals are the six body accelerations and the propeller's excess
// power; a damped Newton iteration with a finite-difference Jacobian drives them to zero. Unlike
// JSBSim's FGTrim it never time-marches the RPM (that iteration diverges for small propellers,
// see the reference README), so it converges on the Rascal.

#include <string>

#include "aerie/fdm/aircraft.hpp"

namespace aerie::fdm {

struct TrimRequest {
  double vtrue_kts = 0.0;
  double alt_msl_ft = 0.0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double psi_deg = 0.0;
  double turn_rate_deg_s = 0.0;  // 0: straight and level
};

struct TrimResult {
  bool converged = false;
  std::string message;  // why it failed, if it did
  InitialState state;   // trimmed state and controls
  Vec3 uvw_dot;         // residual accelerations at the solution
  Vec3 pqr_dot;
  double excess_power = 0.0;  // ft*lbf/s
  int iterations = 0;
};

TrimResult trim(const AircraftModel& model, const TrimRequest& request);

}  // namespace aerie::fdm
