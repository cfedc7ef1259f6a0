#pragma once
// Unit conversion factors to SI. aerie keeps SI inside; names carry the unit where the type
// does not (altitude_m, airspeed_mps).

#include <numbers>

namespace aerie::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

inline constexpr double kFootToMeter = 0.3048;
inline constexpr double kInchToMeter = 0.0254;
inline constexpr double kNauticalMileToMeter = 1852.0;
inline constexpr double kKilometerToMeter = 1000.0;
inline constexpr double kStatuteMileToMeter = 1609.344;

inline constexpr double kKnotToMps = kNauticalMileToMeter / 3600.0;
inline constexpr double kFpsToMps = kFootToMeter;

inline constexpr double kMinuteToSecond = 60.0;
inline constexpr double kHourToSecond = 3600.0;

inline constexpr double kPoundToKilogram = 0.45359237;
inline constexpr double kSlugToKilogram = 14.593902937206364;
inline constexpr double kPoundForceToNewton = 4.4482216152605;

// Standard gravity (the kilogram-force, and the g of load factors).
inline constexpr double kStandardGravity_mps2 = 9.80665;

inline constexpr double deg_to_rad(double deg) {
  return deg * kDegToRad;
}
inline constexpr double rad_to_deg(double rad) {
  return rad * kRadToDeg;
}
inline constexpr double ft_to_m(double ft) {
  return ft * kFootToMeter;
}
inline constexpr double m_to_ft(double m) {
  return m / kFootToMeter;
}
inline constexpr double kt_to_mps(double kt) {
  return kt * kKnotToMps;
}
inline constexpr double mps_to_kt(double mps) {
  return mps / kKnotToMps;
}

}  // namespace aerie::units
