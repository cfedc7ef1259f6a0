// One step of an aircraft, in FGFDMExec::Run's order: Propagate, then gravity, atmosphere, FCS,
// mass balance (constant), auxiliary, propulsion, aerodynamics, ground reactions, the sum of
// forces and the accelerations that the next Propagate integrates.
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/earth.hpp"
#include "aerie/fdm/jsbsim_units.hpp"
#include "aerie/fdm/stored_values.hpp"

namespace aerie::fdm {

namespace {

using jsbsim::kFpsToKts;
using units::kRadToDeg;
constexpr double kStandardGravity = jsbsim::kSlugToLb;  // ft/s^2, for Nz

// x * 0 is a zero for every finite x and NaN for an infinity or a NaN, and a sum of zeros is a
// zero: the sum is NaN exactly when one of the values is not finite. One test for the 16 values
// of the envelope check instead of one each.
double zero_unless_non_finite(const Vec3& v) {
  return v.x * 0.0 + v.y * 0.0 + v.z * 0.0;
}

using SlotField = PropertyId ModelSlots::*;

// The component of v for `field` if it is one of the three fields x, y, z.
std::optional<double> component(SlotField field, SlotField x, SlotField y, SlotField z,
                                const Vec3& v) {
  if (field == x) return v.x;
  if (field == y) return v.y;
  if (field == z) return v.z;
  return std::nullopt;
}

// The three components of a vector into three slots.
void store(double* p, PropertyId x, PropertyId y, PropertyId z, const Vec3& v) {
  p[x] = v.x;
  p[y] = v.y;
  p[z] = v.z;
}

// A concatenated list of functions (Function::concatenate): stores each output, returns the sum.
double sum_functions(const Function& list, double* p) {
  return list.eval_and_store(p);
}

}  // namespace

AircraftState AircraftModel::make_state() const {
  AircraftState s;
  s.props = initial_props_;
  return s;
}

AircraftModel::PositionValues AircraftModel::position_values(const Kinematics& k,
                                                             double h_agl_ft) const {
  PositionValues v{};
  v.lat_gc_rad = earth::geocentric_latitude(k.ecef_ft);
  v.lon_rad = std::atan2(k.ecef_ft.y, k.ecef_ft.x);
  // The reference point's offset from the CG in the local frame (Tb2l * rp): its down part.
  const double rp_down = (k.tl2b.transposed() * aero_rp_body_).z;
  v.h_b_cg = h_agl_ft / wing_span_;
  v.h_b_mac = (h_agl_ft - rp_down) / wing_span_;
  return v;
}

double AircraftModel::shared_value(const AircraftState& s, std::size_t i) const {
  const SlotField field = derived_[i];
  if (field == nullptr) return shared_props_[i];
  // The expressions of run_forces, on the values it stored or kept: the same bits.
  const double* p = s.props.data();
  const ModelSlots& sl = slots_;
  const double rho_sl = atmosphere_.sea_level_density();
  auto is = [field](PropertyId ModelSlots::*f) { return field == f; };
  if (is(&ModelSlots::sim_time)) return s.eom.time_s;
  if (is(&ModelSlots::h_agl)) return p[sl.h_sl];
  if (is(&ModelSlots::rho_sl)) return rho_sl;
  if (is(&ModelSlots::sigma)) return p[sl.rho] / rho_sl;
  if (is(&ModelSlots::alpha_deg)) return stored::alpha_deg(p, sl);
  if (is(&ModelSlots::beta_deg)) return stored::beta_deg(p, sl);
  if (is(&ModelSlots::mag_beta)) return std::fabs(p[sl.beta]);
  if (is(&ModelSlots::alphadot_deg)) return p[sl.alphadot] * kRadToDeg;
  if (is(&ModelSlots::betadot_deg)) return p[sl.betadot] * kRadToDeg;
  if (is(&ModelSlots::vtrue_kts)) return stored::vtrue_kts(p, sl);
  const double ua = p[sl.u_aero], va = p[sl.v_aero], wa = p[sl.w_aero];
  if (is(&ModelSlots::qbar_uw)) return 0.5 * p[sl.rho] * (ua * ua + wa * wa);
  if (is(&ModelSlots::qbar_uv)) return 0.5 * p[sl.rho] * (ua * ua + va * va);
  if (is(&ModelSlots::mach_u)) return ua / p[sl.sound_speed];
  if (is(&ModelSlots::ve_kts)) return std::sqrt(2.0 * p[sl.qbar] / rho_sl) * kFpsToKts;
  if (is(&ModelSlots::alpha_wing)) return p[sl.alpha] + wing_incidence_;
  if (is(&ModelSlots::qbar_area)) return wing_area_ * p[sl.qbar];
  if (is(&ModelSlots::lod)) {
    const double fw_x = -p[sl.drag], fw_z = -p[sl.lift];
    return fw_x != 0.0 ? std::fabs(fw_z / fw_x) : 0.0;
  }
  const Vec3 force = stored::total_force(p, sl);
  if (const auto c = component(field, &ModelSlots::fbx_total, &ModelSlots::fby_total,
                               &ModelSlots::fbz_total, force))
    return *c;
  if (is(&ModelSlots::nz)) return -(force.z / mass_slug_) / kStandardGravity;
  const EomState& e = s.eom;
  if (const auto c =
          component(field, &ModelSlots::udot, &ModelSlots::vdot, &ModelSlots::wdot, e.uvw_dot))
    return *c;
  if (const auto c =
          component(field, &ModelSlots::pdot, &ModelSlots::qdot, &ModelSlots::rdot, e.pqr_dot))
    return *c;
  const Kinematics k = compute_kinematics(e);
  if (is(&ModelSlots::lat_gc) || is(&ModelSlots::lon) || is(&ModelSlots::h_b_cg) ||
      is(&ModelSlots::h_b_mac)) {
    const PositionValues v = position_values(k, p[sl.h_sl]);
    if (is(&ModelSlots::lat_gc)) return v.lat_gc_rad;
    if (is(&ModelSlots::lon)) return v.lon_rad;
    return is(&ModelSlots::h_b_cg) ? v.h_b_cg : v.h_b_mac;
  }
  if (const auto c = component(field, &ModelSlots::u, &ModelSlots::v, &ModelSlots::w, k.uvw_fps))
    return *c;
  if (const auto c = component(field, &ModelSlots::p, &ModelSlots::q, &ModelSlots::r, k.pqr_rad_s))
    return *c;
  if (const auto c = component(field, &ModelSlots::v_north, &ModelSlots::v_east,
                               &ModelSlots::v_down, k.vned_fps))
    return *c;
  if (is(&ModelSlots::h_dot)) return -k.vned_fps.z;
  if (is(&ModelSlots::vg_fps))
    return std::sqrt(k.vned_fps.x * k.vned_fps.x + k.vned_fps.y * k.vned_fps.y);
  return shared_props_[i];  // kDerivedSlotSpecs and this list disagree: a test says so
}

void AircraftModel::set_property(AircraftState& s, PropertyId id, double value) const {
  if (id >= catalog_.size()) {
    throw std::invalid_argument(
        str_cat({"aircraft model ", name_, ": no property slot ", std::to_string(id)}));
  }
  if (id >= initial_props_.size()) {
    const bool derived = derived_[id - initial_props_.size()] != nullptr;
    const std::string why =
        derived ? " is computed from the aircraft's state when read (nothing in the model reads "
                  "it, so no step stores it): it cannot be set"
                : " is a constant of the model (nothing in it reads or writes the property in a "
                  "step), shared by every aircraft: it cannot be set per aircraft";
    throw std::invalid_argument(
        str_cat({"aircraft model ", name_, ": property ", catalog_.name(id), why}));
  }
  s.props[id] = value;
}

void AircraftModel::set_controls(AircraftState& s, const Controls& c) const {
  double* p = s.props.data();
  p[slots_.aileron_cmd] = c.aileron;
  p[slots_.elevator_cmd] = c.elevator;
  p[slots_.rudder_cmd] = c.rudder;
  // fcs/throttle-cmd-norm[i] is passed through to throttle-pos-norm by the FCS.
  for (const Engine& e : engines_) p[e.throttle_cmd] = c.throttle;
}

void AircraftModel::set_prop_rpm(AircraftState& s, double rpm) const {
  for (const Engine& e : engines_) {
    s.props[e.rpm] = rpm;
    s.props[e.engine_rpm] = rpm * e.prop.gear_ratio;
  }
}

double AircraftModel::excess_power(const AircraftState& s, std::size_t i) const {
  const Engine& e = engines_[i];
  if (e.thruster != ThrusterKind::kPropeller) return 0.0;
  return s.props[e.power_hp] * jsbsim::kHpToFtLbfPerSec - s.props[e.power_required];
}

AircraftModel::GroundCheck AircraftModel::run_forces(AircraftState& s, Kinematics& k,
                                                     double dt) const {
  double* p = s.props.data();
  // The slots are the same constants for every model (model_slots.hpp): fixed offsets. The
  // attitude and flight-path angles are interned last (only if something reads them are they
  // computed): those come from slots_.
  constexpr ModelSlots sl = kModelSlots;
  const ModelSlots& late = slots_;
  EomState& eom = s.eom;
  // Derived slots (model_slots.hpp) are stored only for a model that reads them.
  const bool store_kinematics = derived_stored_[static_cast<int>(DerivedGroup::kKinematics)];
  const bool store_atmosphere = derived_stored_[static_cast<int>(DerivedGroup::kAtmosphere)];
  const bool store_air_data = derived_stored_[static_cast<int>(DerivedGroup::kAirData)];
  const bool store_aero = derived_stored_[static_cast<int>(DerivedGroup::kAero)];
  const bool store_totals = derived_stored_[static_cast<int>(DerivedGroup::kTotals)];
  const bool store_position = derived_stored_[static_cast<int>(DerivedGroup::kPosition)];
  // k comes without its local frame (Tl2b, vned: an Earth-model evaluation and a matrix product
  // that most steps need not): it is added on the first use, the same bits as computed upfront.
  bool has_local_frame = false;
  auto local_frame = [&k, &has_local_frame]() -> const Kinematics& {
    if (!has_local_frame) {
      add_local_frame(k);
      has_local_frame = true;
    }
    return k;
  };

  // Inertial: J2 gravitation at the new position.
  const Vec3& gravity = k.gravity_ecef;
  const double radius = k.radius_ft;
  const double sin_lat_gc = k.sin_lat_gc;
  const double sea_level_radius =
      earth::kSemiMajor_ft / std::sqrt(1.0 + earth::kE2 * sin_lat_gc * sin_lat_gc / earth::kEc2);
  const double h_sl = radius - sea_level_radius;
  p[sl.h_sl] = h_sl;
  p[sl.sim_dt] = dt;
  // sqrt of the sum of squares rather than std::hypot: no overflow is possible here and it is
  // several times cheaper.
  auto ground_speed = [&local_frame] {
    const Vec3& vned = local_frame().vned_fps;
    return std::sqrt(vned.x * vned.x + vned.y * vned.y);
  };
  if (store_kinematics) {
    local_frame();
    p[late.sim_time] = eom.time_s;
    store(p, late.u, late.v, late.w, k.uvw_fps);
    store(p, late.p, late.q, late.r, k.pqr_rad_s);
    store(p, late.v_north, late.v_east, late.v_down, k.vned_fps);
    p[late.h_dot] = -k.vned_fps.z;
    p[late.vg_fps] = ground_speed();
    p[late.h_agl] = h_sl;
  }
  if (store_position) {
    // Before the FCS and the aerodynamics, as JSBSim's FGAuxiliary runs before them.
    const PositionValues v = position_values(local_frame(), h_sl);
    p[late.lat_gc] = v.lat_gc_rad;
    p[late.lon] = v.lon_rad;
    p[late.h_b_cg] = v.h_b_cg;
    p[late.h_b_mac] = v.h_b_mac;
  }
  if (euler_read_) {
    const Vec3 euler = euler_angles(local_frame().tl2b);
    p[late.phi] = euler.x;
    p[late.theta] = euler.y;
    p[late.psi] = euler.z;
    p[late.phi_deg] = euler.x * kRadToDeg;
    p[late.theta_deg] = euler.y * kRadToDeg;
    p[late.psi_deg] = euler.z * kRadToDeg;
  }

  // Atmosphere at h-sl.
  const AtmosphereSample atm = atmosphere_.at(h_sl);
  p[sl.rho] = atm.density_slug_ft3;
  p[sl.temperature] = atm.temperature_R;
  p[sl.pressure] = atm.pressure_psf;
  p[sl.sound_speed] = atm.sound_speed_fps;
  if (store_atmosphere) {
    p[late.rho_sl] = atmosphere_.sea_level_density();
    p[late.sigma] = atm.density_slug_ft3 / atmosphere_.sea_level_density();
  }

  // Flight control system. JSBSim runs it during RunIC and trim with dt = 0 (a rate-1 channel
  // executes whenever its frame count has reached its rate, which holds with integration
  // suspended); FlightControlSystem::run skips channels when dt == 0, so a passes without
  // integration use a vanishing step instead: summers and gains are unaffected and filters,
  // integrators and actuators move by nothing, as with JSBSim's dt = 0.
  constexpr double kSuspendedDt = 1e-300;
  fcs_.run(p, dt > 0.0 ? dt : kSuspendedDt);

  // Auxiliary: air-relative velocity, alpha, beta and their rates (with the previous step's
  // udot/wdot, as JSBSim), qbar, Mach.
  const Vec3 wind_ned{p[sl.wind_north], p[sl.wind_east], p[sl.wind_down]};
  // Without wind, Tl2b * wind is a vector of (signed) zeros and x - 0 is x exactly for every x
  // but a zero: then the air velocity is the velocity, without the local frame. (Tl2b is finite
  // at every finite position but the Earth's centre; a step from any other fails as non-finite
  // either way.)
  const bool calm = wind_ned.x == 0.0 && wind_ned.y == 0.0 && wind_ned.z == 0.0 &&
                    k.uvw_fps.x != 0.0 && k.uvw_fps.y != 0.0 && k.uvw_fps.z != 0.0;
  const Vec3 aero_uvw = calm ? k.uvw_fps : k.uvw_fps - local_frame().tl2b * wind_ned;
  const Vec3 aero_pqr = k.pqr_rad_s;
  const Vec3& uvwdot = eom.uvw_dot;
  const double u2 = aero_uvw.x * aero_uvw.x, v2 = aero_uvw.y * aero_uvw.y,
               w2 = aero_uvw.z * aero_uvw.z;
  const double muw = u2 + w2;
  const double vt2 = muw + v2;
  const double vt = std::sqrt(vt2);
  double alpha = 0.0, beta = 0.0, adot = 0.0, bdot = 0.0;
  if (vt > 0.001) {
    beta = std::atan2(aero_uvw.y, std::sqrt(muw));
    if (muw >= 1e-6) {
      alpha = std::atan2(aero_uvw.z, aero_uvw.x);
      const double vtdot =
          (aero_uvw.x * uvwdot.x + aero_uvw.y * uvwdot.y + aero_uvw.z * uvwdot.z) / vt;
      adot = (aero_uvw.x * uvwdot.z - aero_uvw.z * uvwdot.x) / muw;
      bdot = (uvwdot.y * vt - aero_uvw.y * vtdot) / (vt * std::sqrt(muw));
    }
  }
  // cos/sin of alpha and beta straight from the velocity (the same values as the trigonometric
  // functions of the atan2 results, without the calls).
  double ca = 1.0, sa = 0.0, cb = 1.0, sb = 0.0;
  if (vt > 0.001) {
    const double uw = std::sqrt(muw);
    cb = uw / vt;
    sb = aero_uvw.y / vt;
    if (muw >= 1e-6) {
      ca = aero_uvw.x / uw;
      sa = aero_uvw.z / uw;
    }
  }
  Mat3 tw2b;
  tw2b.m[0][0] = ca * cb;
  tw2b.m[0][1] = -ca * sb;
  tw2b.m[0][2] = -sa;
  tw2b.m[1][0] = sb;
  tw2b.m[1][1] = cb;
  tw2b.m[1][2] = 0.0;
  tw2b.m[2][0] = sa * cb;
  tw2b.m[2][1] = -sa * sb;
  tw2b.m[2][2] = ca;
  const double qbar = 0.5 * atm.density_slug_ft3 * vt2;
  const double mach = vt / atm.sound_speed_fps;
  p[sl.alpha] = alpha;
  p[sl.beta] = beta;
  p[sl.alphadot] = adot;
  p[sl.betadot] = bdot;
  p[sl.vt_fps] = vt;
  p[sl.qbar] = qbar;
  p[sl.mach] = mach;
  if (store_air_data) {
    p[late.alpha_deg] = alpha * kRadToDeg;
    p[late.beta_deg] = beta * kRadToDeg;
    p[late.mag_beta] = std::fabs(beta);
    p[late.alphadot_deg] = adot * kRadToDeg;
    p[late.betadot_deg] = bdot * kRadToDeg;
    p[late.vtrue_kts] = vt * kFpsToKts;
    p[late.qbar_uw] = 0.5 * atm.density_slug_ft3 * muw;
    p[late.qbar_uv] = 0.5 * atm.density_slug_ft3 * (u2 + v2);
    p[late.mach_u] = aero_uvw.x / atm.sound_speed_fps;
    p[late.ve_kts] = std::sqrt(2.0 * qbar / atmosphere_.sea_level_density()) * kFpsToKts;
  }
  if (gamma_read_) p[late.gamma] = std::atan2(-local_frame().vned_fps.z, ground_speed());
  p[sl.p_aero] = aero_pqr.x;
  p[sl.q_aero] = aero_pqr.y;
  p[sl.r_aero] = aero_pqr.z;
  p[sl.u_aero] = aero_uvw.x;
  p[sl.v_aero] = aero_uvw.y;
  p[sl.w_aero] = aero_uvw.z;

  // Propulsion.
  Vec3 prop_force, prop_moment;
  if (!engines_.empty()) {
    PropulsionInputs in;
    in.aero_uvw_fps = aero_uvw;
    in.aero_pqr_rad_s = aero_pqr;
    in.pqr_eci_rad_s = eom.pqr_eci_rad_s;
    in.density = atm.density_slug_ft3;
    in.sound_speed = atm.sound_speed_fps;
    in.dt = dt;
    in.cg_in = cg_in_;
    for (const Engine& e : engines_) run_engine(e, in, p, prop_force, prop_moment);
  }
  p[sl.fbx_prop] = prop_force.x;
  p[sl.fby_prop] = prop_force.y;
  p[sl.fbz_prop] = prop_force.z;
  p[sl.l_prop] = prop_moment.x;
  p[sl.m_prop] = prop_moment.y;
  p[sl.n_prop] = prop_moment.z;

  // Aerodynamics. cl-squared uses the lift of the previous step with the current qbar.
  if (qbar > 1.0) {
    const double cl = s.lift_lbf / (wing_area_ * qbar);
    p[sl.cl_squared] = cl * cl;
  }
  aero_pre_list_.eval_and_store(p);
  if (vt != 0.0) {
    p[sl.bi2vel] = wing_span_ / (2.0 * vt);
    p[sl.ci2vel] = chord_ / (2.0 * vt);
  }
  if (store_aero) {
    p[late.alpha_wing] = alpha + wing_incidence_;
    p[late.qbar_area] = wing_area_ * qbar;
  }
  // The nine sums in run order: forces, forces at the CG, moments (nothing else touches the
  // property array in between, so the moments may be summed here already).
  double sums[9];
  if (aero_sums_) {
    aero_sums_->eval(p, sums);
  } else {
    sums[0] = sum_functions(aero_list_[0], p);
    sums[1] = sum_functions(aero_list_[1], p);
    sums[2] = sum_functions(aero_list_[2], p);
    for (std::size_t i = 0; i < 3; ++i) sums[3 + i] = sum_functions(aero_at_cg_list_[i], p);
    for (std::size_t i = 0; i < 3; ++i) sums[6 + i] = sum_functions(aero_list_[3 + i], p);
  }
  Vec3 native{sums[0], sums[1], sums[2]};
  Vec3 native_cg{sums[3], sums[4], sums[5]};
  Mat3 ts2b;
  ts2b.m[0][0] = ca;
  ts2b.m[0][2] = -sa;
  ts2b.m[1][1] = 1.0;
  ts2b.m[2][0] = sa;
  ts2b.m[2][2] = ca;
  Vec3 aero_force, aero_force_cg;
  switch (force_axes_) {
    case ForceAxes::kBody:
      aero_force = native;
      aero_force_cg = native_cg;
      break;
    case ForceAxes::kWind:
      aero_force = tw2b * Vec3{-native.x, native.y, -native.z};
      aero_force_cg = tw2b * Vec3{-native_cg.x, native_cg.y, -native_cg.z};
      break;
    case ForceAxes::kBodyAxialNormal:
      aero_force = {-native.x, native.y, -native.z};
      aero_force_cg = {-native_cg.x, native_cg.y, -native_cg.z};
      break;
    case ForceAxes::kStability:
      aero_force = ts2b * Vec3{-native.x, native.y, -native.z};
      aero_force_cg = ts2b * Vec3{-native_cg.x, native_cg.y, -native_cg.z};
      break;
  }
  const Vec3 m_mrc{sums[6], sums[7], sums[8]};
  Vec3 m_body = m_mrc;
  if (moment_axes_ == MomentAxes::kStability) m_body = ts2b * m_mrc;
  if (moment_axes_ == MomentAxes::kWind) m_body = tw2b * m_mrc;
  const Vec3 aero_moment = m_body + cross(aero_rp_body_, aero_force);
  aero_force += aero_force_cg;
  const Vec3 fw = transposed_times(tw2b, aero_force);
  s.lift_lbf = -fw.z;
  p[sl.lift] = -fw.z;
  p[sl.drag] = -fw.x;
  p[sl.side] = fw.y;
  if (store_aero) p[late.lod] = fw.x != 0.0 ? std::fabs(fw.z / fw.x) : 0.0;
  p[sl.fbx_aero] = aero_force.x;
  p[sl.fby_aero] = aero_force.y;
  p[sl.fbz_aero] = aero_force.z;
  p[sl.l_aero] = aero_moment.x;
  p[sl.m_aero] = aero_moment.y;
  p[sl.n_aero] = aero_moment.z;

  // Ground reactions (terrain at 0 ft geodetic). Skipped high above any terrain.
  Vec3 gear_force, gear_moment;
  bool wow = false;
  GroundCheck check{h_sl, 0.0};
  if (h_sl < 1000.0) {
    check.cg_agl_ft = earth::to_geodetic(k.ecef_ft).alt_ft;
    if (!gear_.empty()) {
      GroundInputs gi;
      gi.uvw_fps = k.uvw_fps;
      gi.pqr_rad_s = k.pqr_rad_s;
      gi.tl2b = local_frame().tl2b;
      gi.tb2l = k.tl2b.transposed();
      gi.alt_geod_ft = check.cg_agl_ft;
      gi.dt = dt;
      gi.mass_slug = mass_slug_;
      gi.jinv = jinv_;
      gi.cg_in = cg_in_;
      wow = run_ground(gear_, gi, p, gear_force, gear_moment, check.sink_fps);
    }
  } else {
    for (const GearContact& g : gear_) p[g.wow] = 0.0;
  }
  p[sl.wow] = wow ? 1.0 : 0.0;
  p[sl.fbx_gear] = gear_force.x;
  p[sl.fby_gear] = gear_force.y;
  p[sl.fbz_gear] = gear_force.z;

  // Aircraft: total forces and moments; accelerations.
  const Vec3 force = aero_force + prop_force + gear_force;
  const Vec3 moment = aero_moment + prop_moment + gear_moment;
  p[sl.l_total] = moment.x;
  p[sl.m_total] = moment.y;
  p[sl.n_total] = moment.z;
  accelerations(eom, k, force, moment, inverse_mass_, j_, jinv_, gravity);
  if (store_totals) {
    store(p, late.fbx_total, late.fby_total, late.fbz_total, force);
    store(p, late.udot, late.vdot, late.wdot, eom.uvw_dot);
    store(p, late.pdot, late.qdot, late.rdot, eom.pqr_dot);
    p[late.nz] = -(force.z / mass_slug_) / kStandardGravity;
  }
  return check;
}

void AircraftModel::evaluate(AircraftState& s) const {
  Kinematics k;
  compute_inertial_kinematics(s.eom, k);
  run_forces(s, k, 0.0);
}

void AircraftModel::initialize(AircraftState& s, const InitialState& ic) const {
  s.props = initial_props_;
  s.failed = false;
  s.failure = Failure::kNone;
  s.lift_lbf = 0.0;
  // (deg * pi) / 180 rounds differently from deg * kDegToRad; the reference replays use this.
  const Vec3 ecef = earth::from_geodetic_msl(ic.lat_deg * std::numbers::pi / 180.0,
                                             ic.lon_deg * std::numbers::pi / 180.0, ic.alt_msl_ft);
  set_initial_state(s.eom, ecef, ic.phi_rad, ic.theta_rad, ic.psi_rad, ic.uvw_fps, ic.pqr_rad_s);
  set_controls(s, ic.controls);
  set_prop_rpm(s, ic.prop_rpm);
  fcs_.initialize(s.props.data());
  // RunIC and trim run the models with integration suspended; the one-step lags (lift for
  // cl-squared, udot/wdot for alphadot) settle to the steady values within a few passes.
  for (int i = 0; i < 8; ++i) evaluate(s);
  initialize_history(s.eom);
}

void AircraftModel::step(AircraftState& s, double dt) const {
  Kinematics k;
  step(s, dt, k);
}

void AircraftModel::step(AircraftState& s, double dt, Kinematics& k) const {
  if (s.failed) return;
  propagate(s.eom, dt);
  compute_inertial_kinematics(s.eom, k);
  const GroundCheck ground = run_forces(s, k, dt);
  const EomState& e = s.eom;
  const double* p = s.props.data();
  // Squared bounds: no square root on the path of every step.
  constexpr double kMaxSpeed2 = kMaxSpeed_fps * kMaxSpeed_fps;
  constexpr double kMaxRate2 = kMaxBodyRate_rad_s * kMaxBodyRate_rad_s;
  Failure why = Failure::kNone;
  const double non_finite_probe =
      zero_unless_non_finite(e.pos_eci_ft) + zero_unless_non_finite(e.vel_eci_fps) +
      zero_unless_non_finite(e.pqr_eci_rad_s) + zero_unless_non_finite(e.uvwi_dot) +
      zero_unless_non_finite(e.pqri_dot) + e.q_eci_to_body.w * 0.0;
  if (std::isnan(non_finite_probe)) {
    why = Failure::kNonFinite;
  } else if (ground.cg_agl_ft < -kCrashDepth_ft) {
    why = Failure::kBelowTerrain;
  } else if (ground.sink_fps > kCrashSinkRate_fps) {
    why = Failure::kHardImpact;
  } else if (p[kModelSlots.h_sl] > kMaxAltitude_ft) {
    why = Failure::kTooHigh;
  } else if (norm_squared(k.uvw_fps) > kMaxSpeed2 || p[kModelSlots.vt_fps] > kMaxSpeed_fps) {
    why = Failure::kTooFast;
  } else if (norm_squared(k.pqr_rad_s) > kMaxRate2) {
    why = Failure::kTumbling;
  }
  if (why != Failure::kNone) {
    s.failed = true;
    s.failure = why;
  }
}

std::string_view describe(Failure f) {
  // The figures are the constants of aircraft.hpp.
  switch (f) {
    case Failure::kNone:
      return "not failed";
    case Failure::kNonFinite:
      return "the state went non-finite";
    case Failure::kBelowTerrain:
      return "crashed: the CG went below the terrain";
    case Failure::kHardImpact:
      return "crashed: a contact point struck the ground faster than 44 ft/s (30 mph)";
    case Failure::kTooHigh:
      return "left the envelope: above 300,000 ft";
    case Failure::kTooFast:
      return "left the envelope: faster than 30,000 ft/s";
    case Failure::kTumbling:
      return "left the envelope: a body rate above 100 rad/s";
  }
  return "failed";
}

void AircraftModel::step_all(std::span<AircraftState> aircraft, double dt) const {
  // One per thread, for every fleet and call: a step overwrites what it reads, and the zeros of
  // Ti2ec are never written (compute_inertial_kinematics), so neither an aircraft nor a call
  // needs a new, zeroed one (63 doubles: about 90 instructions a call, the most at 1 aircraft).
  thread_local Kinematics k;
  for (AircraftState& s : aircraft) step(s, dt, k);
}

std::size_t AircraftModel::state_bytes() const {
  return sizeof(AircraftState) + initial_props_.size() * sizeof(double);
}

}  // namespace aerie::fdm
