#pragma once
// The clock the frame loop paces itself and measures update durations with. Injectable, so
// pacing logic is tested with ManualClock and no test depends on wall time.

#include <atomic>
#include <chrono>
#include <cstdint>

namespace aerie::core {

class Clock {
 public:
  using Time = std::chrono::nanoseconds;  // since the clock's own epoch

  Clock() = default;
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;
  virtual ~Clock();

  virtual Time now() const = 0;
  // Returns at `t` or later (at once if `t` has passed).
  virtual void sleep_until(Time t) = 0;
};

// std::chrono::steady_clock.
class SteadyClock final : public Clock {
 public:
  Time now() const override;
  void sleep_until(Time t) override;
};

// A clock that only moves when told: advance() (e.g. from a test player's update to model
// work taking time) or sleep_until() (which jumps to the wake-up time). Thread-safe.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(Time start = Time{0}) : now_(start.count()) {}
  Time now() const override { return Time{now_.load()}; }
  void sleep_until(Time t) override;
  void advance(Time d) { now_.fetch_add(d.count()); }
  // Number of sleep_until calls that had to wait (t in the future).
  std::uint64_t sleeps() const { return sleeps_.load(); }

 private:
  std::atomic<std::int64_t> now_;
  std::atomic<std::uint64_t> sleeps_{0};
};

// Real-time pacing with absolute deadlines: frame k (from 1) is due to start at
// t0 + (k-1) * period and to end by t0 + k * period, with t0 taken at start(). A frame is never
// skipped: when one runs late the next starts at once, and the loop is back on schedule as
// soon as updates are short again (thesis Process B). Deadlines are computed from k, not
// accumulated, so there is no drift. In fast mode nothing waits.
class Pacer final {
 public:
  Pacer(Clock& clock, double frame_rate_hz, bool realtime);

  void start() { t0_ = clock_.now(); }
  Clock::Time t0() const { return t0_; }
  Clock::Time scheduled_start(std::uint64_t k) const { return t0_ + offset(k - 1); }
  Clock::Time scheduled_end(std::uint64_t k) const { return t0_ + offset(k); }
  bool realtime() const { return realtime_; }

  // Waits until frame k may start; returns how far its start is behind schedule (0 when on
  // time, and always 0 in fast mode).
  Clock::Time begin_frame(std::uint64_t k);

 private:
  Clock::Time offset(std::uint64_t frames) const;

  Clock& clock_;
  double frame_rate_hz_;
  bool realtime_;
  Clock::Time t0_{0};
};

}  // namespace aerie::core
