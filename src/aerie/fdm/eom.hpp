#pragma once
// Equations of motion as JSBSim's FGPropagate and FGAccelerations do them by default.
//
// The state is integrated in the inertial frame (ECI): position and velocity of the CG, the
// ECI-to-body attitude quaternion and the body rates relative to ECI. The Earth turns under it
// (earth position angle). Integrators (JSBSim's defaults): rectangular Euler for the quaternion
// and the rates, Adams-Bashforth 2 for the velocity and Adams-Bashforth 3 for the position, each
// using the derivatives computed at the end of the previous step. Units: ft, s, rad, slug, lbf.

#include "aerie/base/vec3.hpp"
#include "aerie/fdm/earth.hpp"

namespace aerie::fdm {

// The integrated state of one aircraft plus the derivative history the integrators need.
struct EomState {
  Vec3 pos_eci_ft;
  Vec3 vel_eci_fps;
  Quat q_eci_to_body;
  Vec3 pqr_eci_rad_s;    // body rates relative to ECI, in body axes
  double epa_rad = 0.0;  // earth position angle
  double time_s = 0.0;

  // Derivatives at the current state (computed by accelerations() at the end of a step).
  Quat qdot;
  Vec3 pqri_dot;  // d/dt of pqr_eci in body axes
  Vec3 uvwi_dot;  // inertial acceleration in ECI
  Vec3 uvw_dot;   // body acceleration relative to ECEF, body axes (accelerations/udot...)
  Vec3 pqr_dot;

  // Adams-Bashforth history: inertial velocity at steps n-1, n-2; acceleration at n-1.
  Vec3 vel_hist[2];
  Vec3 acc_hist;
};

// Transformation matrices and Earth-relative quantities derived from an EomState.
struct Kinematics {
  Vec3 ecef_ft;
  // The inverse rotations (ECEF -> ECI, body -> ECI, body -> local) are the transposes: a step
  // applies them with transposed_times() rather than building them.
  Mat3 ti2ec;  // ECI -> ECEF
  Mat3 tl2ec;  // local NED -> ECEF
  Mat3 ti2b;
  Mat3 tl2b;
  Mat3 tec2b;               // (ECEF->local and body->ECEF are not needed by a step: not computed)
  Vec3 uvw_fps;             // velocity relative to ECEF, body axes
  Vec3 pqr_rad_s;           // body rates relative to ECEF
  Vec3 vned_fps;            // velocity relative to ECEF in the local frame
  Vec3 omega_body;          // Earth rate in body axes
  Vec3 omega_cross_pos;     // cross(kEarthOmega, pos_eci_ft): for uvw and for accelerations()
  Vec3 gravity_ecef;        // J2 gravitation at the position (ft/s^2)
  double radius_ft = 0.0;   // norm(ecef_ft)
  double sin_lat_gc = 0.0;  // ecef_ft.z / radius_ft: sine of the geocentric latitude
};

inline constexpr Vec3 kEarthOmega{0.0, 0.0, earth::kRotationRate_rad_s};

// a.transposed() * v with the same products and sums in the same order (the same bits), without
// building the transpose.
inline Vec3 transposed_times(const Mat3& a, const Vec3& v) {
  return {a.m[0][0] * v.x + a.m[1][0] * v.y + a.m[2][0] * v.z,
          a.m[0][1] * v.x + a.m[1][1] * v.y + a.m[2][1] * v.z,
          a.m[0][2] * v.x + a.m[1][2] * v.y + a.m[2][2] * v.z};
}

Kinematics compute_kinematics(const EomState& s);
// compute_kinematics() without the local frame, into k: what every step needs. A step adds the
// local frame only when something reads it (add_local_frame); until then tl2ec, tl2b and
// vned_fps keep what they held. The zeros of ti2ec are not written: k is a Kinematics only this
// function and add_local_frame() have written to (a step_all() reuses one for the whole fleet
// rather than zeroing a new one for each aircraft).
void compute_inertial_kinematics(const EomState& s, Kinematics& k);
// The local frame of k from its position, gravity and Tec2b: the same bits as
// compute_kinematics() gives.
void add_local_frame(Kinematics& k);

// Sets position, attitude and velocities from Earth-relative values (as FGPropagate::
// SetInitialState), epa = 0. Derivatives and history are left zero.
void set_initial_state(EomState& s, const Vec3& ecef_ft, double phi, double theta, double psi,
                       const Vec3& uvw_fps, const Vec3& pqr_rad_s);

// One integration step (FGPropagate::Run): integrates with the stored derivatives and
// updates the quaternion derivative for the new state.
void propagate(EomState& s, double dt);

// FGAccelerations::CalculatePQRdot / CalculateUVWdot for total body forces and moments; k is
// the kinematics of s as it is (compute_inertial_kinematics(s, k)); inverse_mass is 1.0 / mass
// (computed once per model, as Vec3's division by the mass would compute it each step).
struct MassProperties;
void accelerations(EomState& s, const Kinematics& k, const Vec3& force_lbf,
                   const Vec3& moment_lbf_ft, double inverse_mass, const Mat3& j, const Mat3& jinv,
                   const Vec3& gravity_ecef);

// FGPropagate::InitializeDerivatives: fills the integrator history with the current values.
void initialize_history(EomState& s);

// Quaternion of a rotation matrix (FGMatrix33::GetQuaternion).
Quat quaternion_from_matrix(const Mat3& t);
// Euler angles (phi, theta, psi) of Tl2b, psi in [0, 2 pi) as JSBSim reports it.
Vec3 euler_angles(const Mat3& tl2b);

}  // namespace aerie::fdm
