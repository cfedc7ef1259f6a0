#pragma once
// The property slots an aircraft model computes each step, resolved once at load time (the
// engine's part of JSBSim's property tree: aero/*, velocities/*, atmosphere/*, forces/*, ...).

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string_view>

#include "aerie/fdm/property.hpp"

namespace aerie::fdm {

struct ModelSlots {
  // pilot inputs (written from outside)
  PropertyId aileron_cmd = 0, elevator_cmd = 0, rudder_cmd = 0;
  PropertyId pitch_trim_cmd = 0, roll_trim_cmd = 0, yaw_trim_cmd = 0;
  PropertyId steer_cmd = 0, left_brake = 0, right_brake = 0, center_brake = 0, gear_cmd = 0;
  PropertyId gear_pos = 0;
  // simulation
  PropertyId sim_time = 0, sim_dt = 0;
  // atmosphere
  PropertyId rho = 0, temperature = 0, pressure = 0, sound_speed = 0, rho_sl = 0, sigma = 0;
  PropertyId wind_north = 0, wind_east = 0, wind_down = 0;
  // auxiliary
  PropertyId qbar = 0, qbar_uw = 0, qbar_uv = 0, alpha = 0, beta = 0, alpha_deg = 0, beta_deg = 0,
             mag_beta = 0, alphadot = 0, betadot = 0, alphadot_deg = 0, betadot_deg = 0;
  PropertyId vt_fps = 0, vtrue_kts = 0, mach = 0, mach_u = 0, ve_kts = 0, vg_fps = 0;
  PropertyId p_aero = 0, q_aero = 0, r_aero = 0, u_aero = 0, v_aero = 0, w_aero = 0;
  PropertyId u = 0, v = 0, w = 0, p = 0, q = 0, r = 0;
  PropertyId v_north = 0, v_east = 0, v_down = 0, h_dot = 0;
  // Interned last by the loader (a step computes them only when something else reads them, which
  // it can tell only at the end): not in kModelSlotSpecs, so 0 in kModelSlots. Use the model's
  // own ModelSlots for these, and for the derived slots (kDerivedSlotSpecs).
  PropertyId gamma = 0, phi = 0, theta = 0, psi = 0, phi_deg = 0, theta_deg = 0, psi_deg = 0;
  PropertyId h_sl = 0, h_agl = 0, lat_gc = 0, lon = 0, h_b_cg = 0, h_b_mac = 0;
  // aerodynamics
  PropertyId cl_squared = 0, bi2vel = 0, ci2vel = 0, alpha_wing = 0, qbar_area = 0;
  PropertyId fbx_aero = 0, fby_aero = 0, fbz_aero = 0, l_aero = 0, m_aero = 0, n_aero = 0;
  PropertyId lift = 0, drag = 0, side = 0, lod = 0;
  PropertyId fbx_prop = 0, fby_prop = 0, fbz_prop = 0, l_prop = 0, m_prop = 0, n_prop = 0;
  PropertyId fbx_gear = 0, fby_gear = 0, fbz_gear = 0, wow = 0;
  PropertyId fbx_total = 0, fby_total = 0, fbz_total = 0, l_total = 0, m_total = 0, n_total = 0;
  PropertyId udot = 0, vdot = 0, wdot = 0, pdot = 0, qdot = 0, rdot = 0, nz = 0;
};

// The names of the slots, in the order a model interns them first into its empty catalog: slot i
// is always the i-th name, so a step can use the slots as the constants kModelSlots (stores at
// fixed offsets rather than loading each slot number first). `input`: set from outside (pilot,
// wind); `field`: the ModelSlots member (none for the inputs a step does not read).
struct ModelSlotSpec {
  std::string_view name;
  PropertyId ModelSlots::*field;
  bool input;
};
inline constexpr ModelSlotSpec kModelSlotSpecs[] = {
    {"fcs/aileron-cmd-norm", &ModelSlots::aileron_cmd, true},
    {"fcs/elevator-cmd-norm", &ModelSlots::elevator_cmd, true},
    {"fcs/rudder-cmd-norm", &ModelSlots::rudder_cmd, true},
    {"fcs/pitch-trim-cmd-norm", &ModelSlots::pitch_trim_cmd, true},
    {"fcs/roll-trim-cmd-norm", &ModelSlots::roll_trim_cmd, true},
    {"fcs/yaw-trim-cmd-norm", &ModelSlots::yaw_trim_cmd, true},
    {"fcs/steer-cmd-norm", &ModelSlots::steer_cmd, true},
    {"fcs/left-brake-cmd-norm", &ModelSlots::left_brake, true},
    {"fcs/right-brake-cmd-norm", &ModelSlots::right_brake, true},
    {"fcs/center-brake-cmd-norm", &ModelSlots::center_brake, true},
    {"gear/gear-cmd-norm", &ModelSlots::gear_cmd, true},
    {"gear/gear-pos-norm", &ModelSlots::gear_pos, true},
    {"fcs/flap-cmd-norm", nullptr, true},
    {"fcs/speedbrake-cmd-norm", nullptr, true},
    {"fcs/spoiler-cmd-norm", nullptr, true},
    {"fcs/mixture-cmd-norm", nullptr, true},
    {"fcs/flap-pos-deg", nullptr, true},
    {"fcs/flap-pos-norm", nullptr, true},
    {"simulation/dt", &ModelSlots::sim_dt, false},
    {"atmosphere/rho-slugs_ft3", &ModelSlots::rho, false},
    {"atmosphere/T-R", &ModelSlots::temperature, false},
    {"atmosphere/P-psf", &ModelSlots::pressure, false},
    {"atmosphere/a-fps", &ModelSlots::sound_speed, false},
    {"atmosphere/wind-north-fps", &ModelSlots::wind_north, true},
    {"atmosphere/wind-east-fps", &ModelSlots::wind_east, true},
    {"atmosphere/wind-down-fps", &ModelSlots::wind_down, true},
    {"aero/qbar-psf", &ModelSlots::qbar, false},
    {"aero/alpha-rad", &ModelSlots::alpha, false},
    {"aero/beta-rad", &ModelSlots::beta, false},
    {"aero/alphadot-rad_sec", &ModelSlots::alphadot, false},
    {"aero/betadot-rad_sec", &ModelSlots::betadot, false},
    {"velocities/vt-fps", &ModelSlots::vt_fps, false},
    {"velocities/mach", &ModelSlots::mach, false},
    {"velocities/p-aero-rad_sec", &ModelSlots::p_aero, false},
    {"velocities/q-aero-rad_sec", &ModelSlots::q_aero, false},
    {"velocities/r-aero-rad_sec", &ModelSlots::r_aero, false},
    {"velocities/u-aero-fps", &ModelSlots::u_aero, false},
    {"velocities/v-aero-fps", &ModelSlots::v_aero, false},
    {"velocities/w-aero-fps", &ModelSlots::w_aero, false},
    {"position/h-sl-ft", &ModelSlots::h_sl, false},
    {"aero/cl-squared", &ModelSlots::cl_squared, false},
    {"aero/bi2vel", &ModelSlots::bi2vel, false},
    {"aero/ci2vel", &ModelSlots::ci2vel, false},
    {"forces/fbx-aero-lbs", &ModelSlots::fbx_aero, false},
    {"forces/fby-aero-lbs", &ModelSlots::fby_aero, false},
    {"forces/fbz-aero-lbs", &ModelSlots::fbz_aero, false},
    {"moments/l-aero-lbsft", &ModelSlots::l_aero, false},
    {"moments/m-aero-lbsft", &ModelSlots::m_aero, false},
    {"moments/n-aero-lbsft", &ModelSlots::n_aero, false},
    {"forces/fwz-aero-lbs", &ModelSlots::lift, false},
    {"forces/fwx-aero-lbs", &ModelSlots::drag, false},
    {"forces/fwy-aero-lbs", &ModelSlots::side, false},
    {"forces/fbx-prop-lbs", &ModelSlots::fbx_prop, false},
    {"forces/fby-prop-lbs", &ModelSlots::fby_prop, false},
    {"forces/fbz-prop-lbs", &ModelSlots::fbz_prop, false},
    {"moments/l-prop-lbsft", &ModelSlots::l_prop, false},
    {"moments/m-prop-lbsft", &ModelSlots::m_prop, false},
    {"moments/n-prop-lbsft", &ModelSlots::n_prop, false},
    {"forces/fbx-gear-lbs", &ModelSlots::fbx_gear, false},
    {"forces/fby-gear-lbs", &ModelSlots::fby_gear, false},
    {"forces/fbz-gear-lbs", &ModelSlots::fbz_gear, false},
    {"gear/wow", &ModelSlots::wow, false},
    {"moments/l-total-lbsft", &ModelSlots::l_total, false},
    {"moments/m-total-lbsft", &ModelSlots::m_total, false},
    {"moments/n-total-lbsft", &ModelSlots::n_total, false},
};

// Slots a step computes from values it keeps anyway (other slots, the EOM state, the model's
// constants) with the same operations: alpha in degrees, the true airspeed in knots, the total
// forces, the accelerations... A step stores a group only when something in the model reads
// one of its slots (the loader interns the group last, like the attitude angles, and then
// keeps it per aircraft); otherwise the slots are the model's and AircraftModel::property()
// computes them on demand, the same bits as the step would have stored.
enum class DerivedGroup : std::uint8_t {
  kKinematics,
  kAtmosphere,
  kAirData,
  kAero,
  kTotals,
  kPosition  // geocentric position and heights over the wingspan (ground-effect tables read them)
};
inline constexpr std::size_t kDerivedGroups = 6;
struct DerivedSlotSpec {
  std::string_view name;
  PropertyId ModelSlots::*field;
  DerivedGroup group;
};
inline constexpr DerivedSlotSpec kDerivedSlotSpecs[] = {
    {"simulation/sim-time-sec", &ModelSlots::sim_time, DerivedGroup::kKinematics},
    {"atmosphere/rho-sl-slugs_ft3", &ModelSlots::rho_sl, DerivedGroup::kAtmosphere},
    {"atmosphere/sigma", &ModelSlots::sigma, DerivedGroup::kAtmosphere},
    {"aero/qbarUW-psf", &ModelSlots::qbar_uw, DerivedGroup::kAirData},
    {"aero/qbarUV-psf", &ModelSlots::qbar_uv, DerivedGroup::kAirData},
    {"aero/alpha-deg", &ModelSlots::alpha_deg, DerivedGroup::kAirData},
    {"aero/beta-deg", &ModelSlots::beta_deg, DerivedGroup::kAirData},
    {"aero/mag-beta-rad", &ModelSlots::mag_beta, DerivedGroup::kAirData},
    {"aero/alphadot-deg_sec", &ModelSlots::alphadot_deg, DerivedGroup::kAirData},
    {"aero/betadot-deg_sec", &ModelSlots::betadot_deg, DerivedGroup::kAirData},
    {"velocities/vtrue-kts", &ModelSlots::vtrue_kts, DerivedGroup::kAirData},
    {"velocities/machU", &ModelSlots::mach_u, DerivedGroup::kAirData},
    {"velocities/ve-kts", &ModelSlots::ve_kts, DerivedGroup::kAirData},
    {"velocities/vg-fps", &ModelSlots::vg_fps, DerivedGroup::kKinematics},
    {"velocities/u-fps", &ModelSlots::u, DerivedGroup::kKinematics},
    {"velocities/v-fps", &ModelSlots::v, DerivedGroup::kKinematics},
    {"velocities/w-fps", &ModelSlots::w, DerivedGroup::kKinematics},
    {"velocities/p-rad_sec", &ModelSlots::p, DerivedGroup::kKinematics},
    {"velocities/q-rad_sec", &ModelSlots::q, DerivedGroup::kKinematics},
    {"velocities/r-rad_sec", &ModelSlots::r, DerivedGroup::kKinematics},
    {"velocities/v-north-fps", &ModelSlots::v_north, DerivedGroup::kKinematics},
    {"velocities/v-east-fps", &ModelSlots::v_east, DerivedGroup::kKinematics},
    {"velocities/v-down-fps", &ModelSlots::v_down, DerivedGroup::kKinematics},
    {"velocities/h-dot-fps", &ModelSlots::h_dot, DerivedGroup::kKinematics},
    {"position/h-agl-ft", &ModelSlots::h_agl, DerivedGroup::kKinematics},
    {"position/lat-gc-rad", &ModelSlots::lat_gc, DerivedGroup::kPosition},
    {"position/long-gc-rad", &ModelSlots::lon, DerivedGroup::kPosition},
    {"aero/h_b-cg-ft", &ModelSlots::h_b_cg, DerivedGroup::kPosition},
    {"aero/h_b-mac-ft", &ModelSlots::h_b_mac, DerivedGroup::kPosition},
    {"aero/alpha-wing-rad", &ModelSlots::alpha_wing, DerivedGroup::kAero},
    {"aero/qbar-area", &ModelSlots::qbar_area, DerivedGroup::kAero},
    {"forces/lod-norm", &ModelSlots::lod, DerivedGroup::kAero},
    {"forces/fbx-total-lbs", &ModelSlots::fbx_total, DerivedGroup::kTotals},
    {"forces/fby-total-lbs", &ModelSlots::fby_total, DerivedGroup::kTotals},
    {"forces/fbz-total-lbs", &ModelSlots::fbz_total, DerivedGroup::kTotals},
    {"accelerations/udot-ft_sec2", &ModelSlots::udot, DerivedGroup::kTotals},
    {"accelerations/vdot-ft_sec2", &ModelSlots::vdot, DerivedGroup::kTotals},
    {"accelerations/wdot-ft_sec2", &ModelSlots::wdot, DerivedGroup::kTotals},
    {"accelerations/pdot-rad_sec2", &ModelSlots::pdot, DerivedGroup::kTotals},
    {"accelerations/qdot-rad_sec2", &ModelSlots::qdot, DerivedGroup::kTotals},
    {"accelerations/rdot-rad_sec2", &ModelSlots::rdot, DerivedGroup::kTotals},
    {"accelerations/Nz", &ModelSlots::nz, DerivedGroup::kTotals},
};

inline constexpr ModelSlots kModelSlots = [] {
  ModelSlots s;
  for (std::size_t i = 0; i < std::size(kModelSlotSpecs); ++i) {
    if (kModelSlotSpecs[i].field != nullptr)
      s.*(kModelSlotSpecs[i].field) = static_cast<PropertyId>(i);
  }
  return s;
}();

}  // namespace aerie::fdm
