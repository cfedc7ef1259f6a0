#include "aerie/view/playback.hpp"

#include <gtest/gtest.h>

namespace aerie::view {
namespace {

using Clock = Playback::Clock;
using std::chrono::milliseconds;

Control control(Control::Kind kind) {
  Control c;
  c.kind = kind;
  return c;
}

TEST(Playback, AdvancesAtItsSpeed) {
  const Clock::time_point t0{};
  Playback p(10.0, 70.0, 0.02, true, t0);
  EXPECT_DOUBLE_EQ(p.state(t0 + milliseconds(2000)).time_s, 12.0);
  Control fast = control(Control::Kind::Speed);
  fast.speed = 4.0;
  p.apply(fast, t0 + milliseconds(2000));
  EXPECT_DOUBLE_EQ(p.state(t0 + milliseconds(3000)).time_s, 16.0);  // 1 s at 4x
  fast.speed = 0.25;
  p.apply(fast, t0 + milliseconds(3000));
  EXPECT_DOUBLE_EQ(p.state(t0 + milliseconds(7000)).time_s, 17.0);  // 4 s at 0.25x
}

TEST(Playback, PausesSeeksAndSteps) {
  const Clock::time_point t0{};
  Playback p(0.0, 60.0, 0.1, true, t0);
  p.apply(control(Control::Kind::Pause), t0 + milliseconds(1500));
  EXPECT_DOUBLE_EQ(p.state(t0 + milliseconds(9000)).time_s, 1.5);
  EXPECT_FALSE(p.state(t0 + milliseconds(9000)).playing);
  Control step = control(Control::Kind::Step);
  step.frames = 3;
  p.apply(step, t0 + milliseconds(9000));
  EXPECT_NEAR(p.state(t0 + milliseconds(9500)).time_s, 1.8, 1e-9);
  step.frames = -1;
  p.apply(step, t0 + milliseconds(9500));
  EXPECT_NEAR(p.state(t0 + milliseconds(9500)).time_s, 1.7, 1e-9);
  Control seek = control(Control::Kind::Seek);
  seek.time_s = 99.0;
  const std::string reply = p.apply(seek, t0 + milliseconds(10000));
  EXPECT_DOUBLE_EQ(p.state(t0 + milliseconds(10000)).time_s, 60.0);
  EXPECT_EQ(
      reply,
      R"({"end_s":60.0,"playing":false,"speed":1.0,"start_s":0.0,"time_s":60.0,"type":"playback"})");
  seek.time_s = -5.0;
  p.apply(seek, t0 + milliseconds(10000));
  EXPECT_DOUBLE_EQ(p.state(t0 + milliseconds(10000)).time_s, 0.0);
}

TEST(Playback, StopsAtTheEndAndPlaysAgainFromTheStart) {
  const Clock::time_point t0{};
  Playback p(0.0, 5.0, 0.02, true, t0);
  const PlaybackState end = p.state(t0 + milliseconds(8000));
  EXPECT_DOUBLE_EQ(end.time_s, 5.0);
  EXPECT_FALSE(end.playing);
  p.apply(control(Control::Kind::Play), t0 + milliseconds(8000));
  EXPECT_DOUBLE_EQ(p.state(t0 + milliseconds(9000)).time_s, 1.0);
}

}  // namespace
}  // namespace aerie::view
