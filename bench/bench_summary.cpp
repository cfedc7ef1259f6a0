// The run summary's cost per frame (SwarmSummary::observe: losses, minimum separation, near
// misses, and the 1 Hz radius/groups sample, so one frame in 50 at 50 Hz samples), at 1,000,
// 5,000 and 10,000 UAVs uniform over demo2's disc (3 nm at 10,000: about 100 m apart) between
// 13,700 and 14,300 ft. The positions drift a little every frame, as they do in flight.
// Handoff: the main thread's copy of a published snapshot into the summary's mailbox
// (io_handler.cpp), whole (states and 136-byte UAV details) or states only (what the
// summary reads: reads_details() false).
//   build/bin/bench_summary --benchmark_filter=Observe/10000
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "aerie/core/snapshot.hpp"
#include "aerie/flight/swarm_summary.hpp"
#include "aerie/flight/uav_detail.hpp"

namespace {

using namespace aerie::flight;

SummaryFrame demo2_like(std::size_t n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double radius_m = n > 6000 ? 5556.0 : 3704.0;
  SummaryFrame f;
  f.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = radius_m * std::sqrt(u(rng));
    const double a = 6.283185307179586 * u(rng);
    f.ids[i] = static_cast<std::int64_t>(100 + i);
    f.positions_ned_m[i] = {r * std::cos(a), r * std::sin(a), -4176.0 - 183.0 * u(rng)};
    f.velocities_ned_mps[i] = {23.0 * std::cos(a), 23.0 * std::sin(a), 0.0};
    f.altitude_agl_m[i] = -f.positions_ned_m[i].z;
    f.swarming[i] = 1;
  }
  return f;
}

void BM_Observe(benchmark::State& state) {
  SummaryFrame f = demo2_like(static_cast<std::size_t>(state.range(0)));
  SwarmSummary summary;
  for (auto _ : state) {
    f.time_s += 0.02;
    for (std::size_t i = 0; i < f.ids.size(); ++i) {
      f.positions_ned_m[i] += f.velocities_ned_mps[i] * 0.02;
    }
    summary.observe(f);
  }
  benchmark::DoNotOptimize(summary.min_separation_m());
  state.counters["near_misses"] = static_cast<double>(summary.near_misses());
}

void handoff(benchmark::State& state, bool details) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<std::int32_t> index(n, 0);
  aerie::core::Snapshot published, mailbox;
  published.reset(n, &index, sizeof(UavDetail));
  for (auto _ : state) {
    if (details) {
      mailbox = published;
    } else {
      mailbox.assign_states(published);
    }
    benchmark::DoNotOptimize(mailbox.players().data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(n * (sizeof(aerie::core::PlayerState) +
                                                         (details ? sizeof(UavDetail) : 0))));
}
void BM_HandoffWhole(benchmark::State& state) {
  handoff(state, true);
}
void BM_HandoffStatesOnly(benchmark::State& state) {
  handoff(state, false);
}

}  // namespace

BENCHMARK(BM_HandoffWhole)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HandoffStatesOnly)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Observe)->Arg(1000)->Arg(5000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
