// Hardware in the loop on the time-critical thread: ns to build one HIL_SENSOR (or HIL_GPS)
// from a vehicle state and encode it as a MAVLink 2 frame into a link's outbox, as PixhawkAP
// does at every flight-model step (the thesis: about 11 ms and 7 ms over a Win32 serial port).
// Also the WMM-2025 field alone (PixhawkAP re-evaluates it once per 100 m moved).
// Run: build/bin/bench_hil
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "aerie/base/units.hpp"
#include "aerie/hil/magnetic_model.hpp"
#include "aerie/hil/sensors.hpp"
#include "aerie/mavlink/codec.hpp"

namespace {

aerie::flight::VehicleState cruise() {
  aerie::flight::VehicleState s;
  s.position = {aerie::units::deg_to_rad(39.0084648), aerie::units::deg_to_rad(-104.8887177),
                4267.0};
  s.altitude_msl_m = 4267.0;
  s.velocity_ned_mps = {20.0, 11.0, -0.3};
  s.phi_rad = 0.2;
  s.theta_rad = 0.05;
  s.psi_rad = 0.5;
  s.body_rates_rad_s = {0.01, 0.02, 0.1};
  s.specific_force_body_mps2 = {0.3, 0.1, -9.9};
  s.true_airspeed_mps = 23.15;
  return s;
}

// The outbox a frame appends to (the pump empties it off the time-critical thread).
struct Outbox {
  aerie::mavlink::Encoder encoder{255, 190};
  std::vector<std::uint8_t> bytes;
  template <class M>
  void queue(const M& m) {
    const auto frame = encoder.encode(m);
    bytes.insert(bytes.end(), frame.begin(), frame.end());
    if (bytes.size() > 1 << 16) bytes.clear();
  }
};

void BM_HilSensorBuildAndEncode(benchmark::State& state) {
  aerie::hil::SensorSynth synth(2026.5);
  aerie::flight::VehicleState s = cruise();
  Outbox out;
  std::uint64_t t = 0;
  for (auto _ : state) {
    s.time_s += 0.004;
    s.position_ned_m.x += 0.08;  // 20 m/s: the field is re-evaluated every 100 m
    out.queue(synth.sensor(s, t += 4000));
  }
  benchmark::DoNotOptimize(out.bytes.data());
}
BENCHMARK(BM_HilSensorBuildAndEncode);

void BM_HilGpsBuildAndEncode(benchmark::State& state) {
  aerie::hil::SensorSynth synth(2026.5);
  const aerie::flight::VehicleState s = cruise();
  Outbox out;
  std::uint64_t t = 0;
  for (auto _ : state) out.queue(synth.gps(s, t += 100000));
  benchmark::DoNotOptimize(out.bytes.data());
}
BENCHMARK(BM_HilGpsBuildAndEncode);

void BM_HilSensorWithNoise(benchmark::State& state) {
  aerie::hil::SensorErrors e;
  e.accel_mps2 = {0.05, 0.01, 0.001};
  e.gyro_rad_s = {0.005, 0.001, 0.0001};
  e.mag_gauss = {0.002, 0.0, 0.0};
  e.baro_hpa = {0.01, 0.0, 0.0};
  e.diff_pressure_hpa = {0.005, 0.0, 0.0};
  aerie::hil::SensorSynth synth(2026.5, e, {}, 1, 1);
  aerie::flight::VehicleState s = cruise();
  Outbox out;
  std::uint64_t t = 0;
  for (auto _ : state) {
    s.time_s += 0.004;
    out.queue(synth.sensor(s, t += 4000));
  }
  benchmark::DoNotOptimize(out.bytes.data());
}
BENCHMARK(BM_HilSensorWithNoise);

void BM_Wmm2025Field(benchmark::State& state) {
  const aerie::hil::MagneticModel& wmm = aerie::hil::MagneticModel::wmm2025();
  aerie::geo::Geodetic g = cruise().position;
  for (auto _ : state) {
    g.lon_rad += 1e-7;
    benchmark::DoNotOptimize(wmm.field(g, 2026.5));
  }
}
BENCHMARK(BM_Wmm2025Field);

}  // namespace

BENCHMARK_MAIN();
