#include "aerie/core/clock.hpp"

#include <cmath>
#include <thread>

namespace aerie::core {

Clock::~Clock() = default;

Clock::Time SteadyClock::now() const {
  return std::chrono::duration_cast<Time>(std::chrono::steady_clock::now().time_since_epoch());
}

void SteadyClock::sleep_until(Time t) {
  std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(t)));
}

void ManualClock::sleep_until(Time t) {
  std::int64_t cur = now_.load();
  if (t.count() > cur) sleeps_.fetch_add(1);
  while (t.count() > cur && !now_.compare_exchange_weak(cur, t.count())) {
  }
}

Pacer::Pacer(Clock& clock, double frame_rate_hz, bool realtime)
    : clock_(clock), frame_rate_hz_(frame_rate_hz), realtime_(realtime) {}

Clock::Time Pacer::offset(std::uint64_t frames) const {
  return Clock::Time{std::llround(static_cast<double>(frames) * 1e9 / frame_rate_hz_)};
}

Clock::Time Pacer::begin_frame(std::uint64_t k) {
  if (!realtime_) return Clock::Time{0};
  const Clock::Time due = scheduled_start(k);
  if (clock_.now() < due) clock_.sleep_until(due);
  const Clock::Time lag = clock_.now() - due;
  return lag > Clock::Time{0} ? lag : Clock::Time{0};
}

}  // namespace aerie::core
