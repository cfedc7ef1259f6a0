#include "aerie/dis/orientation.hpp"

#include <cmath>

namespace aerie::dis {

Vec3 ned_to_ecef_velocity(const Vec3& v_ned_mps, double lat_rad, double lon_rad) {
  return geo::ecef_to_ned_matrix(lat_rad, lon_rad).transposed() * v_ned_mps;
}

Vec3 ecef_to_ned_velocity(const Vec3& v_ecef_mps, double lat_rad, double lon_rad) {
  return geo::ecef_to_ned_matrix(lat_rad, lon_rad) * v_ecef_mps;
}

Mat3 euler_321_matrix(double phi_rad, double theta_rad, double psi_rad) {
  const double cf = std::cos(phi_rad), sf = std::sin(phi_rad);
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  const double cs = std::cos(psi_rad), ss = std::sin(psi_rad);
  Mat3 t;
  t.m[0][0] = ct * cs;
  t.m[0][1] = ct * ss;
  t.m[0][2] = -st;
  t.m[1][0] = sf * st * cs - cf * ss;
  t.m[1][1] = sf * st * ss + cf * cs;
  t.m[1][2] = sf * ct;
  t.m[2][0] = cf * st * cs + sf * ss;
  t.m[2][1] = cf * st * ss - sf * cs;
  t.m[2][2] = cf * ct;
  return t;
}

Vec3 euler_321_angles(const Mat3& t) {
  // atan2 of both components keeps theta accurate near +-pi/2, where asin(-t02) loses half
  // its digits.
  const double cos_theta = std::hypot(t.m[0][0], t.m[0][1]);
  const double theta = std::atan2(-t.m[0][2], cos_theta);
  if (cos_theta < 1e-12) {
    // Gimbal lock: with phi = 0, row 1 (body y in the reference frame) is (-sin psi, cos psi, 0).
    return {0.0, theta, std::atan2(-t.m[1][0], t.m[1][1])};
  }
  return {std::atan2(t.m[1][2], t.m[2][2]), theta, std::atan2(t.m[0][1], t.m[0][0])};
}

namespace {
// ECEF-to-body matrix T_eb = T_nb * T_en.
Mat3 ecef_to_body(const NedAttitude& att, double lat_rad, double lon_rad) {
  return euler_321_matrix(att.roll_rad, att.pitch_rad, att.heading_rad) *
         geo::ecef_to_ned_matrix(lat_rad, lon_rad);
}
}  // namespace

Mat3 body_to_ecef_matrix(const NedAttitude& att, double lat_rad, double lon_rad) {
  return ecef_to_body(att, lat_rad, lon_rad).transposed();
}

EulerAngles dis_orientation_from_ned(const NedAttitude& att, double lat_rad, double lon_rad) {
  const Vec3 a = euler_321_angles(ecef_to_body(att, lat_rad, lon_rad));
  return {a.z, a.y, a.x};
}

NedAttitude ned_attitude_from_dis(const EulerAngles& o, double lat_rad, double lon_rad) {
  // T_nb = T_eb * T_ne, T_ne = T_en^T.
  const Mat3 t_nb = euler_321_matrix(o.phi_rad, o.theta_rad, o.psi_rad) *
                    geo::ecef_to_ned_matrix(lat_rad, lon_rad).transposed();
  const Vec3 a = euler_321_angles(t_nb);
  return {a.x, a.y, a.z};
}

}  // namespace aerie::dis
