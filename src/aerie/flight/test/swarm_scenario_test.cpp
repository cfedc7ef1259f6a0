// The swarm layer in the simulation tree: the thesis scenarios loaded from their files, the
// random placement, the agents' schedule, determinism across thread counts and the 10-minute
// flocking flight of demo 2.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "aerie/core/clock.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/scheduler.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/flight/flight_model.hpp"
#include "aerie/flight/navigation.hpp"
#include "aerie/flight/onboard_control_agent.hpp"
#include "aerie/flight/random_swarm.hpp"
#include "aerie/flight/reynolds_agent.hpp"
#include "aerie/flight/simap.hpp"
#include "aerie/flight/swarm_autopilot.hpp"
#include "aerie/flight/swarm_outputs.hpp"
#include "aerie/flight/tags.hpp"
#include "aerie/flight/test/swarm_test_util.hpp"
#include "aerie/flight/uav.hpp"

namespace aerie::flight {
namespace {

using swarm_test::kDemo2;
using swarm_test::load;
using swarm_test::run_frames;
const std::string kDemo1 = AERIE_SOURCE_DIR "/scenarios/thesis/demo1.epp";

TEST(SwarmScenario, RandomSwarmPlacesAsAskedAndFollowsTheSeed) {
  auto a = load(kDemo2, {{"SWARM_SIZE", "300"}});
  a->sim().initialize(7);
  ASSERT_EQ(a->sim().players().size(), 303U);
  const auto& players = a->sim().players();
  for (std::size_t i = 3; i < players.size(); ++i) {
    const core::PlayerState& s = players[i]->state();
    EXPECT_EQ(s.id, 100 + (i - 3));
    EXPECT_TRUE(is_uav(s));
    EXPECT_LE(std::hypot(players[i]->init_north_m(), players[i]->init_east_m()), 3704.0 + 1e-6);
    EXPECT_GE(players[i]->init_alt_m(), 13700 * 0.3048 - 1e-6);
    EXPECT_LE(players[i]->init_alt_m(), 14300 * 0.3048 + 1e-6);
    for (std::size_t j = 3; j < i; ++j) {
      const Vec3 pi{players[i]->init_north_m(), players[i]->init_east_m(),
                    players[i]->init_alt_m()};
      const Vec3 pj{players[j]->init_north_m(), players[j]->init_east_m(),
                    players[j]->init_alt_m()};
      ASSERT_GE(norm(pi - pj), 100.0) << i << " " << j;
    }
  }
  auto b = load(kDemo2, {{"SWARM_SIZE", "300"}});
  b->sim().initialize(7);
  auto c = load(kDemo2, {{"SWARM_SIZE", "300"}});
  c->sim().initialize(8);
  EXPECT_EQ(b->sim().players()[50]->init_north_m(), players[50]->init_north_m());
  EXPECT_NE(c->sim().players()[50]->init_north_m(), players[50]->init_north_m());
}

TEST(SwarmScenario, TemplateProblemIsReportedOnce) {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  const std::string text = R"(( Simulation latitude: 39 longitude: -104 players: {
      s: ( RandomSwarm id: 10 count: 50 template: ( UAV pilot: ( SimAP rollKpp: 1 ) ) ) } ))";
  edl::ReadOptions opt;
  auto doc = edl::read_string(text, "<test>", opt, sources, diags);
  ASSERT_TRUE(doc);
  auto station = core::build_scenario(*doc, sources, diags);
  EXPECT_EQ(diags.error_count(), 1U) << diags.format(sources);
  EXPECT_NE(diags.format(sources).find("rollKpp"), std::string::npos);
}

// An agent that records what it saw, to check the background schedule.
class ProbeAgent final : public OnboardControlAgent {
 public:
  std::vector<std::uint64_t> seen_frames;  // snapshot frame read at each decision
 protected:
  bool decide(const AgentView& view, Vec3& wp) override {
    seen_frames.push_back(view.snapshot.frame());
    wp = view.own.pos_ned_m + Vec3{1000.0, static_cast<double>(seen_frames.size()), 0.0};
    return true;
  }
};
const core::Registration<ProbeAgent, OnboardControlAgent> kProbe{"TestProbeAgent", "test"};

TEST(SwarmScenario, AgentReadsSnapshotKMinus1AndActsAtKPlus1) {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  const std::string text = R"(( Simulation latitude: 39.0084648 longitude: -104.8887177
      frameRate: 50 players: {
      a: ( UAV id: 5 initAlt: ( Feet 14000 ) initVelocity: ( Knots 45 )
           dynamicsModel: ( FlightModel ) pilot: ( SimAP ) oca: ( TestProbeAgent rate: 10 ) ) } ))";
  edl::ReadOptions opt;
  auto doc =
      edl::read_string(text, AERIE_SOURCE_DIR "/scenarios/thesis/probe.epp", opt, sources, diags);
  ASSERT_TRUE(doc);
  auto station = core::build_scenario(*doc, sources, diags);
  ASSERT_TRUE(station) << diags.format(sources);
  core::Simulation& sim = *station->simulation();
  sim.initialize(1);
  auto* uav = dynamic_cast<UAV*>(sim.players()[0]);
  ASSERT_NE(uav, nullptr);
  auto* agent = dynamic_cast<ProbeAgent*>(uav->agent());
  ASSERT_NE(agent, nullptr);
  core::ManualClock clock;
  std::uint64_t applied_at = 0;
  for (int k = 1; k <= 12; ++k) {
    sim.step(clock);
    if (applied_at == 0 && uav->pilot()->waypoint().valid &&
        uav->pilot()->waypoint().ned_m.y != 0.0 && agent->decisions() > 0) {
      applied_at = sim.frame();
    }
  }
  // 10 Hz at 50 Hz frames: every 5th frame. Each decision reads the snapshot of the frame
  // before the one it ran in.
  ASSERT_GE(agent->seen_frames.size(), 2U);
  EXPECT_EQ(agent->seen_frames[1] - agent->seen_frames[0], 5U);
  // The first decision ran in frame seen+1 and took effect in frame seen+2.
  EXPECT_EQ(applied_at, agent->seen_frames[0] + 2);
}

TEST(SwarmScenario, NavigatorsFlyTheirRoutes) {
  auto l = load(kDemo2, {{"SWARM_SIZE", "0"}});
  l->sim().initialize(1);
  run_frames(l->sim(), 900 * 50);
  for (int i = 0; i < 3; ++i) {
    auto* uav = dynamic_cast<UAV*>(l->sim().players()[i]);
    ASSERT_NE(uav, nullptr);
    const Navigation* nav = uav->navigation();
    ASSERT_NE(nav, nullptr);
    // At about 40 m/s (full throttle), 900 s cover 36 km: N1's perimeter (29 km) at least
    // once, and many legs of the others (a UAV circling a missed waypoint would make none).
    EXPECT_GE(nav->leg() + nav->laps() * nav->size(), 7U) << "N" << (i + 1);
    if (i == 0) {
      EXPECT_GE(nav->laps(), 1U);
    }
    EXPECT_TRUE(uav->state().alive());
    EXPECT_GT(uav->state().alt_m, 13500 * 0.3048);
    EXPECT_LT(uav->state().alt_m, 14500 * 0.3048);
  }
}

// The last snapshot of demo2 after `frames` frames is the same for 1 to 3 TC threads and 0 to 2
// background threads, and with 3 workers claiming 3 UAVs at a time, worker 1 starting each
// frame 0.3 ms late (so the UAVs change workers from frame to frame).
void expect_identical_across_thread_counts(const swarm_test::Defines& defines, int frames,
                                           std::size_t players) {
  struct Threads {
    unsigned tc, bg;
    std::size_t claim_chunk = core::FrameScheduler::kClaimChunk;
    std::chrono::microseconds late{0};
  };
  std::vector<core::PlayerState> reference;
  for (const Threads& t : std::vector<Threads>{
           {1, 0}, {2, 0}, {2, 1}, {3, 2}, {3, 0, 3, std::chrono::microseconds{300}}}) {
    auto l = load(kDemo2, defines);
    l->sim().set_threads(t.tc, t.bg);
    l->sim().initialize(3);
    l->sim().scheduler().set_claim_chunk(t.claim_chunk);
    if (t.late.count() > 0) l->sim().scheduler().set_tc_start_delay(1, t.late);
    const auto out = run_frames(l->sim(), frames);
    ASSERT_EQ(out.size(), players);
    if (reference.empty()) {
      reference = out;
      continue;
    }
    EXPECT_EQ(std::memcmp(out.data(), reference.data(), out.size() * sizeof(core::PlayerState)), 0)
        << t.tc << " TC + " << t.bg << " BG threads (claiming " << t.claim_chunk
        << " at a time) differ from 1 + 0";
  }
}

TEST(SwarmScenario, IdenticalAcrossThreadCounts) {
  expect_identical_across_thread_counts({{"SWARM_SIZE", "40"}, {"AGENT_RATE", "5"}}, 20 * 50, 43);
}

// The UAVs' three stages (autopilot, steps, publication: uav.hpp) run chunk by chunk give
// the same snapshots as each UAV's frame run whole (set_staged(false)), with one worker in
// blocks of 32 or 5, and with 2 workers claiming 5 at a time; 40 swarming UAVs and the 3
// navigators, 10 s.
TEST(SwarmScenario, StagedUavFramesAreIdenticalToWholeOnes) {
  struct Run {
    unsigned tc;
    std::size_t claim_chunk;
    bool staged;
  };
  std::vector<core::PlayerState> reference;
  for (const Run& r : std::vector<Run>{{1, core::FrameScheduler::kClaimChunk, false},
                                       {1, core::FrameScheduler::kClaimChunk, true},
                                       {1, 5, true},
                                       {2, 5, true}}) {
    auto l = load(kDemo2, {{"SWARM_SIZE", "40"}, {"AGENT_RATE", "5"}});
    l->sim().set_threads(r.tc, 0);
    l->sim().initialize(3);
    l->sim().scheduler().set_claim_chunk(r.claim_chunk);
    l->sim().scheduler().set_staged(r.staged);
    EXPECT_EQ(l->sim().players().front()->tc_stages(), 3U);
    const auto out = run_frames(l->sim(), 10 * 50);
    ASSERT_EQ(out.size(), 43U);
    if (reference.empty()) {
      reference = out;
      continue;
    }
    EXPECT_EQ(std::memcmp(out.data(), reference.data(), out.size() * sizeof(core::PlayerState)), 0)
        << r.tc << " TC, staged in blocks of " << r.claim_chunk << ", differs from unstaged";
  }
}

// At the thesis's 0.2 Hz, players 51 to 152 (of 153) decide first at frame 1 + (index mod 50)
// (firstDecisionWithin 1 s) rather than at their phase, frames 51 to 152.
TEST(SwarmScenario, EarlyFirstDecisionsAreIdenticalAcrossThreadCounts) {
  expect_identical_across_thread_counts({{"SWARM_SIZE", "150"}}, 100, 153);
}

// What the scheduler prefetches one player ahead (core/hot_memory.hpp): every UAV of demo 2
// lists its own object, its autopilot, agent and flight model, and the flight model's property
// array, the per-aircraft block a step reads and writes most. The flight model's set-up
// members and the agent's parameters and staging copies (background pass) are left out.
TEST(SwarmScenario, UavHotMemoryCoversItsSystemsAndFlightModelState) {
  auto l = load(kDemo2, {{"SWARM_SIZE", "4"}});
  l->sim().initialize(3);
  auto covered = [](const core::HotMemory& hot, const void* p, std::size_t bytes) {
    const auto* b = static_cast<const std::byte*>(p);
    for (const core::MemoryRegion& r : hot.regions()) {
      if (b >= r.begin && b + bytes <= r.begin + r.bytes) return true;
    }
    return false;
  };
  std::size_t uavs = 0;
  for (const core::Player* p : l->sim().players()) {
    const auto* uav = dynamic_cast<const UAV*>(p);
    ASSERT_NE(uav, nullptr);
    const auto* fm = dynamic_cast<const FlightModel*>(uav->dynamics());
    ASSERT_NE(fm, nullptr);
    ASSERT_NE(uav->pilot(), nullptr);
    core::HotMemory hot;
    uav->hot_memory(hot);
    EXPECT_TRUE(covered(hot, uav, sizeof(UAV))) << uav->id();
    EXPECT_TRUE(covered(hot, uav->pilot(), sizeof(SimAP))) << uav->id();
    EXPECT_TRUE(covered(hot, fm, sizeof(VehicleDynamics))) << uav->id();
    EXPECT_TRUE(covered(hot, &fm->aircraft_state(), sizeof(fdm::AircraftState))) << uav->id();
    EXPECT_TRUE(covered(hot, &fm->vehicle_state(), sizeof(VehicleState))) << uav->id();
    EXPECT_TRUE(covered(hot, &fm->commands(), sizeof(ActuatorCommands))) << uav->id();
    EXPECT_FALSE(covered(hot, &fm->aircraft_path(), sizeof(std::filesystem::path))) << uav->id();
    EXPECT_FALSE(covered(hot, &fm->trim_commands(), sizeof(ActuatorCommands))) << uav->id();
    const std::vector<double>& props = fm->aircraft_state().props;
    ASSERT_FALSE(props.empty());
    EXPECT_TRUE(covered(hot, props.data(), props.size() * sizeof(double))) << uav->id();
    if (uav->agent() != nullptr) {
      EXPECT_TRUE(covered(hot, uav->agent(), sizeof(OnboardControlAgent))) << uav->id();
      const auto* agent = dynamic_cast<const ReynoldsAgent*>(uav->agent());
      ASSERT_NE(agent, nullptr);
      EXPECT_TRUE(covered(hot, &agent->vectors(), sizeof(ReynoldsVectors))) << uav->id();
      EXPECT_FALSE(covered(hot, &agent->params(), sizeof(ReynoldsParams))) << uav->id();
    }
    if (uav->navigation() != nullptr) {
      EXPECT_TRUE(covered(hot, uav->navigation(), sizeof(Navigation))) << uav->id();
    }
    ++uavs;
  }
  EXPECT_EQ(uavs, 7U);  // 4 swarming UAVs and the 3 navigators
}

// Prefetching changes timing only: with it off (AERIE_PREFETCH_AHEAD=0) or two players ahead,
// the snapshot after 200 frames is bit-identical to the default (one ahead).
TEST(SwarmScenario, IdenticalWithAndWithoutPrefetch) {
  std::vector<core::PlayerState> reference;
  for (const char* ahead : {"1", "0", "2"}) {
    ASSERT_EQ(setenv("AERIE_PREFETCH_AHEAD", ahead, 1), 0);
    auto l = load(kDemo2, {{"SWARM_SIZE", "20"}, {"AGENT_RATE", "5"}});
    l->sim().initialize(3);
    const auto out = run_frames(l->sim(), 200);
    ASSERT_EQ(out.size(), 23U);
    if (reference.empty()) {
      reference = out;
      continue;
    }
    EXPECT_EQ(std::memcmp(out.data(), reference.data(), out.size() * sizeof(core::PlayerState)), 0)
        << "prefetching " << ahead << " ahead differs from 1 ahead";
  }
  ASSERT_EQ(unsetenv("AERIE_PREFETCH_AHEAD"), 0);
}

TEST(SwarmScenario, Demo2FlocksForTenMinutesWithoutLossOrCollision) {
  auto l = load(kDemo2);
  l->sim().set_threads(2, 0);
  l->sim().initialize(1);
  const SwarmSummary& s = swarm_test::run_with_summary(*l, 600.0, "demo2_summary.json");
  EXPECT_EQ(s.frames(), 30001U);
  EXPECT_EQ(s.lost(), 0U);
  EXPECT_GT(s.min_separation_m(), 10.0);
  EXPECT_EQ(s.near_misses(), 0U);
  ASSERT_GE(s.samples().size(), 600U);
  const double start = s.samples().front().swarm_radius_m;
  const double end = s.samples().back().swarm_radius_m;
  EXPECT_GT(start, 1500.0);  // 64 UAVs spread over a 2 nm disc
  EXPECT_LT(end, 0.4 * start) << "the agents do not flock";
  EXPECT_EQ(s.samples().back().groups, 1);
  for (const core::Player* p : l->sim().players()) EXPECT_TRUE(p->state().alive());
}

}  // namespace
}  // namespace aerie::flight

namespace aerie::flight {
namespace {

TEST(SwarmScenario, TrajectoriesHaveARowPerUavPerSample) {
  auto l = load(kDemo2, {{"SWARM_SIZE", "5"}});
  l->sim().initialize(1);
  const std::string file = testing::TempDir() + "/trajectories.csv";
  auto& writer = static_cast<TrajectoryWriter&>(
      l->station->add_io_handler(std::make_unique<TrajectoryWriter>()));
  writer.set_file(file);
  writer.set_rate_hz(10.0);
  l->station->start_io({});
  core::ManualClock clock;
  core::RunOptions run;
  run.duration_s = 2.0;
  run.realtime = false;
  core::FrameStats stats(l->sim().frame_period_s());
  l->sim().run(run, clock, stats);
  EXPECT_TRUE(l->station->finish_io({}).empty());
  EXPECT_EQ(writer.rows_written(), 21U * 8U);
  std::ifstream in(file);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.rfind("time_s,id,role,lat_deg,lon_deg,alt_m", 0), 0U);
  EXPECT_NE(line.find(",psi_deg,"), std::string::npos);
  std::size_t rows = 0;
  std::size_t navigator_rows = 0;
  std::size_t swarm_rows = 0;
  double last_t = -1.0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 13U) << line;
    last_t = std::stod(cells[0]);
    navigator_rows += cells[2] == "navigator" ? 1 : 0;
    swarm_rows += cells[2] == "swarm" ? 1 : 0;
    const double heading_deg = std::stod(cells[11]);
    EXPECT_GE(heading_deg, 0.0) << line;
    EXPECT_LT(heading_deg, 360.0) << line;
  }
  // Demo 2: three navigators on routes and the Reynolds swarm.
  EXPECT_EQ(navigator_rows, 21U * 3U);
  EXPECT_EQ(swarm_rows, 21U * 5U);
  // t = 0, 0.1, ..., 2.0 s: 21 samples of 8 UAVs.
  EXPECT_EQ(rows, 21U * 8U);
  EXPECT_DOUBLE_EQ(last_t, 2.0);
}

}  // namespace
}  // namespace aerie::flight

namespace aerie::flight {
namespace {

// A UAV without a flight model moves straight on, whatever its autopilot wants: the route
// must count a waypoint passed within three capture radii, and not one passed farther away.
std::size_t legs_after_straight_pass(double offset_m) {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  const std::string text =
      "( Simulation latitude: 39 longitude: -104 players: { a: ( UAV id: 1 initAlt: 4000 "
      "initHeading: 0 initVelocity: 40 pilot: ( SimAP ) nav: ( Navigation capture: 200 route: { "
      "( Waypoint north: 2000 east: " +
      std::to_string(offset_m) +
      " altitude: 4000 ) ( Waypoint north: 20000 altitude: 4000 ) "
      "} ) ) } )";
  auto doc = edl::read_string(text, "<test>", {}, sources, diags);
  auto station = doc ? core::build_scenario(*doc, sources, diags) : nullptr;
  EXPECT_TRUE(station) << diags.format(sources);
  if (!station) return 99;
  core::Simulation& sim = *station->simulation();
  sim.initialize(1);
  run_frames(sim, 100 * 50);  // 4 km north
  return dynamic_cast<UAV*>(sim.players()[0])->navigation()->leg();
}

TEST(SwarmScenario, NavigationCountsAWaypointPassedCloseBy) {
  EXPECT_EQ(legs_after_straight_pass(100.0), 1U);  // inside the capture radius
  EXPECT_EQ(legs_after_straight_pass(500.0), 1U);  // passed by, within 3 x 200 m
  EXPECT_EQ(legs_after_straight_pass(900.0), 0U);  // too far: not reached
}

}  // namespace
}  // namespace aerie::flight
