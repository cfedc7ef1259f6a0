#pragma once
// WGS84 geodesy: geodetic <-> ECEF, the local NED frame, and NED offsets from a reference
// point. SI units and radians throughout.

#include "aerie/base/vec3.hpp"

namespace aerie::geo {

inline constexpr double kWgs84SemiMajor_m = 6378137.0;
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;
inline constexpr double kWgs84SemiMinor_m = kWgs84SemiMajor_m * (1.0 - kWgs84Flattening);
inline constexpr double kWgs84Ecc2 = kWgs84Flattening * (2.0 - kWgs84Flattening);
inline constexpr double kEarthRotationRate_rad_s = 7.292115e-5;

struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double alt_m = 0.0;  // height above the WGS84 ellipsoid
};

Vec3 geodetic_to_ecef(const Geodetic& g);
// Exact closed-form inverse (Vermeille 2004): valid everywhere but at the Earth's centre.
Geodetic ecef_to_geodetic(const Vec3& ecef_m);

// Rotation matrix T with v_ned = T * v_ecef at the given geodetic latitude and longitude.
Mat3 ecef_to_ned_matrix(double lat_rad, double lon_rad);

// A local tangent plane anchored at a reference point: NED offsets (metres) <-> geodetic.
// Exact through ECEF, so it stays correct over the tens of kilometres a swarm spans.
class LocalFrame {
 public:
  LocalFrame() = default;
  explicit LocalFrame(const Geodetic& origin);

  const Geodetic& origin() const { return origin_; }
  Vec3 to_ned(const Geodetic& g) const;
  Geodetic to_geodetic(const Vec3& ned_m) const;
  // Rotates a vector given in the local NED frame of origin into ECEF.
  Vec3 ned_to_ecef_vector(const Vec3& v_ned) const { return ecef_to_ned_.transposed() * v_ned; }

 private:
  Geodetic origin_{};
  Vec3 origin_ecef_{};
  Mat3 ecef_to_ned_ = Mat3::identity();
};

}  // namespace aerie::geo
