// What one stand-in autopilot costs per lockstep step: a HIL_SENSOR frame in (parse, estimate,
// control) and its HIL_ACTUATOR_CONTROLS frame out, armed and flying, with a HIL_GPS every
// 25th step. K stand-ins at 250 Hz take K * 250 of these a second on the one I/O thread.
// Run: build/bin/bench_autopilot
#include <benchmark/benchmark.h>

#include <cstdint>
#include <span>

#include "aerie/mavlink/codec.hpp"
#include "standin.hpp"
#include "test/sensors.hpp"

namespace {

namespace mav = aerie::mavlink;
using aerie::autopilot::Link;
using aerie::autopilot::StandIn;
using aerie::autopilot::StandInOptions;

void BM_StandInStep(benchmark::State& state) {
  std::uint64_t answered = 0;
  StandInOptions options;
  options.require_gcs = false;
  StandIn standin(
      options, [&answered](std::span<const std::uint8_t> bytes) { answered += bytes.size(); },
      [](std::span<const std::uint8_t>) {});
  mav::Encoder simulator(255, 0);
  std::uint64_t step = 0;
  const auto one_step = [&] {
    ++step;
    standin.on_bytes(Link::Sim, simulator.encode(aerie::autopilot::test::sensor(step * 4000)), 0.0);
    if (step % 25 == 1) {
      standin.on_bytes(Link::Sim,
                       simulator.encode(aerie::autopilot::test::gps(
                           step * 4000, 0.08 * static_cast<double>(step))),
                       0.0);
    }
  };
  for (int i = 0; i < 100; ++i) one_step();
  mav::CommandLong arm;
  arm.command = mav::mav_cmd::kComponentArmDisarm;
  arm.target_system = 1;
  arm.param1 = 1;
  standin.on_bytes(Link::Command, simulator.encode(arm), 0.0);
  if (!standin.armed()) {
    state.SkipWithError("the stand-in did not arm");
    return;
  }
  for (auto _ : state) one_step();
  benchmark::DoNotOptimize(answered);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StandInStep);

}  // namespace

BENCHMARK_MAIN();
