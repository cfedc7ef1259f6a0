#include "aerie/base/geodesy.hpp"

#include <cmath>

namespace aerie::geo {

Vec3 geodetic_to_ecef(const Geodetic& g) {
  const double sin_lat = std::sin(g.lat_rad);
  const double cos_lat = std::cos(g.lat_rad);
  const double n = kWgs84SemiMajor_m / std::sqrt(1.0 - kWgs84Ecc2 * sin_lat * sin_lat);
  return {(n + g.alt_m) * cos_lat * std::cos(g.lon_rad),
          (n + g.alt_m) * cos_lat * std::sin(g.lon_rad),
          (n * (1.0 - kWgs84Ecc2) + g.alt_m) * sin_lat};
}

Geodetic ecef_to_geodetic(const Vec3& r) {
  constexpr double a = kWgs84SemiMajor_m;
  constexpr double e2 = kWgs84Ecc2;
  const double a2 = a * a;
  const double e4 = e2 * e2;
  const double p = (r.x * r.x + r.y * r.y) / a2;
  const double q = (1.0 - e2) / a2 * r.z * r.z;
  const double rr = (p + q - e4) / 6.0;
  const double s = e4 * p * q / (4.0 * rr * rr * rr);
  const double t = std::cbrt(1.0 + s + std::sqrt(s * (2.0 + s)));
  const double u = rr * (1.0 + t + 1.0 / t);
  const double v = std::sqrt(u * u + e4 * q);
  const double w = e2 * (u + v - q) / (2.0 * v);
  const double k = std::sqrt(u + v + w * w) - w;
  const double d = k * std::sqrt(r.x * r.x + r.y * r.y) / (k + e2);
  Geodetic g;
  g.lon_rad = std::atan2(r.y, r.x);
  g.lat_rad = 2.0 * std::atan2(r.z, d + std::sqrt(d * d + r.z * r.z));
  g.alt_m = (k + e2 - 1.0) / k * std::sqrt(d * d + r.z * r.z);
  return g;
}

Mat3 ecef_to_ned_matrix(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Mat3 t;
  t.m[0][0] = -sl * co;
  t.m[0][1] = -sl * so;
  t.m[0][2] = cl;
  t.m[1][0] = -so;
  t.m[1][1] = co;
  t.m[1][2] = 0.0;
  t.m[2][0] = -cl * co;
  t.m[2][1] = -cl * so;
  t.m[2][2] = -sl;
  return t;
}

LocalFrame::LocalFrame(const Geodetic& origin)
    : origin_(origin),
      origin_ecef_(geodetic_to_ecef(origin)),
      ecef_to_ned_(ecef_to_ned_matrix(origin.lat_rad, origin.lon_rad)) {}

Vec3 LocalFrame::to_ned(const Geodetic& g) const {
  return ecef_to_ned_ * (geodetic_to_ecef(g) - origin_ecef_);
}

Geodetic LocalFrame::to_geodetic(const Vec3& ned_m) const {
  return ecef_to_geodetic(origin_ecef_ + ecef_to_ned_.transposed() * ned_m);
}

}  // namespace aerie::geo
