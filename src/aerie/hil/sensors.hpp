#pragma once
// Sensor synthesis: what an autopilot's sensors would read on a vehicle in a given state, in
// the units and groupings of MAVLink's HIL_SENSOR and HIL_GPS. Ideal by default (the vehicle's
// truth); optional seeded noise, constant bias and random-walk drift per sensor, deterministic
// for a seed and stream whatever thread runs it.
//
//  accelerometer  specific force in body axes (m/s^2): about (0, 0, -9.8) in level flight
//  gyroscope      body rates (rad/s)
//  magnetometer   the WMM field at the vehicle's position and date, in body axes (gauss)
//  barometer      absolute pressure (hPa) and temperature (degC) of the 1976 U.S. Standard
//                 Atmosphere at the vehicle's altitude above mean sea level, and the pressure
//                 altitude (m) of that pressure
//  pitot          differential pressure (hPa): the compressible impact pressure of the true
//                 airspeed (isentropic; 0.5 rho V^2 to within 1 % at the Rascal's speeds)
//  GPS            3D fix: position (degE7, mm MSL), NED velocity and ground speed (cm/s),
//                 course over ground (cdeg; 65535 below the speed a course means anything)

#include <array>
#include <cstdint>

#include "aerie/base/random.hpp"
#include "aerie/flight/vehicle.hpp"
#include "aerie/hil/magnetic_model.hpp"
#include "aerie/mavlink/messages.hpp"

namespace aerie::hil {

// HIL_SENSOR.fields_updated groups: PX4 takes a group only when all of its bits are set.
// (mavlink::hil_sensor_updated: accelerometer 0-2, gyroscope 3-5, magnetometer 6-8, barometer
// 9, 11, 12, differential pressure 10.)
inline constexpr std::uint32_t kAllSensorGroups =
    mavlink::hil_sensor_updated::kAccel | mavlink::hil_sensor_updated::kGyro |
    mavlink::hil_sensor_updated::kMag | mavlink::hil_sensor_updated::kBaro |
    mavlink::hil_sensor_updated::kDiffPressure;

// One sensor's errors, in that sensor's output unit: white noise (standard deviation), a
// constant bias, and a random-walk drift (standard deviation growth per square root second).
struct SensorError {
  double noise = 0.0;
  double bias = 0.0;
  double drift_per_sqrt_s = 0.0;
  bool any() const { return noise != 0.0 || bias != 0.0 || drift_per_sqrt_s != 0.0; }
};

struct SensorErrors {
  SensorError accel_mps2;
  SensorError gyro_rad_s;
  SensorError mag_gauss;
  SensorError baro_hpa;
  SensorError diff_pressure_hpa;
  SensorError gps_position_m;
  SensorError gps_velocity_mps;
};

struct GpsSettings {
  std::uint16_t eph = 100;  // HDOP 1.0
  std::uint16_t epv = 100;
  std::uint8_t satellites = 12;
  double min_course_speed_mps = 0.5;  // below it cog is 65535
};

// Synthesises the samples of one vehicle. Holds the drift state and the random stream, so one
// per vehicle; `seed` and `stream` (the player id) fix the noise.
class SensorSynth final {
 public:
  SensorSynth(double decimal_year, const SensorErrors& errors = {}, const GpsSettings& gps = {},
              std::uint64_t seed = 0, std::uint64_t stream = 0,
              const MagneticModel& model = MagneticModel::wmm2025());

  // The HIL_SENSOR of `state` at simulation time `time_us`; `groups` (hil_sensor_updated bits) says
  // which groups are fresh: only those are written (the others keep their last values) and flagged.
  mavlink::HilSensor sensor(const flight::VehicleState& state, std::uint64_t time_us,
                            std::uint32_t groups = kAllSensorGroups);
  mavlink::HilGps gps(const flight::VehicleState& state, std::uint64_t time_us);
  // The vehicle's true state (HIL_STATE_QUATERNION), for autopilots that ask for it: PX4 SITL
  // uses it as ground truth for logs, never for control. No errors added.
  static mavlink::HilStateQuaternion truth(const flight::VehicleState& state,
                                           std::uint64_t time_us);

  // The field (nT, NED) is evaluated once per this many metres moved: WMM varies by about
  // 1 nT per kilometre, far below a magnetometer's noise.
  static constexpr double kFieldRefresh_m = 100.0;

 private:
  double perturb(const SensorError& e, double& drift, double dt_s, double value);

  const MagneticModel* model_;
  double decimal_year_;
  SensorErrors errors_;
  GpsSettings gps_;
  Random random_;
  bool any_error_ = false;
  mavlink::HilSensor last_;
  // Random-walk states: accel xyz, gyro xyz, mag xyz, baro, diff, GPS position and velocity
  // north/east/down.
  std::array<double, 17> drift_{};
  double last_sensor_time_s_ = -1.0;
  double last_gps_time_s_ = -1.0;
  Vec3 field_ned_gauss_;
  Vec3 field_at_ned_m_;
  bool field_valid_ = false;
};

// Pressure altitude (m) of a static pressure (Pa) in the 1976 U.S. Standard Atmosphere, up to
// 20 km (the troposphere and the isothermal layer above it); geopotential metres.
double pressure_altitude_m(double static_pressure_pa);
// Impact (differential) pressure of a pitot tube at true airspeed V in air of pressure p and
// temperature T: p ((1 + (gamma - 1)/2 M^2)^(gamma/(gamma-1)) - 1), subsonic.
double impact_pressure_pa(double true_airspeed_mps, double static_pressure_pa,
                          double temperature_k);

}  // namespace aerie::hil
