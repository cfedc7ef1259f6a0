// ReplayView over a real socket: the browser's controls move what is streamed.
#include "aerie/view/replay_view.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "ws_client.hpp"

namespace aerie::view {
namespace {

class ReplayViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // A recording of 101 frames, 0.1 s apart, each with one player at north = 10 * t.
    for (int k = 0; k <= 100; ++k) {
      record::FrameMessage m;
      m.frame = static_cast<std::uint64_t>(k) * 5;
      m.time_s = 0.1 * k;
      record::PlayerFrame p;
      p.id = 7;
      p.flags = core::player_flags::kAlive;
      p.pos_ned_m = {10.0 * m.time_s, 0.0, -100.0};
      m.players.push_back(p);
      bytes_.emplace_back();
      record::encode_frame(m, bytes_.back());
    }
    for (std::size_t k = 0; k < bytes_.size(); ++k) {
      frames_.push_back({0.1 * static_cast<double>(k), bytes_[k], {}});
    }
    ViewOptions o;
    o.port = 0;
    o.root = std::filesystem::temp_directory_path();
    o.stream_rate_hz = 100.0;
    HelloInfo hello;
    hello.start_s = 0.0;
    hello.end_s = 10.0;
    view_ = std::make_unique<ReplayView>(o, hello, 0.1);
    view_->start();
    runner_ = std::thread([this] {
      view_->run(
          [this](double t) -> const RecordedFrame* {
            const RecordedFrame* best = nullptr;
            for (const RecordedFrame& f : frames_) {
              if (f.time_s <= t + 1e-9) best = &f;
            }
            return best;
          },
          stop_);
    });
  }
  void TearDown() override {
    stop_ = true;
    runner_.join();
    view_->server().stop();
  }

  // Reads until a frame message arrives whose time satisfies `want`; returns that time.
  template <class Want>
  double frame_time_until(test::WsClient& c, Want want) {
    for (int i = 0; i < 500; ++i) {
      bool text = false;
      const std::string m = c.read_message(text);
      if (text) continue;
      const std::vector<std::uint8_t> b(m.begin(), m.end());
      const double t = record::decode_frame(b).time_s;
      if (want(t)) return t;
    }
    ADD_FAILURE() << "no such frame";
    return -1.0;
  }

  std::vector<std::vector<std::uint8_t>> bytes_;
  std::vector<RecordedFrame> frames_;
  std::unique_ptr<ReplayView> view_;
  std::atomic<bool> stop_{false};
  std::thread runner_;
};

TEST_F(ReplayViewTest, ControlsMoveTheStream) {
  test::WsClient c(view_->server().port());
  bool text = false;
  const std::string hello = c.read_message(text);
  EXPECT_NE(hello.find(R"("mode":"replay")"), std::string::npos) << hello;
  EXPECT_NE(hello.find(R"("end_s":10.0)"), std::string::npos) << hello;

  c.send(R"({"type":"pause"})");
  c.send(R"({"type":"seek","time_s":5.0})");
  EXPECT_DOUBLE_EQ(frame_time_until(c, [](double t) { return t > 4.99 && t < 5.01; }), 5.0);
  c.send(R"({"type":"step","frames":2})");
  EXPECT_NEAR(frame_time_until(c, [](double t) { return t > 5.01; }), 5.2, 1e-9);
  c.send(R"({"type":"step","frames":-1})");
  EXPECT_NEAR(frame_time_until(c, [](double t) { return t < 5.19; }), 5.1, 1e-9);
  const PlaybackState st = view_->playback().state(Playback::Clock::now());
  EXPECT_FALSE(st.playing);
  EXPECT_NEAR(st.time_s, 5.1, 1e-9);
  c.send(R"({"type":"speed","speed":16})");
  c.send(R"({"type":"play"})");
  EXPECT_GE(frame_time_until(c, [](double t) { return t > 5.5; }), 5.5);
}

}  // namespace
}  // namespace aerie::view
