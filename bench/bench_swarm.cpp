// The per-frame cost of the thesis's demo 2 at scale: SWARM_SIZE Reynolds UAVs (Rascal 110
// at 120 Hz, SimAP, agents at 0.2 Hz with the 10 km range) plus three navigators, one
// Simulation::step per iteration (time-critical pass, snapshot, background agents). The
// counter us_per_uav is the frame's wall time divided by the number of UAVs.
//   build/bin/bench_swarm --benchmark_filter=Frame/5000
#include <benchmark/benchmark.h>

#include <time.h>

#include <array>
#include <memory>
#include <string>

#include "aerie/core/clock.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/reader.hpp"

namespace {

using namespace aerie;

std::unique_ptr<core::LoadedScenario> load_demo2(long long size, unsigned threads) {
  edl::ReadOptions opt;
  opt.defines = {{"SWARM_SIZE", std::to_string(size)}};
  // 10,000 UAVs 100 m apart need a wider disc than 2 nm (see demo2.epp).
  if (size > 6000) opt.defines.emplace_back("SWARM_RADIUS_NM", "3");
  auto s = core::load_scenario(AERIE_SOURCE_DIR "/scenarios/thesis/demo2.epp", opt);
  if (!s->ok()) return nullptr;
  s->station->simulation()->set_threads(threads, 0);
  s->station->simulation()->initialize(1);
  return s;
}

void BM_Frame(benchmark::State& state, unsigned threads) {
  const long long n = state.range(0);
  auto s = load_demo2(n, threads);
  if (!s) {
    state.SkipWithError("cannot load scenarios/thesis/demo2.epp");
    return;
  }
  core::Simulation& sim = *s->station->simulation();
  core::SteadyClock clock;
  for (int k = 0; k < 50; ++k) sim.step(clock);  // warm up: first agents, caches
  for (auto _ : state) sim.step(clock);
  state.counters["us_per_uav"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(n + 3),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

void BM_Frame1Thread(benchmark::State& state) {
  BM_Frame(state, 1);
}
void BM_Frame2Threads(benchmark::State& state) {
  BM_Frame(state, 2);
}

}  // namespace

BENCHMARK(BM_Frame1Thread)
    ->Arg(1)
    ->Arg(100)
    ->Arg(300)
    ->Arg(1000)
    ->Arg(5000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// From 100: where a second worker starts to pay (Simulation::auto_tc_threads picks one below
// 500 players).
BENCHMARK(BM_Frame2Threads)
    ->Arg(100)
    ->Arg(300)
    ->Arg(1000)
    ->Arg(5000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Prefetching range(1) players ahead (core/hot_memory.hpp) against none, on one thread,
// alternating frame by frame so that a shared machine's load weighs on both alike: the counters
// are the thread's CPU time per UAV and frame with each setting (the iteration time is a pair).
void BM_PrefetchAB(benchmark::State& state) {
  const long long n = state.range(0);
  auto s = load_demo2(n, 1);
  if (!s) {
    state.SkipWithError("cannot load scenarios/thesis/demo2.epp");
    return;
  }
  core::Simulation& sim = *s->station->simulation();
  core::SteadyClock clock;
  for (int k = 0; k < 50; ++k) sim.step(clock);
  auto thread_cpu_ns = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
  };
  const auto ahead = static_cast<std::size_t>(state.range(1));
  std::array<double, 2> cpu_ns{0.0, 0.0};  // off, ahead
  for (auto _ : state) {
    for (std::size_t setting : {0U, 1U}) {
      sim.scheduler().set_prefetch_ahead(setting == 0 ? 0 : ahead);
      const double t0 = thread_cpu_ns();
      sim.step(clock);
      cpu_ns[setting] += thread_cpu_ns() - t0;
    }
  }
  const double frames_uavs = static_cast<double>(state.iterations()) * static_cast<double>(n + 3);
  state.counters["cpu_us_per_uav_off"] = cpu_ns[0] / frames_uavs / 1e3;
  state.counters["cpu_us_per_uav_ahead"] = cpu_ns[1] / frames_uavs / 1e3;
}
BENCHMARK(BM_PrefetchAB)
    ->ArgNames({"uavs", "ahead"})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Args({10000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
