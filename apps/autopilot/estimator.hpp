#pragma once
// The stand-in autopilot's state estimate, from what a real autopilot gets in HIL and nothing
// else: HIL_SENSOR (accelerometer, gyroscope, magnetometer, barometer, differential pressure)
// and HIL_GPS. No ground truth.
//
// - Attitude: a complementary filter on Euler angles. The gyroscope is integrated; roll and
//   pitch are pulled toward the gravity direction the accelerometer gives once the centripetal
//   acceleration of flight (body rates x airspeed along the body x axis) is taken out, so a
//   steady turn does not read as wings level; yaw toward the tilt-compensated magnetic heading
//   plus a declination option (the stand-in carries no field model).
// - Position and velocity: GPS fixes in a local NED frame anchored at the first 3D fix (home),
//   dead-reckoned with the GPS velocity between fixes; altitude from the barometer's pressure
//   altitude, offset to GPS altitude at home and pulled slowly toward GPS; airspeed from the
//   differential pressure and the air density of the static pressure and temperature.

#include <cstdint>
#include <optional>

#include "aerie/base/geodesy.hpp"
#include "aerie/base/vec3.hpp"
#include "aerie/mavlink/messages.hpp"

namespace aerie::autopilot {

struct EstimatorOptions {
  double attitude_gain_per_s = 0.5;  // accelerometer pull on roll and pitch
  double heading_gain_per_s = 0.3;   // magnetometer pull on yaw
  double declination_rad = 0.0;      // true heading = magnetic + declination
  double altitude_gps_gain_per_s = 0.05;
};

struct GeoPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_amsl_m = 0.0;
};

struct Estimate {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;          // true heading, [-pi, pi]
  Vec3 rates_rad_s;              // body p, q, r
  Vec3 position_ned_m;           // from home
  Vec3 velocity_ned_m_s;         // GPS
  double altitude_amsl_m = 0.0;  // barometric, referenced to GPS
  double airspeed_m_s = 0.0;     // indicated from differential pressure, else ground speed
  double ground_speed_m_s = 0.0;
  double course_rad = 0.0;  // of the ground velocity
  double time_s = 0.0;      // of the last HIL_SENSOR
};

class Estimator {
 public:
  explicit Estimator(EstimatorOptions options = {}) : options_(options) {}

  // Each HIL_SENSOR: integrates from the previous one (its time_usec gives dt).
  void on_sensor(const mavlink::HilSensor& sensor);
  // Each HIL_GPS; a fix of type 3 or better anchors home the first time.
  void on_gps(const mavlink::HilGps& gps);

  // Attitude initialised from a first accelerometer and magnetometer reading.
  bool attitude_valid() const { return attitude_valid_; }
  // Home is set and a 3D fix came in the last 2 s of sensor time.
  bool position_valid() const;
  const Estimate& estimate() const { return estimate_; }
  // Home: the first 3D fix (geodetic, altitude above the ellipsoid taken as AMSL).
  const std::optional<geo::Geodetic>& home() const { return home_; }
  // Local NED offset of a point given in degrees and metres AMSL; needs home.
  Vec3 to_ned(double lat_deg, double lon_deg, double alt_amsl_m) const;
  // The point at a local NED offset; needs home.
  GeoPoint to_geo(const Vec3& ned_m) const;

 private:
  void level_from(const Vec3& gravity_body, const Vec3& mag_body, double gain);

  EstimatorOptions options_;
  Estimate estimate_;
  bool attitude_valid_ = false;
  std::uint64_t last_sensor_usec_ = 0;
  std::optional<geo::Geodetic> home_;
  geo::LocalFrame frame_;
  double last_fix_s_ = -1.0;
  Vec3 fix_position_ned_m_;
  double fix_time_s_ = 0.0;
  std::optional<double> baro_offset_m_;
  double baro_altitude_m_ = 0.0;
  double gps_altitude_m_ = 0.0;
};

// Wraps an angle into [-pi, pi].
double wrap_pi(double angle_rad);

}  // namespace aerie::autopilot
