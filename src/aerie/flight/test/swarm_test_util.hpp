#pragma once
// Helpers shared by the swarm tests: load a scenario file with macros, run frames, run with a
// run summary.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aerie/core/clock.hpp"
#include "aerie/core/frame_stats.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/flight/swarm_outputs.hpp"

namespace aerie::flight::swarm_test {

inline const std::string kDemo2 = AERIE_SOURCE_DIR "/scenarios/thesis/demo2.epp";

using Defines = std::vector<std::pair<std::string, std::string>>;

// The scenario at `file` with -D macros; a problem fails the test.
inline std::unique_ptr<core::LoadedScenario> load(const std::string& file, Defines defines = {}) {
  edl::ReadOptions opt;
  opt.defines = std::move(defines);
  auto l = core::load_scenario(file, opt);
  EXPECT_TRUE(l->station) << l->diags.format(l->sources);
  EXPECT_FALSE(l->diags.has_errors()) << l->diags.format(l->sources);
  return l;
}

// Runs `frames` frames (an initialised simulation) and returns the last snapshot.
inline std::vector<core::PlayerState> run_frames(core::Simulation& sim, int frames) {
  core::ManualClock clock;
  for (int k = 0; k < frames; ++k) sim.step(clock);
  const auto p = sim.snapshot().players();
  return {p.begin(), p.end()};
}

// Runs an initialised scenario for duration_s as fast as possible with a SummaryWriter (its
// JSON in the test's temporary folder as `file_name`) and returns the summary.
inline const SwarmSummary& run_with_summary(core::LoadedScenario& l, double duration_s,
                                            const std::string& file_name) {
  auto& writer =
      static_cast<SummaryWriter&>(l.station->add_io_handler(std::make_unique<SummaryWriter>()));
  writer.set_file(::testing::TempDir() + "/" + file_name);
  writer.set_print(false);
  l.station->start_io({});
  core::ManualClock clock;
  core::RunOptions run;
  run.duration_s = duration_s;
  run.realtime = false;
  core::FrameStats stats(l.sim().frame_period_s());
  l.sim().run(run, clock, stats);
  EXPECT_TRUE(l.station->finish_io({}).empty());
  return writer.summary();
}

}  // namespace aerie::flight::swarm_test
