// FlightModel's stepPhase: `spread` staggers the 120 Hz engines of a swarm over the 50 Hz
// frames, so that every frame carries the same number of steps (aligned: all 2 or all 3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aerie/core/clock.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/flight/flight_model.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {
namespace {

std::unique_ptr<core::Station> swarm(const std::string& phase, int uavs) {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  const std::string text = R"(( Station simulation: ( Simulation latitude: 39.0084648
      longitude: -104.8887177 frameRate: ( Hertz 50 ) players: {
      swarm: ( RandomSwarm id: 10 count: )" +
                           std::to_string(uavs) + R"( radius: ( Meters 3000 )
               minAltitude: ( Feet 13700 ) maxAltitude: ( Feet 14300 )
               template: ( UAV initVelocity: ( Knots 45 )
                           dynamicsModel: ( FlightModel stepPhase: )" +
                           phase + R"( ) pilot: ( SimAP ) ) ) } ) ))";
  auto doc = edl::read_string(text, "phase.edl", edl::ReadOptions{}, sources, diags);
  EXPECT_TRUE(doc) << diags.format(sources);
  if (!doc) return nullptr;
  auto station = core::build_scenario(*doc, sources, diags);
  EXPECT_TRUE(station) << diags.format(sources);
  return station;
}

std::vector<const FlightModel*> engines(const core::Simulation& sim) {
  std::vector<const FlightModel*> out;
  for (const core::Player* p : sim.players()) {
    const auto* uav = dynamic_cast<const UAV*>(p);
    const auto* fm = uav != nullptr ? dynamic_cast<const FlightModel*>(uav->dynamics()) : nullptr;
    if (fm != nullptr) out.push_back(fm);
  }
  return out;
}

struct Frames {
  std::vector<std::uint64_t> steps_per_frame;  // all UAVs' steps in each frame
  int per_uav_min = 1 << 30, per_uav_max = 0;  // one UAV's steps in one frame
  double max_lead_s = -1e9, max_lag_s = -1e9;  // engine time after / before the frame's end
};

Frames run(const std::string& phase, int frames, int uavs = 100) {
  Frames f;
  auto station = swarm(phase, uavs);
  if (!station) return f;
  core::Simulation& sim = *station->simulation();
  sim.set_threads(1, 0);
  sim.initialize(1);
  const auto fms = engines(sim);
  EXPECT_EQ(fms.size(), static_cast<std::size_t>(uavs));
  std::vector<std::uint64_t> before(fms.size(), 0);
  core::ManualClock clock;
  for (int k = 0; k < frames; ++k) {
    sim.step(clock);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < fms.size(); ++i) {
      const auto n = static_cast<int>(fms[i]->steps() - before[i]);
      before[i] = fms[i]->steps();
      total += static_cast<std::uint64_t>(n);
      f.per_uav_min = std::min(f.per_uav_min, n);
      f.per_uav_max = std::max(f.per_uav_max, n);
      const double engine_s = static_cast<double>(fms[i]->steps()) / fms[i]->step_rate_hz();
      f.max_lead_s = std::max(f.max_lead_s, engine_s - sim.time_s());
      f.max_lag_s = std::max(f.max_lag_s, sim.time_s() - engine_s);
    }
    f.steps_per_frame.push_back(total);
  }
  return f;
}

void expect_aligned(const Frames& f, int uavs) {
  ASSERT_EQ(f.steps_per_frame.size(), 50U);
  const auto n = static_cast<std::uint64_t>(uavs);
  for (std::size_t k = 1; k < f.steps_per_frame.size(); ++k) {
    const auto s = f.steps_per_frame[k];
    EXPECT_TRUE(s == 2U * n || s == 3U * n) << "frame " << k << ": " << s << " steps";
  }
}

void expect_spread(const Frames& f, int uavs) {
  ASSERT_EQ(f.steps_per_frame.size(), 50U);
  // 120 Hz over 50 Hz: 2.4 steps per UAV and frame on average, now in every frame.
  for (std::size_t k = 1; k < f.steps_per_frame.size(); ++k) {
    EXPECT_NEAR(static_cast<double>(f.steps_per_frame[k]), 2.4 * uavs, 0.05 * uavs)
        << "frame " << k;
  }
}

TEST(StepPhase, AlignedEnginesAllTakeTheirThirdStepInTheSameFrames) {
  expect_aligned(run("aligned", 50), 100);
}

TEST(StepPhase, AutoAlignsASmallSwarmAndSpreadsALargeOne) {
  expect_aligned(run("auto", 50, 100), 100);
  expect_spread(run("auto", 50, 600), 600);
}

TEST(StepPhase, SpreadEnginesCarryTheSameStepsEveryFrame) {
  const Frames f = run("spread", 50);
  expect_spread(f, 100);
  // Each engine still steps at its own rate: 2 or 3 steps a frame, and its time within one
  // step of the frame's end.
  EXPECT_EQ(f.per_uav_min, 2);
  EXPECT_EQ(f.per_uav_max, 3);
  EXPECT_LT(f.max_lead_s, 1.0 / 120.0);
  EXPECT_LT(f.max_lag_s, 1.0 / 120.0);
  EXPECT_GT(f.max_lag_s, 0.5 / 120.0);  // some engines do stop short of the frame's end
}

}  // namespace
}  // namespace aerie::flight
