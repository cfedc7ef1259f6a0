// The per-frame cost of the thesis's demo 2 at scale: SWARM_SIZE Reynolds UAVs (Rascal 110
// at 120 Hz, SimAP, agents at 0.2 Hz with the 10 km range) plus three navigators, one
// Simulation::step per iteration (time-critical pass, snapshot, background agents). The
// counter us_per_uav is the frame's wall time divided by the number of UAVs.
//   build/bin/bench_swarm --benchmark_filter=Frame/5000
#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "aerie/core/clock.hpp"
#include "aerie/core/scenario.hpp"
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
BENCHMARK_MAIN();
