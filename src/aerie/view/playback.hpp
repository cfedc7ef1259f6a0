#pragma once
// Playback: the clock of a replay shown in the viewer, driven by the browser's controls
// (protocol.hpp). The replay asks it which simulated time to show now and sends the newest
// recorded frame at or before that time; the server's control handler applies the browser's
// play, pause, seek, speed and step messages to it and sends the playback JSON back.
//
//   Playback clock(first_s, last_s, recorded_frame_period_s);
//   server.set_control_handler([&](const Control& c) { return clock.apply(c, Clock::now()); });
//   ... every 1/30 s on the replay's thread:
//   const PlaybackState st = clock.state(Clock::now());   // st.time_s: what to show
//
// While playing, time advances at `speed` simulated seconds per wall second from where it was
// when the last control came; it stops (paused) at the end. Seek and step are clamped to the
// recording's span; a step pauses and moves by whole recorded frames; play at the end starts
// again from the beginning. Thread-safe: apply() and state() may be called from any thread.

#include <chrono>
#include <mutex>
#include <string>

#include "aerie/view/protocol.hpp"

namespace aerie::view {

struct PlaybackState {
  bool playing = false;
  double speed = 1.0;
  double time_s = 0.0;
  double start_s = 0.0;
  double end_s = 0.0;
};

class Playback final {
 public:
  using Clock = std::chrono::steady_clock;

  Playback(double start_s, double end_s, double frame_period_s, bool playing,
           Clock::time_point now);

  // Applies a control; returns the {"type":"playback",...} JSON of the new state.
  std::string apply(const Control& control, Clock::time_point now);
  PlaybackState state(Clock::time_point now) const;

 private:
  double time_locked(Clock::time_point now) const;
  void anchor(double time_s, Clock::time_point now);

  mutable std::mutex mutex_;
  double start_s_;
  double end_s_;
  double period_s_;
  bool playing_;
  double speed_ = 1.0;
  double anchor_time_s_;
  Clock::time_point anchor_wall_;
};

// {"type":"playback","playing":..,"speed":..,"time_s":..,"start_s":..,"end_s":..}
std::string playback_json(const PlaybackState& state);

}  // namespace aerie::view
