#include "aerie/view/playback.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace aerie::view {

Playback::Playback(double start_s, double end_s, double frame_period_s, bool playing,
                   Clock::time_point now)
    : start_s_(start_s),
      end_s_(std::max(start_s, end_s)),
      period_s_(frame_period_s > 0.0 ? frame_period_s : 0.02),
      playing_(playing),
      anchor_time_s_(start_s),
      anchor_wall_(now) {}

double Playback::time_locked(Clock::time_point now) const {
  if (!playing_) return anchor_time_s_;
  const double wall_s = std::chrono::duration<double>(now - anchor_wall_).count();
  return std::clamp(anchor_time_s_ + speed_ * wall_s, start_s_, end_s_);
}

void Playback::anchor(double time_s, Clock::time_point now) {
  anchor_time_s_ = std::clamp(time_s, start_s_, end_s_);
  anchor_wall_ = now;
}

std::string Playback::apply(const Control& c, Clock::time_point now) {
  {
    const std::lock_guard lock(mutex_);
    const double t = time_locked(now);
    switch (c.kind) {
      case Control::Kind::Play:
        anchor(t >= end_s_ ? start_s_ : t, now);
        playing_ = true;
        break;
      case Control::Kind::Pause:
        anchor(t, now);
        playing_ = false;
        break;
      case Control::Kind::Seek:
        anchor(c.time_s, now);
        break;
      case Control::Kind::Speed:
        anchor(t, now);
        speed_ = c.speed;
        break;
      case Control::Kind::Step: {
        // Whole recorded frames from the frame shown now.
        const double frame = std::floor((t - start_s_) / period_s_ + 1e-6);
        anchor(start_s_ + (frame + c.frames) * period_s_, now);
        playing_ = false;
        break;
      }
    }
  }
  return playback_json(state(now));
}

PlaybackState Playback::state(Clock::time_point now) const {
  const std::lock_guard lock(mutex_);
  PlaybackState s;
  s.time_s = time_locked(now);
  s.playing = playing_ && s.time_s < end_s_;
  s.speed = speed_;
  s.start_s = start_s_;
  s.end_s = end_s_;
  return s;
}

std::string playback_json(const PlaybackState& s) {
  return nlohmann::json{{"type", "playback"}, {"playing", s.playing}, {"speed", s.speed},
                        {"time_s", s.time_s}, {"start_s", s.start_s}, {"end_s", s.end_s}}
      .dump();
}

}  // namespace aerie::view
