#pragma once
// The property slots an aircraft model computes each step, resolved once at load time (the
// engine's part of JSBSim's property tree: aero/*, velocities/*, atmosphere/*, forces/*, ...).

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
  PropertyId v_north = 0, v_east = 0, v_down = 0, h_dot = 0, gamma = 0;
  PropertyId phi = 0, theta = 0, psi = 0, phi_deg = 0, theta_deg = 0, psi_deg = 0;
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

}  // namespace aerie::fdm
