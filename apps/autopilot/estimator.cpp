#include "estimator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aerie::autopilot {
namespace {

constexpr double kGravity_m_s2 = 9.80665;
constexpr double kGasConstant_J_kgK = 287.053;
constexpr double kDegE7 = 1e-7;

Vec3 vec(float x, float y, float z) {
  return {x, y, z};
}

}  // namespace

double wrap_pi(double angle_rad) {
  return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

void Estimator::level_from(const Vec3& gravity_body, const Vec3& mag_body, double gain) {
  const double g = norm(gravity_body);
  if (g < 1.0) return;  // free fall or a broken accelerometer: keep the gyro's integral
  const double roll = std::atan2(gravity_body.y, gravity_body.z);
  const double pitch = std::asin(std::clamp(-gravity_body.x / g, -1.0, 1.0));
  estimate_.roll_rad = wrap_pi(estimate_.roll_rad + gain * wrap_pi(roll - estimate_.roll_rad));
  estimate_.pitch_rad += gain * (pitch - estimate_.pitch_rad);
  if (norm(mag_body) <= 0.0) return;
  // Tilt-compensated magnetic heading.
  const double cr = std::cos(estimate_.roll_rad), sr = std::sin(estimate_.roll_rad);
  const double cp = std::cos(estimate_.pitch_rad), sp = std::sin(estimate_.pitch_rad);
  const double mx = mag_body.x * cp + mag_body.y * sr * sp + mag_body.z * cr * sp;
  const double my = mag_body.y * cr - mag_body.z * sr;
  const double heading = wrap_pi(std::atan2(-my, mx) + options_.declination_rad);
  const double yaw_gain = attitude_valid_ ? gain * options_.heading_gain_per_s /
                                                std::max(options_.attitude_gain_per_s, 1e-9)
                                          : 1.0;
  estimate_.yaw_rad =
      wrap_pi(estimate_.yaw_rad + std::min(yaw_gain, 1.0) * wrap_pi(heading - estimate_.yaw_rad));
}

void Estimator::on_sensor(const mavlink::HilSensor& sensor) {
  namespace updated = mavlink::hil_sensor_updated;
  const Vec3 accel = vec(sensor.xacc, sensor.yacc, sensor.zacc);
  const Vec3 gyro = vec(sensor.xgyro, sensor.ygyro, sensor.zgyro);
  const Vec3 mag = vec(sensor.xmag, sensor.ymag, sensor.zmag);
  const bool finite = std::isfinite(norm(accel)) && std::isfinite(norm(gyro)) &&
                      std::isfinite(norm(mag)) && std::isfinite(sensor.abs_pressure) &&
                      std::isfinite(sensor.diff_pressure) && std::isfinite(sensor.pressure_alt) &&
                      std::isfinite(sensor.temperature);
  if (!finite) return;  // a corrupt reading is ignored whole
  double dt = 0.0;
  if (last_sensor_usec_ != 0 && sensor.time_usec > last_sensor_usec_) {
    dt = std::min(static_cast<double>(sensor.time_usec - last_sensor_usec_) * 1e-6, 0.1);
  }
  last_sensor_usec_ = sensor.time_usec;
  estimate_.time_s = static_cast<double>(sensor.time_usec) * 1e-6;
  if ((sensor.fields_updated & updated::kGyro) == updated::kGyro || dt > 0.0) {
    estimate_.rates_rad_s = gyro;
  }

  if (!attitude_valid_) {
    level_from(-accel, mag, 1.0);
    attitude_valid_ = (sensor.fields_updated & updated::kAccel) == updated::kAccel;
  } else if (dt > 0.0) {
    // Euler angle rates from body rates.
    const double p = gyro.x, q = gyro.y, r = gyro.z;
    const double cr = std::cos(estimate_.roll_rad), sr = std::sin(estimate_.roll_rad);
    const double cp = std::max(std::cos(estimate_.pitch_rad), 0.05);
    const double tp = std::sin(estimate_.pitch_rad) / cp;
    estimate_.roll_rad = wrap_pi(estimate_.roll_rad + (p + (q * sr + r * cr) * tp) * dt);
    estimate_.pitch_rad += (q * cr - r * sr) * dt;
    estimate_.yaw_rad = wrap_pi(estimate_.yaw_rad + (q * sr + r * cr) / cp * dt);
    // Gravity = kinematic acceleration - specific force; in steady flight the kinematic part
    // is the turn's centripetal term, omega x (u, 0, 0).
    const double u = estimate_.airspeed_m_s;
    const Vec3 centripetal{0.0, r * u, -q * u};
    const Vec3 gravity = centripetal - accel;
    // Trust the accelerometer less the further it is from 1 g.
    const double off_g = std::fabs(norm(gravity) - kGravity_m_s2);
    const double gain = options_.attitude_gain_per_s * dt * std::max(0.0, 1.0 - off_g / 3.0);
    if (gain > 0.0)
      level_from(gravity, (sensor.fields_updated & updated::kMag) ? mag : Vec3{}, gain);
  }

  if ((sensor.fields_updated & updated::kDiffPressure) != 0 && sensor.abs_pressure > 1.0F) {
    const double density =
        sensor.abs_pressure * 100.0 /
        (kGasConstant_J_kgK * (static_cast<double>(sensor.temperature) + 273.15));
    const double dynamic_pa = std::max(0.0, static_cast<double>(sensor.diff_pressure) * 100.0);
    estimate_.airspeed_m_s = density > 0.0 ? std::sqrt(2.0 * dynamic_pa / density) : 0.0;
  } else if ((sensor.fields_updated & updated::kDiffPressure) == 0) {
    estimate_.airspeed_m_s = estimate_.ground_speed_m_s;
  }

  if ((sensor.fields_updated & updated::kPressureAlt) != 0) {
    baro_altitude_m_ = sensor.pressure_alt;
    if (baro_offset_m_.has_value()) {
      if (dt > 0.0 && position_valid()) {
        *baro_offset_m_ += options_.altitude_gps_gain_per_s * dt *
                           (gps_altitude_m_ - (baro_altitude_m_ + *baro_offset_m_));
      }
      estimate_.altitude_amsl_m = baro_altitude_m_ + *baro_offset_m_;
    }
  }
  if (home_.has_value() && dt > 0.0) {
    // Dead reckoning from the last fix.
    estimate_.position_ned_m =
        fix_position_ned_m_ + estimate_.velocity_ned_m_s * (estimate_.time_s - fix_time_s_);
  }
}

void Estimator::on_gps(const mavlink::HilGps& gps) {
  if (gps.fix_type < 3) return;
  const double lat = gps.lat * kDegE7 * std::numbers::pi / 180.0;
  const double lon = gps.lon * kDegE7 * std::numbers::pi / 180.0;
  const double alt = gps.alt * 1e-3;
  if (!home_.has_value()) {
    home_ = geo::Geodetic{lat, lon, alt};
    frame_ = geo::LocalFrame(*home_);
    baro_offset_m_ = alt - baro_altitude_m_;
    estimate_.altitude_amsl_m = alt;
  }
  gps_altitude_m_ = alt;
  fix_position_ned_m_ = frame_.to_ned(geo::Geodetic{lat, lon, alt});
  fix_time_s_ = estimate_.time_s;
  estimate_.position_ned_m = fix_position_ned_m_;
  estimate_.velocity_ned_m_s = {gps.vn * 0.01, gps.ve * 0.01, gps.vd * 0.01};
  estimate_.ground_speed_m_s =
      std::hypot(estimate_.velocity_ned_m_s.x, estimate_.velocity_ned_m_s.y);
  if (estimate_.ground_speed_m_s > 1.0) {
    estimate_.course_rad = std::atan2(estimate_.velocity_ned_m_s.y, estimate_.velocity_ned_m_s.x);
  } else {
    estimate_.course_rad = estimate_.yaw_rad;
  }
  last_fix_s_ = estimate_.time_s;
}

bool Estimator::position_valid() const {
  return home_.has_value() && last_fix_s_ >= 0.0 && estimate_.time_s - last_fix_s_ < 2.0;
}

Vec3 Estimator::to_ned(double lat_deg, double lon_deg, double alt_amsl_m) const {
  return frame_.to_ned(geo::Geodetic{lat_deg * std::numbers::pi / 180.0,
                                     lon_deg * std::numbers::pi / 180.0, alt_amsl_m});
}

GeoPoint Estimator::to_geo(const Vec3& ned_m) const {
  const geo::Geodetic g = frame_.to_geodetic(ned_m);
  return {g.lat_rad * 180.0 / std::numbers::pi, g.lon_rad * 180.0 / std::numbers::pi, g.alt_m};
}

}  // namespace aerie::autopilot
