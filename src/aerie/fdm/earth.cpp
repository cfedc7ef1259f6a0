#include "aerie/fdm/earth.hpp"

#include <cmath>

namespace aerie::fdm::earth {

namespace {

// Fukushima (2006), one Halley iteration, exactly as FGLocation does it: the geodetic latitude
// is atan(s1 / cc) (signed as z) and the height follows from s1, cc.
struct Fukushima {
  double rxy, s0, s1, cc;
};

Fukushima fukushima(const Vec3& p) {
  Fukushima f;
  f.rxy = std::sqrt(p.x * p.x + p.y * p.y);  // not std::hypot: no overflow here, and cheaper
  f.s0 = std::fabs(p.z);
  const double zc = kEc * f.s0;
  const double c0 = kEc * f.rxy;
  const double c02 = c0 * c0;
  const double s02 = f.s0 * f.s0;
  const double a02 = c02 + s02;
  const double a0 = std::sqrt(a02);
  const double a03 = a02 * a0;
  double s1 = zc * a03 + kC * s02 * f.s0;
  const double c1 = f.rxy * a03 - kC * c02 * c0;
  const double cs0c0 = kC * c0 * f.s0;
  const double b0 = 1.5 * cs0c0 * ((f.rxy * f.s0 - zc * c0) * a0 - cs0c0);
  f.s1 = s1 * a03 - b0 * f.s0;
  f.cc = kEc * (c1 * a03 - b0 * c0);
  return f;
}

}  // namespace

Vec3 gravity_j2(const Vec3& p) {
  const double r = norm(p);
  return gravity_j2(p, r, p.z / r);
}

Vec3 gravity_j2(const Vec3& p, double r, double sin_lat) {
  const double adivr = kSemiMajor_ft / r;
  const double pre_common = 1.5 * kJ2 * adivr * adivr;
  const double xy = 1.0 - 5.0 * sin_lat * sin_lat;
  const double z = 3.0 - 5.0 * sin_lat * sin_lat;
  const double gm_over_r2 = kGM_ft3_s2 / (r * r);
  return {-gm_over_r2 * ((1.0 + pre_common * xy) * p.x / r),
          -gm_over_r2 * ((1.0 + pre_common * xy) * p.y / r),
          -gm_over_r2 * ((1.0 + pre_common * z) * p.z / r)};
}

GeodeticPoint to_geodetic(const Vec3& p) {
  const Fukushima f = fukushima(p);
  GeodeticPoint g;
  g.lon_rad = (p.x == 0.0 && p.y == 0.0) ? 0.0 : std::atan2(p.y, p.x);
  g.lat_rad = (p.z < 0.0 ? -1.0 : 1.0) * std::atan(f.s1 / f.cc);
  const double s12 = f.s1 * f.s1;
  const double cc2 = f.cc * f.cc;
  g.alt_ft = (f.rxy * f.cc + f.s0 * f.s1 - kSemiMajor_ft * std::sqrt(kEc2 * s12 + cc2)) /
             std::sqrt(s12 + cc2);
  return g;
}

Vec3 from_geodetic(double lat, double lon, double h) {
  const double slat = std::sin(lat);
  const double clat = std::cos(lat);
  const double rn = kSemiMajor_ft / std::sqrt(1.0 - kE2 * slat * slat);
  return {(rn + h) * clat * std::cos(lon), (rn + h) * clat * std::sin(lon),
          ((1.0 - kE2) * rn + h) * slat};
}

double geocentric_latitude(const Vec3& p) {
  return std::atan2(p.z, std::hypot(p.x, p.y));
}

double sea_level_radius(const Vec3& p) {
  const double s = p.z / norm(p);
  return kSemiMajor_ft / std::sqrt(1.0 + kE2 * s * s / kEc2);
}

double altitude_msl(const Vec3& p) {
  return norm(p) - sea_level_radius(p);
}

Mat3 local_to_ecef(const Vec3& p) {
  return local_to_ecef(p, gravity_j2(p));
}

Mat3 local_to_ecef(const Vec3& p, const Vec3& gravity) {
  // The sea-level point below p needs only the sine and cosine of the geodetic latitude, which
  // Fukushima's iteration gives as a ratio (s1 / cc): no trigonometric call is needed.
  const Fukushima f = fukushima(p);
  const double rxy = f.rxy;
  const double s1 = f.s1;
  const double cc = f.cc;
  const double h = std::sqrt(s1 * s1 + cc * cc);
  const double slat = (p.z < 0.0 ? -1.0 : 1.0) * s1 / h;
  const double clat = cc / h;
  const double clon = rxy > 0.0 ? p.x / rxy : 1.0;
  const double slon = rxy > 0.0 ? p.y / rxy : 0.0;
  const double rn = kSemiMajor_ft / std::sqrt(1.0 - kE2 * slat * slat);
  const double w2 = kRotationRate_rad_s * kRotationRate_rad_s;
  // omega x (omega x s) = -w^2 (sx, sy, 0); subtracting it adds w^2 (sx, sy, 0).
  Vec3 down = gravity + Vec3{w2 * rn * clat * clon, w2 * rn * clat * slon, 0.0};
  down = normalized(down);
  const Vec3 east = rxy > 0.0 ? Vec3{-slon, clon, 0.0} : Vec3{0.0, 1.0, 0.0};
  const Vec3 north = cross(east, down);
  Mat3 t;
  t.m[0][0] = north.x;
  t.m[1][0] = north.y;
  t.m[2][0] = north.z;
  t.m[0][1] = east.x;
  t.m[1][1] = east.y;
  t.m[2][1] = 0.0;
  t.m[0][2] = down.x;
  t.m[1][2] = down.y;
  t.m[2][2] = down.z;
  return t;
}

Vec3 from_geodetic_msl(double lat, double lon, double alt_msl_ft) {
  double h = alt_msl_ft;
  Vec3 p = from_geodetic(lat, lon, h);
  for (int i = 0; i < 20; ++i) {
    const double err = altitude_msl(p) - alt_msl_ft;
    if (std::fabs(err) < 1e-9) break;
    h -= err;
    p = from_geodetic(lat, lon, h);
  }
  return p;
}

}  // namespace aerie::fdm::earth
