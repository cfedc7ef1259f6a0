#include "aerie/core/scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>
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
    frames_run.push_back(ctx.frame);
  }

 public:
  void reset(Simulation& sim, std::size_t index, std::uint16_t type_index) override {
    Player::reset(sim, index, type_index);
    rng_ = Random(sim.seed(), id());
  }
  Vec3 nudge_mps{};
  std::vector<std::uint64_t> frames_run;  // every frame whose update_tc ran, in order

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

// A time-critical system that must stay on its worker (as the HIL lockstep stage's UAVs):
// it records the worker that ran it each frame.
class Pinned final : public System {
 public:
  static void declare_slots(SlotTable<Pinned>& /*t*/) {}
  bool needs_fixed_tc_worker() const override { return true; }
  void update_tc(const FrameContext& ctx) override { workers.push_back(ctx.worker); }
  std::vector<unsigned> workers;
};
const Registration<Pinned, System> kPinnedType{"TestPinned", "test system"};

// `pinned`: the index of a player that also carries a TestPinned system (-1: none).
std::string flock_scenario(int players, double bg_rate_hz, double first_run_s = 0.0,
                           int pinned = -1) {
  std::ostringstream s;
  s << "( Simulation latitude: 39 longitude: -105 players: {\n";
  for (int i = 1; i <= players; ++i) {
    s << "  p" << i << ": ( TestFlocker id: " << i * 3 << " initXPos: " << (i * 37) % 1000
      << " initYPos: " << (i * 53) % 800 << " initAlt: " << 1000 + i
      << " initHeading: " << (i * 11) % 360 << " initVelocity: 20";
    if (bg_rate_hz > 0 || i - 1 == pinned) {
      s << " systems: {";
      if (bg_rate_hz > 0) {
        s << " n: ( TestNudger rate: " << bg_rate_hz << " firstRunWithin: " << first_run_s << " )";
      }
      if (i - 1 == pinned) s << " pin: ( TestPinned )";
      s << " }";
    }
    s << " )\n";
  }
  s << "} )\n";
  return s.str();
}

// How run_flock sets up its scheduler, and what it saw.
struct FlockRun {
  std::size_t claim_chunk = FrameScheduler::kClaimChunk;  // 0: the fixed split
  unsigned late_worker = 0;                               // 0: none is late
  std::chrono::microseconds lateness{0};
  int pinned = -1;  // index of a player that needs a fixed worker (-1: none)
  std::set<std::uint16_t>* workers = nullptr;  // every worker that ran a player
  // By frame: how many players each worker ran.
  std::vector<std::vector<std::size_t>>* per_worker = nullptr;
  // By frame: the worker of each player.
  std::vector<std::vector<std::uint16_t>>* worker_of_player = nullptr;
  bool fixed_split = false;  // what the scheduler ran (after the first frame)
};

// Runs the scenario and returns every snapshot as raw bytes; checks that every player ran
// exactly once a frame, in frame order.
std::vector<std::string> run_flock(unsigned tc, unsigned bg, int frames, double bg_rate_hz,
                                   FlockRun* run = nullptr) {
  FlockRun defaults;
  FlockRun& r = run != nullptr ? *run : defaults;
  auto l = testing::load_text(flock_scenario(64, bg_rate_hz, 0.0, r.pinned));
  EXPECT_TRUE(l->station) << l->messages();
  if (!l->station) return {};
  Simulation& sim = l->sim();
  sim.set_threads(tc, bg);
  sim.initialize(1234);
  FrameScheduler& scheduler = sim.scheduler();
  scheduler.set_claim_chunk(r.claim_chunk);
  if (r.late_worker > 0) scheduler.set_tc_start_delay(r.late_worker, r.lateness);
  ManualClock clock;
  std::vector<std::string> out;
  for (int k = 0; k < frames; ++k) {
    sim.step(clock);
    const auto players = sim.snapshot().players();
    out.emplace_back(reinterpret_cast<const char*>(players.data()),
                     players.size() * sizeof(PlayerState));
    const std::vector<std::uint16_t>& ran_on = scheduler.worker_of_player();
    if (r.workers != nullptr) r.workers->insert(ran_on.begin(), ran_on.end());
    if (r.per_worker != nullptr) {
      std::vector<std::size_t> counts(tc, 0);
      for (auto w : ran_on) ++counts.at(w);
      r.per_worker->push_back(counts);
    }
    if (r.worker_of_player != nullptr) r.worker_of_player->push_back(ran_on);
  }
  r.fixed_split = scheduler.fixed_split();
  std::vector<std::uint64_t> every_frame(static_cast<std::size_t>(frames));
  std::iota(every_frame.begin(), every_frame.end(), 1);
  for (const Player* p : sim.players()) {
    EXPECT_EQ(static_cast<const Flocker*>(p)->frames_run, every_frame)
        << "player " << p->index() << " did not run exactly once in each frame";
  }
  return out;
}

void expect_same_snapshots(const std::vector<std::string>& reference,
                           const std::vector<std::string>& other, const std::string& what) {
  ASSERT_EQ(other.size(), reference.size()) << what;
  for (std::size_t k = 0; k < reference.size(); ++k) {
    ASSERT_EQ(std::memcmp(other[k].data(), reference[k].data(), reference[k].size()), 0)
        << "snapshot of frame " << k + 1 << " differs: " << what;
  }
}

TEST(Scheduler, BitIdenticalForAnyNumberOfThreads) {
  const auto reference = run_flock(1, 0, 120, 10.0);
  ASSERT_EQ(reference.size(), 120U);
  // The flock really moves and interacts (so the comparison is not of constants).
  EXPECT_NE(reference.front(), reference.back());
  for (auto [tc, bg] : {std::pair{2U, 0U}, std::pair{8U, 0U}, std::pair{1U, 1U}, std::pair{2U, 3U},
                        std::pair{8U, 2U}}) {
    const auto other = run_flock(tc, bg, 120, 10.0);
    expect_same_snapshots(reference, other,
                          std::to_string(tc) + " TC and " + std::to_string(bg) + " BG threads");
  }
}

// The workers claim players in chunks from a counter: with a worker that starts every frame
// 3 ms late (a thread woken late, its core busy), chunks of 1 to 64 players and 2 to 4 workers,
// the snapshots are bit-identical to one worker's, every player runs exactly once a frame
// (run_flock checks), and the others do the late worker's share.
TEST(Scheduler, ClaimingIsBitIdenticalWithAVeryLateWorker) {
  const auto reference = run_flock(1, 0, 60, 10.0);
  ASSERT_EQ(reference.size(), 60U);
  for (const auto& [tc, chunk] : std::vector<std::pair<unsigned, std::size_t>>{
           {2, 1}, {2, FrameScheduler::kClaimChunk}, {3, 5}, {4, 64}}) {
    std::vector<std::vector<std::size_t>> per_worker;
    FlockRun run;
    run.claim_chunk = chunk;
    run.late_worker = 1;
    run.lateness = std::chrono::microseconds{3000};
    run.per_worker = &per_worker;
    const auto other = run_flock(tc, 0, 60, 10.0, &run);
    const std::string what = std::to_string(tc) + " workers claiming " + std::to_string(chunk) +
                             " at a time, worker 1 late";
    EXPECT_FALSE(run.fixed_split) << what;
    expect_same_snapshots(reference, other, what);
    // A frame of 64 flockers takes microseconds: the late worker's fixed share (64 / tc) went
    // to the others in most frames. (Not in all: the machine may stall the others as long.)
    const std::size_t fixed_share = 64 / tc;
    const auto fewer = std::count_if(per_worker.begin(), per_worker.end(),
                                     [&](const auto& c) { return c[1] < fixed_share; });
    EXPECT_GT(fewer, 30) << what << ": the late worker ran its fixed share in most frames";
  }
}

// Claiming without a late worker, and with background threads alongside: still identical.
TEST(Scheduler, ClaimingIsBitIdenticalAlongsideBackgroundThreads) {
  const auto reference = run_flock(1, 0, 60, 10.0);
  for (const auto& [tc, bg] : {std::pair{2U, 1U}, std::pair{3U, 2U}}) {
    FlockRun run;
    run.claim_chunk = 3;
    const auto other = run_flock(tc, bg, 60, 10.0, &run);
    expect_same_snapshots(
        reference, other,
        std::to_string(tc) + " TC claiming 3 at a time and " + std::to_string(bg) + " BG threads");
  }
}

// A player that declares needs_fixed_tc_worker (as the HIL lockstep stage's UAVs) keeps the
// fixed split for the whole pass: worker w runs players [64 w / N, 64 (w + 1) / N) every
// frame, late worker or not, and the results are the same.
TEST(Scheduler, AFixedWorkerPlayerKeepsTheFixedSplit) {
  const auto reference = run_flock(1, 0, 40, 10.0);
  for (unsigned tc : {2U, 3U}) {
    std::vector<std::vector<std::uint16_t>> worker_of_player;
    FlockRun run;
    run.pinned = 40;
    run.late_worker = 1;
    run.lateness = std::chrono::microseconds{2000};
    run.worker_of_player = &worker_of_player;
    const auto other = run_flock(tc, 0, 40, 10.0, &run);
    EXPECT_TRUE(run.fixed_split);
    expect_same_snapshots(reference, other, std::to_string(tc) + " workers, a pinned player");
    ASSERT_EQ(worker_of_player.size(), 40U);
    for (std::size_t k = 0; k < worker_of_player.size(); ++k) {
      for (unsigned w = 0; w < tc; ++w) {
        for (std::size_t i = 64 * w / tc; i < 64 * (w + 1) / tc; ++i) {
          ASSERT_EQ(worker_of_player[k][i], w)
              << "frame " << k + 1 << ", player " << i << ", " << tc << " workers";
        }
      }
    }
  }
  // The same scenario without the pinned player claims.
  FlockRun claiming;
  run_flock(2, 0, 2, 10.0, &claiming);
  EXPECT_FALSE(claiming.fixed_split);
}

TEST(Scheduler, APinnedSystemSeesTheSameWorkerEveryFrame) {
  auto l = testing::load_text(flock_scenario(64, 0.0, 0.0, 50));
  ASSERT_TRUE(l->station) << l->messages();
  Simulation& sim = l->sim();
  sim.set_threads(2, 0);
  sim.initialize(1);
  EXPECT_TRUE(sim.players()[50]->needs_fixed_tc_worker());
  EXPECT_FALSE(sim.players()[49]->needs_fixed_tc_worker());
  sim.scheduler().set_tc_start_delay(1, std::chrono::microseconds{1000});
  ManualClock clock;
  for (int k = 0; k < 20; ++k) sim.step(clock);
  EXPECT_EQ(sim.scheduler().fixed_worker_players(), 1U);
  auto* pin = static_cast<Pinned*>(sim.players()[50]->systems().at(0));
  EXPECT_EQ(pin->workers, std::vector<unsigned>(20, 1U));  // 50 of 64 is in worker 1's half
}

TEST(Scheduler, StartDelayOfAWorkerThatDoesNotExistIsRefused) {
  auto l = testing::load_text(flock_scenario(4, 0.0));
  ASSERT_TRUE(l->station) << l->messages();
  l->sim().set_threads(2, 0);
  l->sim().initialize(1);
  EXPECT_THROW(l->sim().scheduler().set_tc_start_delay(2, std::chrono::microseconds{1}),
               std::out_of_range);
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

// The fixed split gives every worker its share; claiming lets any of them run any player
// (with 64 players in chunks of 32, a worker that comes late may run none).
TEST(Scheduler, SeveralWorkersRunPlayers) {
  std::set<std::uint16_t> workers;
  FlockRun fixed;
  fixed.claim_chunk = 0;
  fixed.workers = &workers;
  run_flock(8, 0, 3, 0.0, &fixed);
  EXPECT_TRUE(fixed.fixed_split);
  EXPECT_EQ(workers, (std::set<std::uint16_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  workers.clear();
  fixed.claim_chunk = 0;
  run_flock(2, 0, 3, 0.0, &fixed);
  EXPECT_EQ(workers, (std::set<std::uint16_t>{0, 1}));
  workers.clear();
  FlockRun claiming;
  claiming.workers = &workers;
  run_flock(8, 0, 3, 0.0, &claiming);
  ASSERT_FALSE(workers.empty());
  EXPECT_LT(*workers.rbegin(), 8U);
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

// A player whose step has three stages that depend on one another (a velocity from the
// previous snapshot, the move, a heading from the new velocity and position): run out of
// order, or a stage skipped or run twice, the state would differ. It logs (index, stage) of
// every stage it runs in g_stage_log, when set (one worker only).
using StageLog = std::vector<std::pair<std::size_t, unsigned>>;
StageLog* g_stage_log = nullptr;
class Staged final : public Player {
 protected:
  unsigned update_tc_stages() const override { return 3; }
  void update_tc(const FrameContext& ctx) override {
    for (unsigned stage = 0; stage < 3; ++stage) update_tc_stage(ctx, stage);
  }
  void update_tc_stage(const FrameContext& ctx, unsigned stage) override {
    if (g_stage_log != nullptr) g_stage_log->emplace_back(index(), stage);
    PlayerState& s = state();
    if (stage == 0) {
      const PlayerState& before = ctx.previous[(index() + 1) % ctx.previous.size()];
      s.vel_ned_mps += (before.pos_ned_m - s.pos_ned_m) * (0.02 * ctx.dt_s);
    } else if (stage == 1) {
      integrate_constant_velocity(ctx.dt_s);
    } else {
      s.psi_rad = std::atan2(s.vel_ned_mps.y, s.vel_ned_mps.x) + 1e-6 * s.pos_ned_m.x;
    }
  }
};
const Registration<Staged, Player> kStagedType{"TestStaged", "test player"};

// 10 players, TestStaged and TestFlocker (one stage) in turn; `staged` as set_staged.
std::vector<std::string> run_staged(unsigned tc, std::size_t claim_chunk, bool staged, int frames) {
  std::ostringstream text;
  text << "( Simulation latitude: 39 longitude: -105 players: {\n";
  for (int i = 1; i <= 10; ++i) {
    text << "  ( " << (i % 2 == 1 ? "TestStaged" : "TestFlocker") << " id: " << i
         << " initXPos: " << (i * 37) % 300 << " initYPos: " << (i * 53) % 200
         << " initAlt: " << 1000 + i << " initHeading: " << i * 29 << " initVelocity: 20 )\n";
  }
  text << "} )\n";
  auto l = testing::load_text(text.str());
  EXPECT_TRUE(l->station) << l->messages();
  if (!l->station) return {};
  Simulation& sim = l->sim();
  sim.set_threads(tc, 0);
  sim.initialize(99);
  sim.scheduler().set_claim_chunk(claim_chunk);
  sim.scheduler().set_staged(staged);
  EXPECT_EQ(sim.players()[0]->tc_stages(), 3U);
  EXPECT_EQ(sim.players()[1]->tc_stages(), 1U);
  ManualClock clock;
  std::vector<std::string> out;
  for (int k = 0; k < frames; ++k) {
    sim.step(clock);
    const auto players = sim.snapshot().players();
    for (const PlayerState& p : players) EXPECT_EQ(p.time_s, sim.snapshot().time_s());
    out.emplace_back(reinterpret_cast<const char*>(players.data()),
                     players.size() * sizeof(PlayerState));
  }
  return out;
}

// One worker with chunks of 4 runs players 0-3 stage by stage (stage 0 of the three staged
// players among them, then stage 1, then stage 2), then 4-7, then 8-9; unstaged, each player's
// stages follow one another. The snapshots are the same both ways and with 2 or 3 workers
// claiming 3 at a time or splitting the players (claim chunk 0: blocks of kClaimChunk).
TEST(Scheduler, StagesRunChunkByChunkAndGiveTheSameSnapshots) {
  StageLog log;
  g_stage_log = &log;
  const auto reference = run_staged(1, 4, false, 1);
  EXPECT_EQ(log, (StageLog{{0, 0},
                           {0, 1},
                           {0, 2},
                           {2, 0},
                           {2, 1},
                           {2, 2},
                           {4, 0},
                           {4, 1},
                           {4, 2},
                           {6, 0},
                           {6, 1},
                           {6, 2},
                           {8, 0},
                           {8, 1},
                           {8, 2}}));
  log.clear();
  expect_same_snapshots(reference, run_staged(1, 4, true, 1), "staged, 1 worker");
  EXPECT_EQ(log, (StageLog{{0, 0},
                           {2, 0},
                           {0, 1},
                           {2, 1},
                           {0, 2},
                           {2, 2},
                           {4, 0},
                           {6, 0},
                           {4, 1},
                           {6, 1},
                           {4, 2},
                           {6, 2},
                           {8, 0},
                           {8, 1},
                           {8, 2}}));
  g_stage_log = nullptr;

  const auto unstaged = run_staged(1, 4, false, 80);
  ASSERT_EQ(unstaged.size(), 80U);
  EXPECT_NE(unstaged.front(), unstaged.back());
  for (const auto& [tc, chunk] :
       std::vector<std::pair<unsigned, std::size_t>>{{1, 4}, {1, 0}, {2, 3}, {3, 3}, {2, 0}}) {
    expect_same_snapshots(unstaged, run_staged(tc, chunk, true, 80),
                          "staged, " + std::to_string(tc) + " workers claiming " +
                              std::to_string(chunk) + " at a time");
  }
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
