#include "aerie/view/replay_view.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

namespace aerie::view {

ReplayView::ReplayView(ViewOptions options, const HelloInfo& hello, double frame_period_s)
    : server_(std::move(options)),
      playback_(std::make_unique<Playback>(hello.start_s, hello.end_s, frame_period_s, true,
                                           Playback::Clock::now())) {
  HelloInfo h = hello;
  h.mode = "replay";
  server_.set_hello(hello_json(h));
  server_.set_control_handler(
      [this](const Control& c) { return playback_->apply(c, Playback::Clock::now()); });
}

void ReplayView::start() {
  server_.start();
}

void ReplayView::run(const FrameAt& frame_at, const std::atomic<bool>& stop) {
  const auto period = std::chrono::duration<double>(1.0 / server_.options().stream_rate_hz);
  auto next = Playback::Clock::now();
  const RecordedFrame* shown = nullptr;
  auto next_state = next;
  while (!stop.load()) {
    const PlaybackState state = playback_->state(Playback::Clock::now());
    // The playback state a few times a second (each control gets its own answer at once).
    if (Playback::Clock::now() >= next_state) {
      next_state = Playback::Clock::now() + std::chrono::milliseconds(250);
      server_.publish_text("playback", playback_json(state));
    }
    const RecordedFrame* f = frame_at(state.time_s);
    if (f != nullptr && f != shown) {
      shown = f;
      if (!f->stats.empty()) {
        try {
          const record::StatsMessage s = record::decode_stats(f->stats);
          server_.publish_text("stats", stats_json(s, s.update_ms));
        } catch (const record::FormatError&) {
          // A recording's damaged stats message: the frame is still worth showing.
        }
      }
      server_.publish_frame(
          std::make_shared<const ViewServer::Bytes>(f->frame.begin(), f->frame.end()));
    }
    next = std::max(next + std::chrono::duration_cast<Playback::Clock::duration>(period),
                    Playback::Clock::now());
    std::this_thread::sleep_until(next);
  }
}

}  // namespace aerie::view
