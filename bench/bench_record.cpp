// What recording costs the recorder's thread per frame at 1,000 players: encoding the frame
// message, the CRC-32 of its bytes, and a whole frame through McapWriter (zstd level 1 and
// 3, a chunk a second, so a fiftieth of a chunk's compression per frame).
//
//   build/bin/bench_record
//
// Players move like a swarm (smooth, different values each), so compression sees realistic
// mantissas rather than repeated bytes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "aerie/record/frame_message.hpp"
#include "aerie/record/mcap.hpp"

namespace {

using namespace aerie;

record::FrameMessage swarm(int players, int frame) {
  record::FrameMessage m;
  m.frame = static_cast<std::uint64_t>(frame);
  m.time_s = frame * 0.02;
  m.players.resize(static_cast<std::size_t>(players));
  for (int i = 0; i < players; ++i) {
    record::PlayerFrame& p = m.players[static_cast<std::size_t>(i)];
    const double a = 0.001 * i + 0.0004 * frame;
    p.id = static_cast<std::uint32_t>(100 + i);
    p.flags = 3;
    p.mode = record::Mode::Waypoint;
    p.waypoint_valid = p.vectors_valid = true;
    p.neighbours = 40 + i % 7;
    p.pos_ned_m = {3000 * std::cos(a) + i, 3000 * std::sin(a) - i, -4200.0 - i % 90};
    p.lat_rad = 0.68 + p.pos_ned_m.x / 6.4e6;
    p.lon_rad = -1.83 + p.pos_ned_m.y / 5.0e6;
    p.alt_m = -p.pos_ned_m.z;
    p.vel_ned_mps = {-23 * std::sin(a), 23 * std::cos(a), 0.01 * std::sin(i)};
    p.roll_rad = 0.1 * std::sin(a * 3);
    p.pitch_rad = 0.02 * std::cos(a);
    p.yaw_rad = a;
    p.airspeed_mps = 23.1 + 0.01 * std::sin(a);
    p.waypoint_ned_m = p.pos_ned_m + p.vel_ned_mps * 10.0;
    p.separation_m = {std::sin(i), std::cos(i), 0.1};
    p.alignment_mps = p.vel_ned_mps;
    p.cohesion_m = {100 * std::cos(a), -50 * std::sin(a), 3};
    p.result_m = p.waypoint_ned_m - p.pos_ned_m;
  }
  return m;
}

class NullSink final : public record::ByteSink {
 public:
  void write(std::span<const std::uint8_t> b) override { bytes += b.size(); }
  std::size_t bytes = 0;
};

void BM_EncodeFrame(benchmark::State& state) {
  const auto m = swarm(static_cast<int>(state.range(0)), 1);
  std::vector<std::uint8_t> out;
  for (auto _ : state) {
    record::encode_frame(m, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
}
BENCHMARK(BM_EncodeFrame)->Arg(1000);

void BM_Crc32(benchmark::State& state) {
  std::vector<std::uint8_t> out;
  record::encode_frame(swarm(1000, 1), out);
  std::uint32_t crc = 0;
  for (auto _ : state) {
    crc = record::crc32_update(crc, out);
    benchmark::DoNotOptimize(crc);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * out.size()));
}
BENCHMARK(BM_Crc32);

// One frame through the writer, chunks of 50 frames: the recorder's work per frame.
void BM_RecordFrame(benchmark::State& state) {
  std::vector<record::FrameMessage> frames;
  frames.reserve(50);
  for (int k = 0; k < 50; ++k) frames.push_back(swarm(1000, k));
  NullSink sink;
  record::McapWriter::Options opt;
  opt.zstd_level = static_cast<int>(state.range(0));
  record::McapWriter w(sink, opt);
  const auto ch = w.add_channel(w.add_schema("s", "ros2msg", "x"), "/aerie/frame", "cdr");
  std::vector<std::uint8_t> out;
  std::size_t k = 0;
  for (auto _ : state) {
    record::encode_frame(frames[k % 50], out);
    w.write_message(ch, k, k, out);
    if (++k % 50 == 0) w.end_chunk();
  }
  state.counters["ratio"] = static_cast<double>(k * out.size()) / static_cast<double>(sink.bytes);
}
BENCHMARK(BM_RecordFrame)->Arg(1)->Arg(3)->Iterations(1000);

}  // namespace

BENCHMARK_MAIN();
