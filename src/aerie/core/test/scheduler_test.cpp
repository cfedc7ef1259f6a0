#include "aerie/core/scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>
#include <thread>

#include "aerie/base/random.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/test/test_util.hpp"

namespace aerie::core {
namespace {

// A player that steers toward the centroid of the others as seen in the previous snapshot,
// plus noise from its own random stream: any read of live state or dependence on thread
// order would show up as a difference between runs.
class Flocker final : public Player {
 protected:
  void update_tc(const FrameContext& ctx) override {
    update_systems_tc(ctx);
    Vec3 centre{};
    std::size_t n = 0;
    for (const PlayerState& other : ctx.previous.players()) {
      if (other.id == id()) continue;
      centre += other.pos_ned_m;
      ++n;
    }
    PlayerState& s = state();
    if (n > 0) {
      const Vec3 to = centre / static_cast<double>(n) - s.pos_ned_m;
      s.vel_ned_mps += to * (0.01 * ctx.dt_s);
    }
    s.vel_ned_mps.x += 0.1 * rng_.normal();
    s.vel_ned_mps += nudge_mps;
    nudge_mps = {};
    integrate_constant_velocity(ctx.dt_s);
  }

 public:
  void reset(Simulation& sim, std::size_t index, std::uint16_t type_index) override {
    Player::reset(sim, index, type_index);
    rng_ = Random(sim.seed(), id());
  }
  Vec3 nudge_mps{};

 private:
  Random rng_{0};
};
const Registration<Flocker, Player> kFlockerType{"TestFlocker", "test player"};

// A background system: at its rate it looks at the snapshot and stages a nudge for its owner
// toward the nearest other player; it also logs when it ran and what it saw.
class Nudger final : public System {
 public:
  static void declare_slots(SlotTable<Nudger>& t) {
    t.frequency("rate", &Nudger::rate_hz, "background rate");
    t.time("firstRunWithin", &Nudger::first_run_s, "early first run");
  }
  double background_rate_hz() const override { return rate_hz; }
  double background_first_run_within_s() const override { return first_run_s; }
  void update_data(const FrameContext& ctx) override {
    ran_frames.push_back(ctx.frame);
    seen_frames.push_back(ctx.previous.frame());
    const PlayerState& me = ctx.previous[owner()->index()];
    double best = 1e300;
    Vec3 best_d{};
    for (const PlayerState& o : ctx.previous.players()) {
      if (o.id == me.id) continue;
      const Vec3 d = o.pos_ned_m - me.pos_ned_m;
      if (norm(d) < best) {
        best = norm(d);
        best_d = d;
      }
    }
    staged_ = best_d * 1e-4;
    staged_frame_ = ctx.frame;
  }
  void apply_staged(const FrameContext& ctx) override {
    applied.emplace_back(staged_frame_, ctx.frame);
    static_cast<Flocker*>(owner())->nudge_mps = staged_;
  }
  double rate_hz = 0.0;
  double first_run_s = 0.0;
  std::vector<std::uint64_t> ran_frames;
  std::vector<std::uint64_t> seen_frames;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> applied;  // (ran at, applied at)

 private:
  Vec3 staged_{};
  std::uint64_t staged_frame_ = 0;
};
const Registration<Nudger, System> kNudgerType{"TestNudger", "test system"};

std::string flock_scenario(int players, double bg_rate_hz, double first_run_s = 0.0) {
  std::ostringstream s;
  s << "( Simulation latitude: 39 longitude: -105 players: {\n";
  for (int i = 1; i <= players; ++i) {
    s << "  p" << i << ": ( TestFlocker id: " << i * 3 << " initXPos: " << (i * 37) % 1000
      << " initYPos: " << (i * 53) % 800 << " initAlt: " << 1000 + i
      << " initHeading: " << (i * 11) % 360 << " initVelocity: 20";
    if (bg_rate_hz > 0) {
      s << " systems: { n: ( TestNudger rate: " << bg_rate_hz << " firstRunWithin: " << first_run_s
        << " ) }";
    }
    s << " )\n";
  }
  s << "} )\n";
  return s.str();
}

// Runs the scenario and returns every snapshot as raw bytes.
std::vector<std::string> run_flock(unsigned tc, unsigned bg, int frames, double bg_rate_hz,
                                   std::set<std::uint16_t>* workers = nullptr) {
  auto l = testing::load_text(flock_scenario(64, bg_rate_hz));
  EXPECT_TRUE(l->station) << l->messages();
  if (!l->station) return {};
  Simulation& sim = l->sim();
  sim.set_threads(tc, bg);
  sim.initialize(1234);
  ManualClock clock;
  std::vector<std::string> out;
  for (int k = 0; k < frames; ++k) {
    sim.step(clock);
    const auto players = sim.snapshot().players();
    out.emplace_back(reinterpret_cast<const char*>(players.data()),
                     players.size() * sizeof(PlayerState));
    if (workers != nullptr) {
      for (auto w : sim.scheduler().worker_of_player()) workers->insert(w);
    }
  }
  return out;
}

TEST(Scheduler, BitIdenticalForAnyNumberOfThreads) {
  const auto reference = run_flock(1, 0, 120, 10.0);
  ASSERT_EQ(reference.size(), 120U);
  // The flock really moves and interacts (so the comparison is not of constants).
  EXPECT_NE(reference.front(), reference.back());
  for (auto [tc, bg] : {std::pair{2U, 0U}, std::pair{8U, 0U}, std::pair{1U, 1U}, std::pair{2U, 3U},
                        std::pair{8U, 2U}}) {
    const auto other = run_flock(tc, bg, 120, 10.0);
    ASSERT_EQ(other.size(), reference.size());
    for (std::size_t k = 0; k < reference.size(); ++k) {
      ASSERT_EQ(std::memcmp(other[k].data(), reference[k].data(), reference[k].size()), 0)
          << "snapshot of frame " << k + 1 << " differs with " << tc << " TC and " << bg
          << " BG threads";
    }
  }
}

// Without numTcThreads or set_threads the worker count follows the number of players (after
// generators expand); either of them decides instead.
TEST(Scheduler, ThreadCountIsChosenFromThePlayersUnlessGiven) {
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  EXPECT_EQ(Simulation::auto_tc_threads(1), 1U);
  EXPECT_EQ(Simulation::auto_tc_threads(Simulation::kPlayersPerWorker - 1), 1U);
  EXPECT_EQ(Simulation::auto_tc_threads(Simulation::kPlayersPerWorker), std::min(cores, 2U));
  EXPECT_EQ(Simulation::auto_tc_threads(100'000), cores);

  auto small = testing::load_text(flock_scenario(64, 0.0));
  ASSERT_TRUE(small->station) << small->messages();
  small->sim().initialize(1);
  EXPECT_TRUE(small->sim().tc_threads_auto());
  EXPECT_EQ(small->sim().tc_threads(), 1U);
  EXPECT_EQ(small->sim().scheduler().tc_threads(), 1U);

  const auto players = static_cast<int>(Simulation::kPlayersPerWorker);
  auto large = testing::load_text(flock_scenario(players, 0.0));
  ASSERT_TRUE(large->station) << large->messages();
  large->sim().initialize(1);
  EXPECT_TRUE(large->sim().tc_threads_auto());
  EXPECT_EQ(large->sim().scheduler().tc_threads(), std::min(cores, 2U));

  auto given = testing::load_text(
      "( Simulation numTcThreads: 3 players: { ( TestFlocker id: 1 initAlt: 100 ) } )");
  ASSERT_TRUE(given->station) << given->messages();
  given->sim().set_threads(0, 0);  // 0 keeps the scenario's
  given->sim().initialize(1);
  EXPECT_FALSE(given->sim().tc_threads_auto());
  EXPECT_EQ(given->sim().scheduler().tc_threads(), 3U);

  auto overridden = testing::load_text(flock_scenario(64, 0.0));
  ASSERT_TRUE(overridden->station) << overridden->messages();
  overridden->sim().set_threads(2, 0);
  overridden->sim().initialize(1);
  EXPECT_FALSE(overridden->sim().tc_threads_auto());
  EXPECT_EQ(overridden->sim().scheduler().tc_threads(), 2U);
}

TEST(Scheduler, SeveralWorkersRunPlayers) {
  std::set<std::uint16_t> workers;
  run_flock(8, 0, 3, 0.0, &workers);
  EXPECT_EQ(workers, (std::set<std::uint16_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  workers.clear();
  run_flock(2, 0, 3, 0.0, &workers);
  EXPECT_EQ(workers, (std::set<std::uint16_t>{0, 1}));
}

TEST(Scheduler, SeedChangesTheRun) {
  auto a = run_flock(1, 0, 5, 0.0);
  auto l = testing::load_text(flock_scenario(64, 0.0));
  Simulation& sim = l->sim();
  sim.initialize(999);
  ManualClock clock;
  for (int k = 0; k < 5; ++k) sim.step(clock);
  const auto p = sim.snapshot().players();
  EXPECT_NE(std::memcmp(p.data(), a.back().data(), a.back().size()), 0);
}

TEST(Scheduler, BackgroundPeriodPhaseAndOneFrameDelay) {
  for (unsigned bg : {0U, 2U}) {
    auto l = testing::load_text(flock_scenario(10, 10.0));  // 50 Hz / 10 Hz: period 5
    Simulation& sim = l->sim();
    sim.set_threads(2, bg);
    sim.initialize(1);
    ManualClock clock;
    for (int k = 0; k < 20; ++k) sim.step(clock);
    sim.step(clock);  // frame 21 applies what frame 20 staged
    sim.finish_background();
    std::vector<std::size_t> per_frame(22, 0);
    for (std::size_t i = 0; i < sim.players().size(); ++i) {
      auto* n = static_cast<Nudger*>(sim.players()[i]->systems().at(0));
      ASSERT_FALSE(n->ran_frames.empty());
      for (std::size_t j = 0; j < n->ran_frames.size(); ++j) {
        const std::uint64_t k = n->ran_frames[j];
        EXPECT_EQ(k % 5, i % 5) << "phase is the player index mod the period";
        EXPECT_EQ(n->seen_frames[j], k - 1) << "background work at k reads snapshot k-1";
        ++per_frame[k];
      }
      for (const auto& [ran, applied] : n->applied) EXPECT_EQ(applied, ran + 1);
    }
    for (std::size_t k = 1; k <= 21; ++k) EXPECT_EQ(per_frame[k], 2U) << "frame " << k;
  }
}

TEST(Scheduler, EarlyFirstRunWithinItsWindowThenTheRegularPhase) {
  for (unsigned bg : {0U, 2U}) {
    // 1 Hz at 50 Hz: period 50; a first run within 0.2 s: the first 10 frames.
    auto l = testing::load_text(flock_scenario(64, 1.0, 0.2));
    Simulation& sim = l->sim();
    sim.set_threads(2, bg);
    sim.initialize(1);
    ManualClock clock;
    for (int k = 0; k < 120; ++k) sim.step(clock);
    sim.finish_background();
    std::vector<std::size_t> first_per_frame(11, 0);
    for (std::size_t i = 0; i < sim.players().size(); ++i) {
      auto* n = static_cast<Nudger*>(sim.players()[i]->systems().at(0));
      ASSERT_GE(n->ran_frames.size(), 3U) << "player " << i;
      const std::uint64_t first = n->ran_frames[0];
      ASSERT_LE(first, 10U) << "player " << i;
      ++first_per_frame[first];
      const std::uint64_t phase_first = i % 50 == 0 ? 50 : i % 50;
      // Early at 1 + (index mod 10) when the phase comes later, else at the phase; then the
      // phase, every 50 frames, never twice in a frame.
      EXPECT_EQ(first, phase_first <= 10 ? phase_first : 1 + i % 10) << "player " << i;
      for (std::size_t j = 1; j < n->ran_frames.size(); ++j) {
        EXPECT_EQ(n->ran_frames[j] % 50, i % 50) << "player " << i;
        EXPECT_GT(n->ran_frames[j], n->ran_frames[j - 1]);
      }
      for (std::size_t j = 0; j < n->ran_frames.size(); ++j) {
        EXPECT_EQ(n->seen_frames[j], n->ran_frames[j] - 1) << "reads snapshot k-1";
      }
      for (const auto& [ran, applied] : n->applied) EXPECT_EQ(applied, ran + 1);
    }
    // Staggered: 64 over 10 frames, at most ceil(64 / 10) + 2 (the phases) in any of them.
    for (std::size_t k = 1; k <= 10; ++k) {
      EXPECT_GE(first_per_frame[k], 1U) << "frame " << k;
      EXPECT_LE(first_per_frame[k], 9U) << "frame " << k;
    }
  }
}

TEST(Scheduler, BackgroundFasterThanTheFrameRateRunsEveryFrame) {
  auto l = testing::load_text(flock_scenario(3, 200.0));
  Simulation& sim = l->sim();
  sim.initialize(1);
  ManualClock clock;
  for (int k = 0; k < 4; ++k) sim.step(clock);
  auto* n = static_cast<Nudger*>(sim.players()[0]->systems().at(0));
  EXPECT_EQ(n->ran_frames, (std::vector<std::uint64_t>{1, 2, 3, 4}));
}

TEST(WorkerPool, RunsEveryWorkerOncePerLaunch) {
  WorkerPool pool(3, 1);
  std::array<std::atomic<int>, 4> hits{};
  auto job = [](void* ctx, unsigned w) {
    (*static_cast<std::array<std::atomic<int>, 4>*>(ctx))[w].fetch_add(1);
  };
  for (int i = 0; i < 1000; ++i) {
    pool.launch(job, &hits);
    job(&hits, 0);
    pool.wait();
  }
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1000);
}

}  // namespace
}  // namespace aerie::core
