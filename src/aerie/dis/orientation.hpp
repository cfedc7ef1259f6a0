#pragma once
// The geometry DIS needs, on top of base's WGS84 code (aerie/base/geodesy.hpp).
//
// DIS places entities in geocentric WGS84 ECEF: location in metres, velocity in m/s, and
// orientation as Euler angles (psi, theta, phi) of the body relative to ECEF, rotation order
// 3-2-1 (z-y-x): starting from body axes aligned with ECEF X, Y, Z, rotate psi about Z, then
// theta about the new Y, then phi about the new X. So, with R1, R2, R3 the frame rotations
// about x, y, z, the ECEF-to-body matrix is T_eb = R1(phi) R2(theta) R3(psi), the same form
// as NED roll/pitch/heading with ECEF in place of NED, and
//   T_eb = T_nb(roll, pitch, heading) * T_en(lat, lon)
// where T_en is ECEF-to-NED at the entity's geodetic latitude and longitude.
//
// At theta = +-90 degrees (body x along the Earth's axis, e.g. level flight north or south at
// the equator) psi and phi are not separate; the extraction then sets phi = 0 and puts the
// whole rotation in psi. Either way the angles rebuild the same matrix.

#include "aerie/base/geodesy.hpp"
#include "aerie/base/vec3.hpp"
#include "aerie/dis/pdu.hpp"

namespace aerie::dis {

// Attitude of the body relative to the local NED frame, 3-2-1 order.
struct NedAttitude {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double heading_rad = 0.0;
};

// DIS location from geodetic coordinates and back (base's WGS84, exact both ways).
inline Vec3 location_from_geodetic(const geo::Geodetic& g) {
  return geo::geodetic_to_ecef(g);
}
inline geo::Geodetic geodetic_from_location(const Vec3& ecef_m) {
  return geo::ecef_to_geodetic(ecef_m);
}

// A velocity in the local NED frame at (lat, lon) expressed in ECEF, and back.
Vec3 ned_to_ecef_velocity(const Vec3& v_ned_mps, double lat_rad, double lon_rad);
Vec3 ecef_to_ned_velocity(const Vec3& v_ecef_mps, double lat_rad, double lon_rad);

// T with v_body = T * v_ref for 3-2-1 Euler angles (phi about x, theta about y, psi about z).
Mat3 euler_321_matrix(double phi_rad, double theta_rad, double psi_rad);
// The 3-2-1 angles of T (v_body = T * v_ref) as (phi, theta, psi), theta in [-pi/2, pi/2];
// at theta = +-pi/2 phi is 0 (see above).
Vec3 euler_321_angles(const Mat3& t);

// Body-to-ECEF rotation (v_ecef = C * v_body) of a body with NED attitude at (lat, lon).
Mat3 body_to_ecef_matrix(const NedAttitude& att, double lat_rad, double lon_rad);

// DIS orientation of a body with NED attitude `att` at (lat, lon), and the inverse.
EulerAngles dis_orientation_from_ned(const NedAttitude& att, double lat_rad, double lon_rad);
NedAttitude ned_attitude_from_dis(const EulerAngles& o, double lat_rad, double lon_rad);

}  // namespace aerie::dis
