#pragma once
// ReplayView: what `aerie replay FILE --view` needs of the viewer, in one call. It serves the
// app, sends each browser the hello (mode "replay", the recording's players and time span)
// and, at the stream rate, the recorded frame message at the playback time (unchanged bytes),
// its stats and the playback state; the browser's play, pause, seek, speed and step messages
// drive the Playback clock (playback.hpp).
//
//   view::ReplayView viewer(options, hello, recorded_frame_period_s);
//   viewer.start();                                   // binds; throws ViewError
//   print the URL (viewer.server().url())
//   viewer.run([&](double t) { return recording.frame_at(t); }, stop_flag);
//
// `frame_at(t)` returns the newest recorded frame at or before t (or null before the first);
// it is called on run()'s thread only. run() returns when `stop` becomes true.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>

#include "aerie/view/messages.hpp"
#include "aerie/view/playback.hpp"
#include "aerie/view/server.hpp"

namespace aerie::view {

struct RecordedFrame {
  double time_s = 0.0;
  std::span<const std::uint8_t> frame;  // an /aerie/frame message as recorded
  std::span<const std::uint8_t> stats;  // its /aerie/stats message (may be empty)
};

class ReplayView final {
 public:
  using FrameAt = std::function<const RecordedFrame*(double time_s)>;

  // Playback starts playing at 1x from hello.start_s.
  ReplayView(ViewOptions options, const HelloInfo& hello, double frame_period_s);
  void start();
  void run(const FrameAt& frame_at, const std::atomic<bool>& stop);
  ViewServer& server() { return server_; }
  Playback& playback() { return *playback_; }

 private:
  ViewServer server_;
  std::unique_ptr<Playback> playback_;
};

}  // namespace aerie::view
