#include "aerie/core/clock.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <sstream>

#include "aerie/core/factory.hpp"
#include "aerie/core/io_handler.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/test/test_util.hpp"

namespace aerie::core {
namespace {

using std::chrono::milliseconds;
using Ms = milliseconds;

TEST(Pacer, OnTimeFramesWaitForTheirAbsoluteDeadline) {
  ManualClock clock(Ms(1000));
  Pacer pacer(clock, 50.0, true);
  pacer.start();
  EXPECT_EQ(pacer.begin_frame(1), Ms(0));  // frame 1 starts at once
  EXPECT_EQ(clock.now(), Ms(1000));
  clock.advance(Ms(5));  // 5 ms of work
  EXPECT_EQ(pacer.begin_frame(2), Ms(0));
  EXPECT_EQ(clock.now(), Ms(1020));  // slept until t0 + 20 ms, not 5 + 20
  clock.advance(Ms(19));
  EXPECT_EQ(pacer.begin_frame(3), Ms(0));
  EXPECT_EQ(clock.now(), Ms(1040));
  EXPECT_EQ(clock.sleeps(), 2U);
}

TEST(Pacer, NoDriftOverManyFrames) {
  ManualClock clock;
  Pacer pacer(clock, 60.0, true);  // 16.666... ms: rounding must not accumulate
  pacer.start();
  for (std::uint64_t k = 1; k <= 60000; ++k) pacer.begin_frame(k);
  EXPECT_EQ(clock.now(), std::chrono::nanoseconds(999'983'333'333));  // (60000-1)/60 s
}

TEST(Pacer, LateFrameIsNotSkippedAndTheScheduleRecovers) {
  // Thesis Figure 18, process B: the second update overruns, the third starts at once and
  // is short enough to bring the loop back on schedule.
  ManualClock clock;
  Pacer pacer(clock, 50.0, true);
  pacer.start();
  pacer.begin_frame(1);
  clock.advance(Ms(10));
  pacer.begin_frame(2);                     // at 20
  clock.advance(Ms(35));                    // ends at 55, 15 ms past its slot
  EXPECT_EQ(pacer.begin_frame(3), Ms(15));  // due at 40, starts at once at 55
  EXPECT_EQ(clock.now(), Ms(55));
  clock.advance(Ms(3));                    // ends at 58 < 60
  EXPECT_EQ(pacer.begin_frame(4), Ms(0));  // back on schedule
  EXPECT_EQ(clock.now(), Ms(60));
}

TEST(Pacer, FastModeNeverWaits) {
  ManualClock clock;
  Pacer pacer(clock, 50.0, false);
  pacer.start();
  for (std::uint64_t k = 1; k <= 10; ++k) EXPECT_EQ(pacer.begin_frame(k), Ms(0));
  EXPECT_EQ(clock.now(), Ms(0));
  EXPECT_EQ(clock.sleeps(), 0U);
}

// A player whose update "takes" a scripted time on the manual clock.
class Busy final : public Player {
 public:
  static std::vector<Ms>* script;
  static ManualClock* clock;

 protected:
  void update_tc(const FrameContext& ctx) override {
    clock->advance((*script)[ctx.frame - 1]);
    Player::update_tc(ctx);
  }
};
std::vector<Ms>* Busy::script = nullptr;
ManualClock* Busy::clock = nullptr;
const Registration<Busy, Player> kBusyType{"TestBusy", "test player"};

TEST(RunLoop, RecordsDurationsLagAndLateFramesFromTheInjectedClock) {
  std::vector<Ms> script = {Ms(5), Ms(30), Ms(12), Ms(3), Ms(20), Ms(21), Ms(1), Ms(1)};
  ManualClock clock;
  Busy::script = &script;
  Busy::clock = &clock;
  auto l = testing::load_text("( Simulation players: { a: ( TestBusy id: 1 ) } )");
  ASSERT_TRUE(l->station) << l->messages();
  Simulation& sim = l->sim();
  sim.initialize(0);
  FrameStats stats(sim.frame_period_s());
  RunOptions opt;
  opt.duration_s = 8 * 0.02;
  opt.realtime = true;
  const RunResult res = sim.run(opt, clock, stats);
  EXPECT_EQ(res.frames, 8U);
  ASSERT_EQ(stats.records().size(), 8U);
  // Starts: 0, 20, 50 (due 40), 62 (due 60), 80, 100, 121 (due 120), 140. Frame 5 ends
  // exactly at its deadline (100), which is on time.
  const std::vector<std::int64_t> lag_ms = {0, 0, 10, 2, 0, 0, 1, 0};
  const std::vector<bool> late = {false, true, true, false, false, true, false, false};
  for (std::size_t i = 0; i < 8; ++i) {
    const auto& r = stats.records()[i];
    EXPECT_EQ(r.frame, i + 1);
    EXPECT_EQ(r.update_ns, std::chrono::nanoseconds(script[i]).count()) << i;
    EXPECT_EQ(r.lag_ns, lag_ms[i] * 1'000'000) << i;
    EXPECT_EQ(r.late, late[i]) << i;
  }
  const StatsSummary s = stats.summarize();
  EXPECT_DOUBLE_EQ(s.p_rt_percent, 75.0);  // 30 and 21 ms exceed 20 ms; exactly 20 is on time
  EXPECT_EQ(s.late_frames, 3U);
  EXPECT_DOUBLE_EQ(s.max_lag_ms, 10.0);
  EXPECT_EQ(clock.now(), Ms(141));
}

TEST(RunLoop, StopFlagEndsAtAFrameBoundary) {
  std::vector<Ms> script(100, Ms(1));
  ManualClock clock;
  Busy::script = &script;
  Busy::clock = &clock;
  auto l = testing::load_text("( Simulation players: { a: ( TestBusy id: 1 ) } )");
  Simulation& sim = l->sim();
  sim.initialize(0);
  std::atomic<bool> stop{false};
  // An I/O handler's input stamped for frame 7 raises the flag at the start of frame 7.
  struct StopAt final : IoHandler {
    std::atomic<bool>* flag = nullptr;
    Delivery delivery() const override { return Delivery::Every; }
    void open(const Simulation& /*sim*/) override {
      post({7, [f = flag](Simulation& /*s*/) { f->store(true); }});
    }
    void on_snapshot(const Snapshot& /*s*/, const FrameRecord& /*r*/) override {}
  } handler;
  handler.flag = &stop;
  IoHub hub({&handler}, {});
  hub.start(sim);
  sim.attach_io(&hub);
  FrameStats stats(sim.frame_period_s());
  RunOptions opt;
  opt.duration_s = 0;  // until stopped
  opt.realtime = false;
  opt.stop = &stop;
  const RunResult res = sim.run(opt, clock, stats);
  EXPECT_TRUE(res.interrupted);
  EXPECT_EQ(res.frames, 7U);
  EXPECT_EQ(stats.records().size(), 7U);
  EXPECT_EQ(sim.frame(), 7U);
  sim.attach_io(nullptr);
  EXPECT_TRUE(hub.finish({}).empty());
  EXPECT_EQ(handler.delivered(), 7U);
}

}  // namespace
}  // namespace aerie::core
