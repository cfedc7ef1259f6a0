#pragma once
// Where a frame's time goes: the phases of the update (and of what follows it), timed on
// sampled frames only, so the clock reads cost nothing on the others.
//
// On a sampled frame every worker has a lap timer (PhaseLaps): lap(p) charges the time since
// the previous lap to the phase that was running and makes p the running one. The main
// thread's laps cover its update from start to publication without a gap, so its phases add
// up to the update duration (the phases of the other workers' chunks are timed the same way,
// so their chunks are slowed alike, but the breakdown reported is the main thread's, whose
// timeline is the update's). The layers above name their own phases (a UAV's "dynamics" and
// "autopilot") with register_phase() during set-up and mark them with core::lap(); on a
// frame that is not sampled lap() is one thread-local load and a branch.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/clock.hpp"
#include "aerie/core/frame_stats.hpp"

namespace aerie::core {

using PhaseId = std::uint8_t;
inline constexpr std::size_t kMaxPhases = 16;

// The core's phases (names as in the stats JSON's phases_ms).
namespace phases {
inline constexpr PhaseId kOther = 0;          // "other": anything not named below
inline constexpr PhaseId kAgentsApplied = 1;  // "agents_applied": apply_staged of frame k-1's work
inline constexpr PhaseId kPublish = 2;        // "snapshot_publish": states and details copied
inline constexpr PhaseId kWait = 3;           // "wait": the main thread waits for the TC workers
inline constexpr PhaseId kBackground = 4;     // "background": the background pass (after update)
inline constexpr PhaseId kHandoff = 5;        // "handoff": snapshots copied to the I/O handlers
inline constexpr PhaseId kPrefetch = 6;       // "prefetch": the next player's hot memory asked for
}  // namespace phases

// A phase of this name, registered on first use (set-up only: a reset(), the main thread).
// Throws std::length_error beyond kMaxPhases names.
PhaseId register_phase(std::string_view name);
// Every registered name, by id.
std::vector<std::string> phase_names();
// Phases that are not part of the update duration (background, handoff).
bool phase_after_update(PhaseId id);

class PhaseLaps final {
 public:
  void start(const Clock& clock, Clock::Time at, PhaseId phase) {
    clock_ = &clock;
    ns_.fill(0);
    last_ = at;
    current_ = phase;
  }
  void lap(PhaseId next) {
    const Clock::Time t = clock_->now();
    ns_[current_] += (t - last_).count();
    last_ = t;
    current_ = next;
  }
  // Ends the running phase at `at` (a time the caller read anyway).
  void stop(Clock::Time at) {
    ns_[current_] += (at - last_).count();
    last_ = at;
  }
  void add(PhaseId phase, std::int64_t ns) { ns_[phase] += ns; }
  // The running phase.
  PhaseId current() const { return current_; }
  // Laps to `next` unless it is the running phase already (one clock read saved).
  void enter(PhaseId next) {
    if (next != current_) lap(next);
  }
  const std::array<std::int64_t, kMaxPhases>& ns() const { return ns_; }

 private:
  const Clock* clock_ = nullptr;
  std::array<std::int64_t, kMaxPhases> ns_{};
  Clock::Time last_{0};
  PhaseId current_ = phases::kOther;
};

// The lap timer of this thread on a sampled frame, else null (set by the scheduler).
extern thread_local constinit PhaseLaps* t_phase_laps;

inline void lap(PhaseId next) {
  if (PhaseLaps* laps = t_phase_laps) laps->lap(next);
}

// Mean, p50 and p99 (nearest rank) of each phase over the sampled frames.
struct PhaseStat {
  std::string name;
  bool in_update = true;
  double mean_ms = 0.0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
};
struct PhaseSummary {
  std::uint64_t sample_every = 0;  // a frame in this many was timed (0: none)
  std::uint64_t frames = 0;        // frames timed
  PhaseStat update;                // the timed frames' update durations (sum of in_update phases)
  std::vector<PhaseStat> phases;   // those that ever took time, by id
};

// The sampled frames' phase times, kept outside the timed update.
class PhaseRecorder final {
 public:
  void reserve(std::size_t frames) { samples_.reserve(frames); }
  void record(const std::array<std::int64_t, kMaxPhases>& ns) { samples_.push_back(ns); }
  void add_to_last(PhaseId phase, std::int64_t ns) {
    if (!samples_.empty()) samples_.back()[phase] += ns;
  }
  std::size_t size() const { return samples_.size(); }
  PhaseSummary summarize(std::uint64_t sample_every) const;

 private:
  std::vector<std::array<std::int64_t, kMaxPhases>> samples_;
};

// The stats JSON (frame_stats.hpp) with "phases_ms": {sample_every, frames, update, and one
// {mean, p50, p99} per phase}.
std::string stats_json(const StatsSummary& s, const RunInfo& info, const PhaseSummary& phases);
// One line: "phases ms (mean of N timed frames): dynamics 1.2, autopilot 0.3, ...".
std::string phases_report(const PhaseSummary& phases);

}  // namespace aerie::core
