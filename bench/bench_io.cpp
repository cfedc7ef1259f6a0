// What a transport costs the thread that sends: one frame's worth of HIL_SENSOR-sized packets
// (64 sends of 77 bytes, one per UAV) into a udpout to a udpin over loopback, timed on the
// sending thread alone; between frames the I/O thread writes them out. per_send is the time
// of one send(); dropped counts sends the queue refused. Run: build/bin/bench_io
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "aerie/io/io_service.hpp"

namespace {

using aerie::io::IoService;
using aerie::io::LinkState;

// Waits up to 10 s for `pred`, sleeping between looks as a frame thread sleeps between frames.
template <class Pred>
bool wait_until(Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return true;
}

void BM_UdpSend(benchmark::State& state) {
  IoService io;
  io.start();
  auto server = io.open("udpin://127.0.0.1:0");
  if (!wait_until([&] { return server->local_port() != 0; })) {
    state.SkipWithError("udpin did not bind");
    return;
  }
  auto client = io.open("udpout://127.0.0.1:" + std::to_string(server->local_port()));
  if (!wait_until([&] { return client->state() == LinkState::Connected; })) {
    state.SkipWithError("udpout did not open");
    return;
  }
  constexpr int kPerFrame = 64;
  std::array<std::uint8_t, 77> packet{};
  std::vector<aerie::io::Packet> inbox;
  std::uint64_t accepted = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kPerFrame; ++i) accepted += client->send(packet) ? 1 : 0;
    const auto end = std::chrono::steady_clock::now();
    state.SetIterationTime(std::chrono::duration<double>(end - start).count());
    // Between frames: the I/O thread catches up, the receiver reads.
    if (!wait_until([&] { return client->counters().packets_sent == accepted; })) {
      state.SkipWithError("the I/O thread did not write the frame out");
      break;
    }
    inbox.clear();
    server->drain(inbox);
  }
  state.counters["per_send"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kPerFrame,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["dropped"] = static_cast<double>(client->counters().dropped_queue_full);
}
// A fixed count: each frame also waits for the I/O thread, which the timing leaves out.
BENCHMARK(BM_UdpSend)->UseManualTime()->Iterations(5000);

}  // namespace

BENCHMARK_MAIN();
