// The read side of an aircraft: the values reported for logs and for the vehicle interface,
// from the state a step left (kept apart from the step itself, aircraft_step.cpp).
#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/earth.hpp"
#include "aerie/fdm/jsbsim_units.hpp"

namespace aerie::fdm {

using units::kRadToDeg;

FlightData AircraftModel::data(const AircraftState& s) const {
  const Kinematics k = compute_kinematics(s.eom);
  FlightData d;
  d.time_s = s.eom.time_s;
  const earth::GeodeticPoint g = earth::to_geodetic(k.ecef_ft);
  d.lat_deg = g.lat_rad * kRadToDeg;
  d.lon_deg = g.lon_rad * kRadToDeg;
  d.alt_geod_ft = g.alt_ft;
  d.alt_msl_ft = earth::altitude_msl(k.ecef_ft);
  d.lat_gc_deg = earth::geocentric_latitude(k.ecef_ft) * kRadToDeg;
  const Vec3 e = euler_angles(k.tl2b);
  d.phi_deg = e.x * kRadToDeg;
  d.theta_deg = e.y * kRadToDeg;
  d.psi_deg = e.z * kRadToDeg;
  d.uvw_fps = k.uvw_fps;
  d.pqr_rad_s = k.pqr_rad_s;
  d.vned_fps = k.vned_fps;
  d.ecef_ft = k.ecef_ft;
  const double* p = s.props.data();
  d.vtrue_kts = property(s, slots_.vtrue_kts);
  d.alpha_deg = property(s, slots_.alpha_deg);
  d.beta_deg = property(s, slots_.beta_deg);
  d.qbar_psf = p[slots_.qbar];
  d.force_body_lbf = {property(s, slots_.fbx_total), property(s, slots_.fby_total),
                      property(s, slots_.fbz_total)};
  if (!engines_.empty()) {
    d.prop_rpm = p[engines_[0].rpm];
    d.thrust_lbs = p[engines_[0].thrust];
    d.engine_power_hp = p[engines_[0].power_hp];
  }
  return d;
}

}  // namespace aerie::fdm
