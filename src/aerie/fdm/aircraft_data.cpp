// The read side of an aircraft: the values reported for logs and for the vehicle interface,
// from the state a step left (kept apart from the step itself, aircraft_step.cpp).
#include "aerie/base/units.hpp"
#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/earth.hpp"
#include "aerie/fdm/stored_values.hpp"

namespace aerie::fdm {

using units::kRadToDeg;

namespace {

// Geodetic position and Euler angles (degrees) of k into FlightData or VehicleData.
template <class Data>
void set_position_and_attitude(const Kinematics& k, Data& d) {
  const earth::GeodeticPoint g = earth::to_geodetic(k.ecef_ft);
  d.lat_deg = g.lat_rad * kRadToDeg;
  d.lon_deg = g.lon_rad * kRadToDeg;
  d.alt_geod_ft = g.alt_ft;
  const Vec3 e = euler_angles(k.tl2b);
  d.phi_deg = e.x * kRadToDeg;
  d.theta_deg = e.y * kRadToDeg;
  d.psi_deg = e.z * kRadToDeg;
}

}  // namespace

FlightData AircraftModel::data(const AircraftState& s) const {
  const Kinematics k = compute_kinematics(s.eom);
  FlightData d;
  d.time_s = s.eom.time_s;
  set_position_and_attitude(k, d);
  d.alt_msl_ft = earth::altitude_msl(k.ecef_ft);
  d.lat_gc_deg = earth::geocentric_latitude(k.ecef_ft) * kRadToDeg;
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

VehicleData AircraftModel::vehicle_data(const AircraftState& s) const {
  // data()'s expressions, where they compute; where data() reads a derived slot (property():
  // stored by a step, or worked out by shared_value), shared_value's own (stored_values.hpp).
  // compute_kinematics() into a scratch of this thread's: the same bits, without building a
  // new Kinematics (70 doubles) each time. Nothing reads what its previous use left (ti2ec's
  // zeros, unwritten, are not read).
  thread_local Kinematics k;
  compute_inertial_kinematics(s.eom, k);
  add_local_frame(k);
  VehicleData d;
  d.time_s = s.eom.time_s;
  set_position_and_attitude(k, d);
  d.pqr_rad_s = k.pqr_rad_s;
  d.vned_fps = k.vned_fps;
  constexpr ModelSlots sl = kModelSlots;
  const double* p = s.props.data();
  // h-sl is earth::altitude_msl of the step's position, and the step sampled the atmosphere
  // there (run_forces).
  d.alt_msl_ft = p[sl.h_sl];
  d.air.temperature_R = p[sl.temperature];
  d.air.pressure_psf = p[sl.pressure];
  d.air.density_slug_ft3 = p[sl.rho];
  d.air.sound_speed_fps = p[sl.sound_speed];
  d.vtrue_kts = stored::vtrue_kts(p, sl);
  d.alpha_deg = stored::alpha_deg(p, sl);
  d.beta_deg = stored::beta_deg(p, sl);
  d.qbar_psf = p[sl.qbar];
  d.force_body_lbf = stored::total_force(p, sl);
  return d;
}

}  // namespace aerie::fdm
