// Large starts: thousands of UAVs placed 100 m apart. Every agent's first decision comes within
// the first second, staggered (identical for any thread count: swarm_scenario_test.cpp);
// RandomSwarm's headingSpread aligns the initial headings, which removes the head-on encounters
// of the first seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "aerie/base/units.hpp"
#include "aerie/core/clock.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/flight/onboard_control_agent.hpp"
#include "aerie/flight/test/swarm_test_util.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {
namespace {

using swarm_test::Defines;
using swarm_test::kDemo2;
using swarm_test::load;
constexpr std::size_t kNavigators = 3;  // demo2's players 0..2; the swarm follows

const OnboardControlAgent& agent_of(const core::Player* p) {
  const auto* uav = dynamic_cast<const UAV*>(p);
  if (uav == nullptr || uav->agent() == nullptr) throw std::logic_error("not a swarm UAV");
  return *uav->agent();
}

// The frame in which each swarm agent first decided, running up to `frames` frames (0: not
// within them). One TC thread and no background thread, so the background work of frame k is
// done when step() returns.
std::vector<std::uint64_t> first_decision_frames(Defines defines, int frames) {
  auto l = load(kDemo2, std::move(defines));
  l->sim().set_threads(1, 0);
  l->sim().initialize(1);
  const auto& players = l->sim().players();
  std::vector<std::uint64_t> first(players.size() - kNavigators, 0);
  core::ManualClock clock;
  for (int k = 1; k <= frames; ++k) {
    l->sim().step(clock);
    for (std::size_t i = kNavigators; i < players.size(); ++i) {
      if (first[i - kNavigators] == 0 && agent_of(players[i]).decisions() > 0) {
        first[i - kNavigators] = l->sim().frame();
      }
    }
  }
  return first;
}

TEST(LargeStart, EveryAgentDecidesWithinTheFirstSecondStaggered) {
  constexpr int kSwarm = 300;
  constexpr int kWindow = 50;  // firstDecisionWithin 1 s at 50 Hz
  const auto first = first_decision_frames({{"SWARM_SIZE", std::to_string(kSwarm)}}, kWindow);
  std::map<std::uint64_t, int> per_frame;
  for (std::size_t a = 0; a < first.size(); ++a) {
    EXPECT_GE(first[a], 1U) << "agent " << a << " has not decided within " << kWindow << " frames";
    ++per_frame[first[a]];
  }
  // Staggered: spread over (nearly) every frame of the window, a few a frame, rather than all
  // 300 at once. At most ceil(300 / 50) early runs plus the regular phases of that frame
  // (players k and k + 250).
  EXPECT_GE(per_frame.size(), static_cast<std::size_t>(kWindow - 2));
  for (const auto& [frame, count] : per_frame) {
    EXPECT_LE(count, kSwarm / kWindow + 2) << "frame " << frame;
  }
  // With the regular phase only (0), the last agent waits about 5 s: what the window changes.
  const auto regular = first_decision_frames(
      {{"SWARM_SIZE", std::to_string(kSwarm)}, {"FIRST_DECISION_S", "0"}}, 250);
  EXPECT_GT(*std::max_element(regular.begin(), regular.end()), 200U);
}

// Smallest angle between two headings, in degrees.
double heading_difference_deg(double a_rad, double b_rad) {
  const double d = std::remainder(a_rad - b_rad, 2 * units::kPi);
  return std::abs(d) / units::kDegToRad;
}

TEST(LargeStart, HeadingSpreadAlignsTheHeadingsAndNeverMovesTheUavs) {
  const Defines size{{"SWARM_SIZE", "200"}};
  auto any = load(kDemo2, size);
  auto aligned = load(kDemo2, {size[0], {"HEADING_SPREAD_DEG", "0"}});
  auto narrow = load(kDemo2, {size[0], {"HEADING_SPREAD_DEG", "20"}});
  for (auto* l : {any.get(), aligned.get(), narrow.get()}) l->sim().initialize(9);
  const auto& a = any->sim().players();
  const auto& b = aligned->sim().players();
  const auto& c = narrow->sim().players();
  double widest_narrow = 0.0;
  double widest_any = 0.0;
  for (std::size_t i = kNavigators; i < a.size(); ++i) {
    EXPECT_EQ(b[i]->init_heading_rad(), 0.0) << i;
    EXPECT_LT(heading_difference_deg(b[i]->state().psi_rad, 0.0), 1e-6) << "trimmed on it";
    widest_narrow = std::max(widest_narrow, heading_difference_deg(c[i]->init_heading_rad(), 0));
    widest_any = std::max(widest_any, heading_difference_deg(a[i]->init_heading_rad(), 0));
    for (const auto* other : {b[i], c[i]}) {
      EXPECT_EQ(other->init_north_m(), a[i]->init_north_m()) << i;
      EXPECT_EQ(other->init_east_m(), a[i]->init_east_m()) << i;
      EXPECT_EQ(other->init_alt_m(), a[i]->init_alt_m()) << i;
    }
  }
  EXPECT_LE(widest_narrow, 10.0);
  EXPECT_GT(widest_narrow, 8.0) << "200 headings over 20 degrees should reach near its edges";
  EXPECT_GT(widest_any, 170.0);
}

TEST(LargeStart, HeadingIsTheCentreOfTheSpread) {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  const std::string text = R"(( Simulation latitude: 39.0084648 longitude: -104.8887177
      players: {
      swarm: ( RandomSwarm id: 10 count: 50 radius: ( Meters 3000 ) heading: 270
               headingSpread: ( Degrees 40 )
               template: ( UAV dynamicsModel: ( FlightModel ) pilot: ( SimAP ) ) ) } ))";
  auto doc = edl::read_string(text, "heading.edl", edl::ReadOptions{}, sources, diags);
  ASSERT_TRUE(doc);
  auto station = core::build_scenario(*doc, sources, diags);
  ASSERT_TRUE(station) << diags.format(sources);
  core::Simulation& sim = *station->simulation();
  sim.initialize(2);
  ASSERT_EQ(sim.players().size(), 50U);
  for (const core::Player* p : sim.players()) {
    EXPECT_GE(p->init_heading_rad(), 0.0);
    EXPECT_LT(p->init_heading_rad(), 2 * units::kPi);
    EXPECT_LE(heading_difference_deg(p->init_heading_rad(), 270 * units::kDegToRad), 20.0);
  }
}

// Near misses (< 10 m) in the first 3 s of demo2 with 2,000 UAVs on a 1.4 nm disc (the density
// of 10,000 on 3 nm).
std::pair<std::size_t, double> first_seconds(Defines defines) {
  defines.insert(defines.end(), {{"SWARM_SIZE", "2000"}, {"SWARM_RADIUS_NM", "1.4"}});
  auto l = load(kDemo2, std::move(defines));
  l->sim().set_threads(2, 0);
  l->sim().initialize(1);
  const SwarmSummary& s = swarm_test::run_with_summary(*l, 3.0, "large_start_summary.json");
  return {s.near_misses(), s.min_separation_m()};
}

TEST(LargeStart, AlignedHeadingsRemoveTheHeadOnEncountersOfTheFirstSeconds) {
  const auto [random_misses, random_min] = first_seconds({});
  const auto [aligned_misses, aligned_min] = first_seconds({{"HEADING_SPREAD_DEG", "0"}});
  // Measured (seed 1): 7 near misses (closest 1.7 m) on random headings, none (closest 92.8 m)
  // aligned.
  EXPECT_GT(random_misses, 0U) << "the start this test is about: head-on pairs 100 m apart";
  EXPECT_EQ(aligned_misses, 0U);
  EXPECT_GT(aligned_min, 50.0);
  EXPECT_LT(random_min, 10.0);
}

}  // namespace
}  // namespace aerie::flight
