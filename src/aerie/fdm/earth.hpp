#pragma once
// The Earth as JSBSim's FGInertial and FGLocation model it by default: a WGS84 ellipsoid
// rotating at a constant rate, J2 gravitation, and JSBSim's geodesy (Fukushima's geodetic
// latitude, sea-level radius at the geocentric latitude, h-sl = |r| - that radius). All in
// JSBSim's units: ft, s, rad. Stateless functions over ECEF vectors.

#include "aerie/base/geodesy.hpp"
#include "aerie/base/vec3.hpp"

namespace aerie::fdm::earth {

inline constexpr double kSemiMajor_ft = 20925646.32546;
inline constexpr double kSemiMinor_ft = 20855486.5951;
inline constexpr double kGM_ft3_s2 = 14.0764417572E15;
inline constexpr double kJ2 = 1.08262982E-03;
inline constexpr double kRotationRate_rad_s = geo::kEarthRotationRate_rad_s;
inline constexpr double kEc = kSemiMinor_ft / kSemiMajor_ft;
inline constexpr double kEc2 = kEc * kEc;
inline constexpr double kE2 = 1.0 - kEc2;
inline constexpr double kC = kSemiMajor_ft * kE2;

// J2 gravitational acceleration (ft/s^2) in ECEF at an ECEF position (ft).
Vec3 gravity_j2(const Vec3& ecef_ft);
// The same with the position's radius norm(ecef_ft) and sine of the geocentric latitude
// ecef_ft.z / radius already computed (a step needs both for h-sl too).
Vec3 gravity_j2(const Vec3& ecef_ft, double radius_ft, double sin_lat_gc);

// Geodetic latitude (rad) and height above the ellipsoid (ft) of an ECEF point.
struct GeodeticPoint {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double alt_ft = 0.0;
};
GeodeticPoint to_geodetic(const Vec3& ecef_ft);
Vec3 from_geodetic(double lat_rad, double lon_rad, double alt_ft);

// Geocentric latitude of an ECEF point.
double geocentric_latitude(const Vec3& ecef_ft);
// JSBSim's sea-level radius: the ellipsoid radius at the point's geocentric latitude.
double sea_level_radius(const Vec3& ecef_ft);
// JSBSim's h-sl: |r| minus the sea-level radius.
double altitude_msl(const Vec3& ecef_ft);

// Local-to-ECEF rotation: columns are North, East, Down. Down is the direction of J2
// gravitation minus the centrifugal acceleration at the sea-level point below (FGInertial::
// GetTl2ec), which is the geodetic vertical to within a few microradians.
Mat3 local_to_ecef(const Vec3& ecef_ft);
// The same with the J2 gravitation at ecef_ft already computed.
Mat3 local_to_ecef(const Vec3& ecef_ft, const Vec3& gravity_ecef);

// The ECEF point at geodetic latitude/longitude whose h-sl equals alt_msl_ft (iterated).
Vec3 from_geodetic_msl(double lat_rad, double lon_rad, double alt_msl_ft);

}  // namespace aerie::fdm::earth
