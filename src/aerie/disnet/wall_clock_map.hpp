#pragma once
// Which simulation time a moment of the wall clock is, as DisNetIO's thread sees it, so that a
// datagram stamped on the I/O thread when it arrived gets its receipt time in the
// simulation's timeline (and an absolute DIS timestamp the UTC time of a state).
//
// In a real-time run, frame k is paced to t0 + k * period, so simulation time and the steady
// clock differ by a constant; the handler sees each snapshot some time after it was
// published. Each snapshot gives an upper bound of that constant (seen - sim time); the
// smallest of the last kWindow is the estimate: late frames and a slow handler thread only
// raise single bounds, and a run that falls behind the wall clock for good (P_rt well below
// 100 %) is followed within kWindow snapshots. Every node of a federation uses the same
// rule, so their timelines agree to within the spread of publication delays.
//
// One thread (the handler's); no allocation after construction.

#include <array>
#include <cstddef>
#include <cstdint>

namespace aerie::disnet {

class WallClockMap {
 public:
  static constexpr std::size_t kWindow = 64;

  // A snapshot of simulation time `sim_s` seen at steady-clock time `steady_s`.
  void observe(double sim_s, double steady_s) {
    offsets_[next_ % kWindow] = steady_s - sim_s;
    ++next_;
    const std::size_t n = next_ < kWindow ? next_ : kWindow;
    offset_s_ = offsets_[0];
    for (std::size_t i = 1; i < n; ++i)
      offset_s_ = offsets_[i] < offset_s_ ? offsets_[i] : offset_s_;
  }
  bool known() const { return next_ > 0; }
  // The simulation time of steady-clock time `steady_s` (before any snapshot: `steady_s`).
  double sim_time(double steady_s) const { return steady_s - offset_s_; }
  // The steady-clock time of simulation time `sim_s`.
  double steady_time(double sim_s) const { return sim_s + offset_s_; }

 private:
  std::array<double, kWindow> offsets_{};
  std::uint64_t next_ = 0;
  double offset_s_ = 0.0;
};

}  // namespace aerie::disnet
