#pragma once
// Test helpers: HIL_SENSOR and HIL_GPS as a simulator would send them for a simple state.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "aerie/mavlink/messages.hpp"

namespace aerie::autopilot::test {

inline constexpr double kG = 9.80665;
inline constexpr double kLat0 = 47.397742;
inline constexpr double kLon0 = 8.545594;

// Level or banked flight at `airspeed` with body rates; specific force as a coordinated turn.
inline mavlink::HilSensor sensor(std::uint64_t time_usec, double roll_rad = 0.0,
                                 double airspeed = 20.0, double p = 0.0, double q = 0.0,
                                 double r = 0.0, bool with_mag = true) {
  mavlink::HilSensor s;
  s.time_usec = time_usec;
  s.zacc = static_cast<float>(-kG / std::cos(roll_rad));
  s.xgyro = static_cast<float>(p);
  s.ygyro = static_cast<float>(q);
  s.zgyro = static_cast<float>(r);
  // A field pointing north and down, seen from a body banked by roll_rad about x.
  const double north = 0.21, down = 0.42;
  s.xmag = static_cast<float>(north);
  s.ymag = static_cast<float>(down * std::sin(roll_rad));
  s.zmag = static_cast<float>(down * std::cos(roll_rad));
  s.abs_pressure = 1013.25F;
  s.temperature = 15.0F;
  s.diff_pressure = static_cast<float>(0.5 * 1.2250 * airspeed * airspeed / 100.0);
  s.pressure_alt = 100.0F;
  s.fields_updated = 0x1FFF;
  if (!with_mag) s.fields_updated &= ~mavlink::hil_sensor_updated::kMag;
  return s;
}

inline mavlink::HilGps gps(std::uint64_t time_usec, double north_m = 0.0, double east_m = 0.0,
                           double alt_m = 500.0, double vn = 20.0, double ve = 0.0) {
  mavlink::HilGps g;
  g.time_usec = time_usec;
  g.lat = static_cast<std::int32_t>(std::lround((kLat0 + north_m / 111195.0) * 1e7));
  g.lon = static_cast<std::int32_t>(std::lround(
      (kLon0 + east_m / (111195.0 * std::cos(kLat0 * std::numbers::pi / 180.0))) * 1e7));
  g.alt = static_cast<std::int32_t>(std::lround(alt_m * 1e3));
  g.vn = static_cast<std::int16_t>(std::lround(vn * 100));
  g.ve = static_cast<std::int16_t>(std::lround(ve * 100));
  g.fix_type = 3;
  g.eph = 30;
  g.epv = 40;
  g.satellites_visible = 12;
  return g;
}

}  // namespace aerie::autopilot::test
