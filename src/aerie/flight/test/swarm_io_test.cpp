// The swarm layer's outputs as I/O handlers, and a slow handler beside a real-time run.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "aerie/core/factory.hpp"
#include "aerie/core/io_handler.hpp"
#include "aerie/core/output_handlers.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/flight/swarm_outputs.hpp"
#include "aerie/flight/uav.hpp"
#include "aerie/flight/vehicle.hpp"

#include <nlohmann/json.hpp>

namespace aerie::flight {
namespace {

const std::string kDemo2 = AERIE_SOURCE_DIR "/scenarios/thesis/demo2.epp";

// Sleeps 100 ms on every snapshot it gets: far slower than the 20 ms frames.
class Sleeper final : public core::IoHandler {
 public:
  void on_snapshot(const core::Snapshot& s, const core::FrameRecord& /*r*/) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    last = s.frame();
  }
  std::uint64_t last = 0;
};

TEST(SwarmIo, ASlowHandlerLeavesARealTimeRunOnTime) {
  auto l = core::load_scenario(kDemo2, {});
  ASSERT_TRUE(l->ok()) << l->messages();
  l->sim().set_threads(1, 0);
  l->sim().initialize(1);
  auto& slow =
      static_cast<Sleeper&>(l->station->add_io_handler(std::make_unique<Sleeper>(), "sleeper"));
  l->station->start_io({});
  core::SteadyClock clock;
  core::FrameStats stats(l->sim().frame_period_s());
  core::RunOptions opt;
  opt.duration_s = 3.0;
  opt.realtime = true;
  l->sim().run(opt, clock, stats);
  EXPECT_TRUE(l->station->finish_io({}).empty());
  const core::StatsSummary s = stats.summarize();
  EXPECT_EQ(s.frames, 150U);
  // 64 UAVs take well under a millisecond a frame; a frame that waited for the handler
  // would take 100 ms.
  EXPECT_DOUBLE_EQ(s.p_rt_percent, 100.0) << "max update " << s.max_ms << " ms";
  EXPECT_LT(s.max_ms, 20.0);
  // It saw about one snapshot in five and says how many it missed.
  EXPECT_EQ(slow.delivered() + slow.skipped(), 150U);
  EXPECT_GE(slow.skipped(), 100U);
  EXPECT_GE(slow.delivered(), 5U);
  EXPECT_EQ(slow.last, 150U);  // the newest, once the run ended
  std::cout << "slow handler: " << slow.delivered() << " snapshots seen, " << slow.skipped()
            << " skipped; P_rt " << s.p_rt_percent << " %, max update " << s.max_ms << " ms\n";
}

// The stats JSON's phases_ms: every phase of the update of demo 2's UAVs (two workers, agents
// and the neighbour index), timed on one frame in ten; the phases of a timed frame are laps
// of one clock from the update's start to its end, so their means add up to the mean update
// of the timed frames, which is the mean of FrameStats' records of those frames.
TEST(SwarmIo, StatsJsonHasThePhasesOfTheUpdateAndTheyAddUp) {
  auto l = core::load_scenario(kDemo2, {});
  ASSERT_TRUE(l->ok()) << l->messages();
  l->sim().set_threads(2, 0);
  l->sim().initialize(1);
  const std::string file = ::testing::TempDir() + "/phases_stats.json";
  auto writer = std::make_unique<core::StatsWriter>();
  writer->set_file(file);
  l->station->add_io_handler(std::move(writer), "--stats");
  l->station->start_io({});
  core::SteadyClock clock;
  core::FrameStats stats(l->sim().frame_period_s());
  core::RunOptions opt;
  opt.duration_s = 6.0;  // 300 frames: 30 timed, agents due on every frame
  opt.realtime = false;
  const core::RunResult res = l->sim().run(opt, clock, stats);
  core::RunReport report;
  report.stats = stats.summarize();
  ASSERT_TRUE(l->station->finish_io(report).empty());
  ASSERT_EQ(res.frames, 300U);

  std::ifstream in(file);
  const auto j = nlohmann::json::parse(in);
  ASSERT_TRUE(j.contains("phases_ms")) << j.dump();
  const auto& p = j.at("phases_ms");
  const std::uint64_t every = p.at("sample_every").get<std::uint64_t>();
  ASSERT_GT(every, 0U);
  EXPECT_EQ(p.at("frames").get<std::uint64_t>(), 300U / every);
  const char* in_update[] = {"dynamics", "autopilot",        "agents_applied", "neighbour_index",
                             "prefetch", "snapshot_publish", "wait",           "other"};
  double sum = 0.0;
  for (const char* name : in_update) {
    ASSERT_TRUE(p.contains(name)) << name << " missing in " << p.dump();
    for (const char* key : {"mean", "p50", "p99"}) EXPECT_TRUE(p.at(name).contains(key));
    EXPECT_GE(p.at(name).at("mean").get<double>(), 0.0);
    sum += p.at(name).at("mean").get<double>();
  }
  for (const char* name : {"background", "handoff"}) EXPECT_TRUE(p.contains(name)) << name;
  // The flight model is most of a UAV's frame; the agents ran and so did their index.
  EXPECT_GT(p.at("dynamics").at("mean").get<double>(), p.at("autopilot").at("mean").get<double>());
  EXPECT_GT(p.at("neighbour_index").at("mean").get<double>(), 0.0);
  EXPECT_GT(p.at("background").at("mean").get<double>(), 0.0);

  double timed_update_ms = 0.0;
  std::size_t timed = 0;
  for (const core::FrameRecord& r : stats.records()) {
    if (r.frame % every != 0) continue;
    timed_update_ms += static_cast<double>(r.update_ns) / 1e6;
    ++timed;
  }
  ASSERT_EQ(timed, 300U / every);
  timed_update_ms /= static_cast<double>(timed);
  const double update_mean = p.at("update").at("mean").get<double>();
  EXPECT_NEAR(update_mean, timed_update_ms, 1e-6 * timed_update_ms);
  EXPECT_NEAR(sum, update_mean, 1e-6 * update_mean);
  std::cout << "phases_ms: " << p.dump() << "\n";
}

TEST(SwarmIo, AScenarioListsItsOwnOutputs) {
  const std::string dir = ::testing::TempDir();
  std::ostringstream text;
  text << "( Station\n"
          "  simulation: ( Simulation latitude: 39.0084648 longitude: -104.8887177 players: {\n"
          "    u1: ( UAV id: 1 initAlt: ( Feet 14000 ) dynamicsModel: ( FlightModel )\n"
          "          pilot: ( SimAP ) )\n"
          "    u2: ( UAV id: 2 initAlt: ( Feet 14100 ) initXPos: 500 dynamicsModel: ( FlightModel )"
          " pilot: ( SimAP ) ) } )\n"
          "  ioHandlers: {\n"
          "    ( TrajectoryWriter file: \""
       << dir << "/listed_tracks.csv\" rate: ( Hertz 5 ) )\n"
       << "    ( SummaryWriter file: \"" << dir << "/listed_summary.json\" print: false )\n"
       << "    ( FrameLogWriter file: \"" << dir << "/listed_frames.csv\" ) } )\n";
  auto l = core::load_scenario_text(text.str(), AERIE_SOURCE_DIR "/scenarios/listed.edl");
  ASSERT_TRUE(l->ok()) << l->messages();
  ASSERT_EQ(l->station->io_handlers().size(), 3U);
  l->sim().initialize(1);
  l->station->start_io(l->files());
  core::ManualClock clock;
  core::FrameStats stats(l->sim().frame_period_s());
  core::RunOptions opt;
  opt.duration_s = 2.0;
  opt.realtime = false;
  l->sim().run(opt, clock, stats);
  EXPECT_TRUE(l->station->finish_io({}).empty());

  auto lines = [](const std::string& file) {
    std::ifstream in(file);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
  };
  EXPECT_EQ(lines(dir + "/listed_tracks.csv"), 1U + 11U * 2U);  // t = 0, 0.2, ..., 2 s
  EXPECT_EQ(lines(dir + "/listed_frames.csv"), 1U + 100U);
  std::ifstream summary(dir + "/listed_summary.json");
  std::stringstream json;
  json << summary.rdbuf();
  EXPECT_NE(json.str().find("\"frames\": 101"), std::string::npos) << json.str();
}

// A system of a UAV's `systems` list that notes where its owner was when it ran: before the
// dynamics it sees the state of the previous frame, after them the new one.
class PhaseProbe final : public core::System {
 public:
  static void declare_slots(core::SlotTable<PhaseProbe>& t) {
    t.boolean("before", &PhaseProbe::before_, "run before the dynamics");
  }
  Phase tc_phase() const override { return before_ ? Phase::BeforeDynamics : Phase::AfterDynamics; }
  void update_tc(const core::FrameContext& /*ctx*/) override {
    seen_north_m.push_back(owner()->state().pos_ned_m.x);
  }
  std::vector<double> seen_north_m;

 private:
  bool before_ = false;
};
const core::Registration<PhaseProbe, core::System> kPhaseProbe{"TestPhaseProbe", "test"};

TEST(SwarmSystems, ASystemSaysWhetherItRunsBeforeOrAfterTheDynamics) {
  auto l = core::load_scenario_text(
      "( Simulation latitude: 39.0084648 longitude: -104.8887177 players: {\n"
      "  u1: ( UAV id: 1 initAlt: ( Feet 14000 ) dynamicsModel: ( FlightModel ) pilot: ( SimAP )\n"
      "        systems: { b: ( TestPhaseProbe before: true ) a: ( TestPhaseProbe ) } ) } )",
      "phase.edl");
  ASSERT_TRUE(l->ok()) << l->messages();
  l->sim().initialize(1);
  const auto& systems = l->sim().players()[0]->systems();
  PhaseProbe* before = nullptr;
  PhaseProbe* after = nullptr;
  for (core::System* s : systems) {
    if (auto* p = dynamic_cast<PhaseProbe*>(s)) (before == nullptr ? before : after) = p;
  }
  ASSERT_NE(before, nullptr);
  ASSERT_NE(after, nullptr);
  std::vector<double> published{l->sim().snapshot()[0].pos_ned_m.x};
  core::ManualClock clock;
  for (int k = 0; k < 5; ++k) {
    l->sim().step(clock);
    published.push_back(l->sim().snapshot()[0].pos_ned_m.x);
  }
  ASSERT_EQ(before->seen_north_m.size(), 5U);
  ASSERT_EQ(after->seen_north_m.size(), 5U);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(before->seen_north_m[k], published[k]) << "frame " << k + 1;     // k-1's state
    EXPECT_EQ(after->seen_north_m[k], published[k + 1]) << "frame " << k + 1;  // k's state
    EXPECT_NE(published[k], published[k + 1]);
  }
}

// What the vehicle interface reports for the Rascal trimmed level at 14,000 ft and 45 kt, in
// SI: checked against the 1976 standard atmosphere and the physics of level flight.
TEST(VehicleInterface, TrimmedLevelFlightInSIUnits) {
  auto l = core::load_scenario_text(
      "( Simulation latitude: 39.0084648 longitude: -104.8887177 players: {\n"
      "  u1: ( UAV id: 1 initAlt: ( Feet 14000 ) initHeading: ( Degrees 90 )\n"
      "        dynamicsModel: ( FlightModel ) pilot: ( SimAP ) ) } )",
      "vehicle.edl");
  ASSERT_TRUE(l->ok()) << l->messages();
  l->sim().initialize(1);  // the trimmed start, before SimAP's first (full-throttle) command
  auto* uav = dynamic_cast<UAV*>(l->sim().players()[0]);
  ASSERT_NE(uav, nullptr);
  const VehicleState& v = uav->dynamics()->vehicle_state();
  EXPECT_FALSE(v.failed);
  EXPECT_NEAR(v.altitude_msl_m, 4267.2, 1.0);
  EXPECT_NEAR(v.psi_rad, 1.5708, 0.01);           // east
  EXPECT_NEAR(v.true_airspeed_mps, 23.15, 0.05);  // 45 kt
  EXPECT_NEAR(v.velocity_ned_mps.y, 23.15, 0.1);
  EXPECT_NEAR(v.static_pressure_pa, 59530.0, 150.0);  // ISA at 4,267 m
  EXPECT_NEAR(v.air_temperature_k, 260.4, 0.3);
  EXPECT_NEAR(v.air_density_kg_m3, 0.7965, 0.005);
  // EAS = TAS sqrt(rho / rho0); q = rho V^2 / 2.
  EXPECT_NEAR(v.equivalent_airspeed_mps, 23.15 * std::sqrt(0.7965 / 1.225), 0.1);
  EXPECT_NEAR(v.dynamic_pressure_pa, 0.5 * v.air_density_kg_m3 * 23.15 * 23.15, 2.0);
  // Level, unaccelerated flight: the accelerometer reads one g up, tilted by the trim pitch
  // (x: g sin theta, z: -g cos theta in body axes).
  const double g = 9.80;
  EXPECT_GT(v.theta_rad, 0.0);
  EXPECT_NEAR(v.specific_force_body_mps2.x, g * std::sin(v.theta_rad), 0.1);
  EXPECT_NEAR(v.specific_force_body_mps2.z, -g * std::cos(v.theta_rad), 0.1);
  EXPECT_NEAR(v.specific_force_body_mps2.y, 0.0, 0.05);
  EXPECT_LT(norm(v.body_rates_rad_s), 1e-3);
}

}  // namespace
}  // namespace aerie::flight
