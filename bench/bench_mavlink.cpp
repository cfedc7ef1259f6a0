// What the MAVLink codec costs: building and encoding one HIL_SENSOR and one HIL_GPS frame
// (the thesis measured 11 ms and 7 ms for these on its time-critical thread), and parsing a
// stream of them (MB/s and frames/s, fed in 4 KiB reads as a TCP or serial link gives them).
// Run: build/bin/bench_mavlink
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <vector>

#include "aerie/mavlink/codec.hpp"

namespace {

using namespace aerie::mavlink;

HilSensor sensor_at(std::uint64_t step) {
  HilSensor m;
  m.time_usec = step * 4000;
  m.xacc = 0.12F;
  m.yacc = -0.03F;
  m.zacc = -9.79F;
  m.xgyro = 0.001F * static_cast<float>(step % 7);
  m.ygyro = -0.002F;
  m.zgyro = 0.01F;
  m.xmag = 0.21F;
  m.ymag = 0.02F;
  m.zmag = 0.42F;
  m.abs_pressure = 1001.3F;
  m.diff_pressure = 2.1F;
  m.pressure_alt = 105.0F;
  m.temperature = 14.3F;
  m.fields_updated = 0x1FFF;
  return m;
}

HilGps gps_at(std::uint64_t step) {
  HilGps m;
  m.time_usec = step * 100000;
  m.lat = 473977420 + static_cast<std::int32_t>(step % 100);
  m.lon = 85455940;
  m.alt = 488000;
  m.eph = 30;
  m.epv = 40;
  m.vel = 1800;
  m.vn = 1500;
  m.ve = 990;
  m.vd = -10;
  m.cog = 3340;
  m.fix_type = 3;
  m.satellites_visible = 12;
  return m;
}

// Builds the message from a step number and encodes it, as a sender does each step.
template <auto kMake>
void BM_Encode(benchmark::State& state) {
  Encoder encoder(255, 1);
  std::uint64_t step = 0;
  for (auto _ : state) {
    const auto frame = encoder.encode(kMake(step++));
    benchmark::DoNotOptimize(frame.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Encode<sensor_at>)->Name("BM_EncodeHilSensor");
BENCHMARK(BM_Encode<gps_at>)->Name("BM_EncodeHilGps");

// A stream of 25 HIL_SENSOR per HIL_GPS (250 Hz and 10 Hz), parsed and decoded.
void BM_ParseAndDecode(benchmark::State& state) {
  Encoder encoder(1, 1);
  std::vector<std::uint8_t> stream;
  for (std::uint64_t i = 0; i < 2500; ++i) {
    const auto frame = encoder.encode(sensor_at(i));
    stream.insert(stream.end(), frame.begin(), frame.end());
    if (i % 25 == 0) {
      const auto gps = encoder.encode(gps_at(i));
      stream.insert(stream.end(), gps.begin(), gps.end());
    }
  }
  std::uint64_t frames = 0;
  for (auto _ : state) {
    Parser parser;
    for (std::size_t i = 0; i < stream.size(); i += 4096) {
      parser.feed(std::span(stream).subspan(i, std::min<std::size_t>(4096, stream.size() - i)),
                  [&frames](const Frame& frame) {
                    HilSensor sensor;
                    if (decode(frame, sensor)) benchmark::DoNotOptimize(sensor.time_usec);
                    ++frames;
                  });
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ParseAndDecode);

}  // namespace

BENCHMARK_MAIN();
