#include "aerie/hil/sensors.hpp"

#include <cmath>
#include <limits>

#include "aerie/base/units.hpp"
#include "aerie/fdm/atmosphere.hpp"
#include "aerie/fdm/jsbsim_units.hpp"

namespace aerie::hil {

namespace {

// 1976 U.S. Standard Atmosphere, SI (the same constants fdm's atmosphere uses).
constexpr double kGasConstant = 8.31432;                               // J/(mol K)
constexpr double kMolarMassAir = 0.0289644;                            // kg/mol
constexpr double kSpecificGasConstant = kGasConstant / kMolarMassAir;  // J/(kg K)
constexpr double kGamma = 1.4;
constexpr double kSeaLevelPressure_pa = 101325.0;
constexpr double kSeaLevelTemperature_k = 288.15;
constexpr double kTroposphereLapse_k_m = 0.0065;
constexpr double kTropopause_m = 11000.0;
constexpr double kTropopauseTemperature_k = 216.65;

const fdm::StandardAtmosphere& atmosphere() {
  static const fdm::StandardAtmosphere atm;
  return atm;
}

constexpr double kPsfToPa =
    units::kPoundForceToNewton / (units::kFootToMeter * units::kFootToMeter);
constexpr double kHpaPerPa = 0.01;
constexpr double kGaussPerNt = 1e-5;

template <typename T>
T clamp_to(double v) {
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (!(v == v)) return T{0};
  return static_cast<T>(std::lround(std::fmin(hi, std::fmax(lo, v))));
}

}  // namespace

double pressure_altitude_m(double static_pressure_pa) {
  constexpr double g = units::kStandardGravity_mps2;
  constexpr double exponent = kSpecificGasConstant * kTroposphereLapse_k_m / g;
  const double p = std::fmax(static_pressure_pa, 1.0);
  const double tropo = kSeaLevelTemperature_k / kTroposphereLapse_k_m *
                       (1.0 - std::pow(p / kSeaLevelPressure_pa, exponent));
  if (tropo <= kTropopause_m) return tropo;
  // Above the tropopause the layer is isothermal: pressure falls exponentially.
  const double p11 = kSeaLevelPressure_pa *
                     std::pow(kTropopauseTemperature_k / kSeaLevelTemperature_k, 1.0 / exponent);
  return kTropopause_m - kSpecificGasConstant * kTropopauseTemperature_k / g * std::log(p / p11);
}

double impact_pressure_pa(double true_airspeed_mps, double static_pressure_pa,
                          double temperature_k) {
  const double a2 = kGamma * kSpecificGasConstant * temperature_k;
  const double mach2 = true_airspeed_mps * true_airspeed_mps / a2;
  return static_pressure_pa *
         (std::pow(1.0 + 0.5 * (kGamma - 1.0) * mach2, kGamma / (kGamma - 1.0)) - 1.0);
}

SensorSynth::SensorSynth(double decimal_year, const SensorErrors& errors, const GpsSettings& gps,
                         std::uint64_t seed, std::uint64_t stream, const MagneticModel& model)
    : model_(&model),
      decimal_year_(decimal_year),
      errors_(errors),
      gps_(gps),
      random_(seed, stream),
      any_error_(errors.accel_mps2.any() || errors.gyro_rad_s.any() || errors.mag_gauss.any() ||
                 errors.baro_hpa.any() || errors.diff_pressure_hpa.any() ||
                 errors.gps_position_m.any() || errors.gps_velocity_mps.any()) {}

double SensorSynth::perturb(const SensorError& e, double& drift, double dt_s, double value) {
  if (e.drift_per_sqrt_s != 0.0 && dt_s > 0.0)
    drift += e.drift_per_sqrt_s * std::sqrt(dt_s) * random_.normal();
  const double noise = e.noise != 0.0 ? e.noise * random_.normal() : 0.0;
  return value + e.bias + drift + noise;
}

mavlink::HilSensor SensorSynth::sensor(const flight::VehicleState& state, std::uint64_t time_us,
                                       std::uint32_t groups) {
  mavlink::HilSensor& s = last_;
  s.time_usec = time_us;
  s.fields_updated = groups;
  const double now_s = static_cast<double>(time_us) * 1e-6;
  const double dt_s = last_sensor_time_s_ < 0.0 ? 0.0 : now_s - last_sensor_time_s_;
  last_sensor_time_s_ = now_s;
  const auto err = [&](const SensorError& e, int slot, double v) {
    return static_cast<float>(any_error_ ? perturb(e, drift_[slot], dt_s, v) : v);
  };

  if ((groups & mavlink::hil_sensor_updated::kAccel) != 0U) {
    const Vec3& f = state.specific_force_body_mps2;
    s.xacc = err(errors_.accel_mps2, 0, f.x);
    s.yacc = err(errors_.accel_mps2, 1, f.y);
    s.zacc = err(errors_.accel_mps2, 2, f.z);
  }
  if ((groups & mavlink::hil_sensor_updated::kGyro) != 0U) {
    const Vec3& w = state.body_rates_rad_s;
    s.xgyro = err(errors_.gyro_rad_s, 3, w.x);
    s.ygyro = err(errors_.gyro_rad_s, 4, w.y);
    s.zgyro = err(errors_.gyro_rad_s, 5, w.z);
  }
  if ((groups & mavlink::hil_sensor_updated::kMag) != 0U) {
    if (!field_valid_ || norm(state.position_ned_m - field_at_ned_m_) > kFieldRefresh_m) {
      field_ned_gauss_ = model_->field(state.position, decimal_year_).ned_nT * kGaussPerNt;
      field_at_ned_m_ = state.position_ned_m;
      field_valid_ = true;
    }
    const Vec3 b = Quat::from_euler(state.phi_rad, state.theta_rad, state.psi_rad).to_matrix() *
                   field_ned_gauss_;
    s.xmag = err(errors_.mag_gauss, 6, b.x);
    s.ymag = err(errors_.mag_gauss, 7, b.y);
    s.zmag = err(errors_.mag_gauss, 8, b.z);
  }
  if ((groups &
       (mavlink::hil_sensor_updated::kBaro | mavlink::hil_sensor_updated::kDiffPressure)) != 0U) {
    const fdm::AtmosphereSample air = atmosphere().at(units::m_to_ft(state.altitude_msl_m));
    const double p_pa = air.pressure_psf * kPsfToPa;
    const double t_k = air.temperature_R / fdm::jsbsim::kKelvinToRankine;
    if ((groups & mavlink::hil_sensor_updated::kBaro) != 0U) {
      const double p_hpa = err(errors_.baro_hpa, 9, p_pa * kHpaPerPa);
      s.abs_pressure = static_cast<float>(p_hpa);
      s.pressure_alt = static_cast<float>(pressure_altitude_m(p_hpa / kHpaPerPa));
      s.temperature = static_cast<float>(t_k - 273.15);
    }
    if ((groups & mavlink::hil_sensor_updated::kDiffPressure) != 0U)
      s.diff_pressure = err(errors_.diff_pressure_hpa, 10,
                            impact_pressure_pa(state.true_airspeed_mps, p_pa, t_k) * kHpaPerPa);
  }
  return s;
}

mavlink::HilGps SensorSynth::gps(const flight::VehicleState& state, std::uint64_t time_us) {
  mavlink::HilGps g;
  g.time_usec = time_us;
  g.fix_type = 3;
  g.eph = gps_.eph;
  g.epv = gps_.epv;
  g.satellites_visible = gps_.satellites;
  const double now_s = static_cast<double>(time_us) * 1e-6;
  const double dt_s = last_gps_time_s_ < 0.0 ? 0.0 : now_s - last_gps_time_s_;
  last_gps_time_s_ = now_s;

  double lat = state.position.lat_rad;
  double lon = state.position.lon_rad;
  double alt = state.altitude_msl_m;
  Vec3 v = state.velocity_ned_mps;
  if (any_error_) {
    // Position errors in metres north/east/down, turned into angles on the local radii.
    const double n = perturb(errors_.gps_position_m, drift_[11], dt_s, 0.0);
    const double e = perturb(errors_.gps_position_m, drift_[12], dt_s, 0.0);
    const double d = perturb(errors_.gps_position_m, drift_[13], dt_s, 0.0);
    const double r = geo::kWgs84SemiMajor_m + state.position.alt_m;
    lat += n / r;
    lon += e / (r * std::fmax(std::cos(lat), 1e-6));
    alt -= d;
    v.x = perturb(errors_.gps_velocity_mps, drift_[14], dt_s, v.x);
    v.y = perturb(errors_.gps_velocity_mps, drift_[15], dt_s, v.y);
    v.z = perturb(errors_.gps_velocity_mps, drift_[16], dt_s, v.z);
  }
  g.lat = clamp_to<std::int32_t>(units::rad_to_deg(lat) * 1e7);
  g.lon = clamp_to<std::int32_t>(units::rad_to_deg(lon) * 1e7);
  g.alt = clamp_to<std::int32_t>(alt * 1000.0);
  g.vn = clamp_to<std::int16_t>(v.x * 100.0);
  g.ve = clamp_to<std::int16_t>(v.y * 100.0);
  g.vd = clamp_to<std::int16_t>(v.z * 100.0);
  const double ground_speed = std::hypot(v.x, v.y);
  g.vel = clamp_to<std::uint16_t>(ground_speed * 100.0);
  if (ground_speed < gps_.min_course_speed_mps) {
    g.cog = 65535;
  } else {
    double course_deg = units::rad_to_deg(std::atan2(v.y, v.x));
    if (course_deg < 0.0) course_deg += 360.0;
    g.cog = static_cast<std::uint16_t>(std::lround(course_deg * 100.0) % 36000);
  }
  return g;
}

mavlink::HilStateQuaternion SensorSynth::truth(const flight::VehicleState& state,
                                               std::uint64_t time_us) {
  mavlink::HilStateQuaternion m;
  m.time_usec = time_us;
  // The aerospace quaternion of (phi, theta, psi): PX4's body-to-NED attitude.
  const Quat q = Quat::from_euler(state.phi_rad, state.theta_rad, state.psi_rad);
  m.attitude_quaternion = {static_cast<float>(q.w), static_cast<float>(q.x),
                           static_cast<float>(q.y), static_cast<float>(q.z)};
  m.rollspeed = static_cast<float>(state.body_rates_rad_s.x);
  m.pitchspeed = static_cast<float>(state.body_rates_rad_s.y);
  m.yawspeed = static_cast<float>(state.body_rates_rad_s.z);
  m.lat = clamp_to<std::int32_t>(units::rad_to_deg(state.position.lat_rad) * 1e7);
  m.lon = clamp_to<std::int32_t>(units::rad_to_deg(state.position.lon_rad) * 1e7);
  m.alt = clamp_to<std::int32_t>(state.altitude_msl_m * 1000.0);
  m.vx = clamp_to<std::int16_t>(state.velocity_ned_mps.x * 100.0);
  m.vy = clamp_to<std::int16_t>(state.velocity_ned_mps.y * 100.0);
  m.vz = clamp_to<std::int16_t>(state.velocity_ned_mps.z * 100.0);
  m.ind_airspeed = clamp_to<std::uint16_t>(state.equivalent_airspeed_mps * 100.0);
  m.true_airspeed = clamp_to<std::uint16_t>(state.true_airspeed_mps * 100.0);
  constexpr double kMilliG = 1000.0 / units::kStandardGravity_mps2;
  m.xacc = clamp_to<std::int16_t>(state.specific_force_body_mps2.x * kMilliG);
  m.yacc = clamp_to<std::int16_t>(state.specific_force_body_mps2.y * kMilliG);
  m.zacc = clamp_to<std::int16_t>(state.specific_force_body_mps2.z * kMilliG);
  return m;
}

}  // namespace aerie::hil
