#pragma once
// The frame scheduler: runs the two passes of each frame over a simulation's players on
// persistent worker pools, and publishes the snapshot (double buffered).
//
// Frame k:
//   1. wait until the background work of frame k-1 is done, then (main thread) apply the
//      outputs it staged: apply_staged() of every system that was due at k-1; then the inputs
//      of the I/O handlers due at k (io_handler.hpp); then, when background work is due at
//      k, every service's before_background(snapshot k-1) (e.g. the neighbour index);
//   2. with background threads: start the background work of frame k (it reads snapshot k-1);
//   3. time-critical pass on N workers (the main thread is worker 0): the workers claim the
//      players in chunks of claim_chunk() consecutive indices from one atomic counter, run
//      step_tc(ctx) on each and copy the player's state into the write buffer at its index;
//      when all are done, the write buffer becomes snapshot k. A worker that starts late
//      (its thread woken late, its core busy) simply claims fewer: nobody waits for it.
//      The fixed split instead (worker w runs the w-th of N contiguous shares, by index) when
//      some player needs_fixed_tc_worker() (player.hpp; asked once, at the first frame), or
//      with claim chunk 0. A worker runs its players stage by stage (Player::tc_stages):
//      stage 0 of every player of the chunk (or range), then stage 1, ..., and copies each
//      player's state after its last stage, so that a stage's code and shared data stay in
//      the caches across the chunk (a UAV: its autopilot, then its flight model); with
//      set_staged(false) (AERIE_TC_STAGED=0) it runs every stage of a player before the next;
//   4. without background threads: the background work of frame k runs on the TC workers.
// While a worker runs a player it prefetches the hot memory (hot_memory.hpp) of the player
// AERIE_PREFETCH_AHEAD (default 1; 0: off) places on in its chunk, listed once at the first
// frame (when the state sources are set: a player fed from elsewhere lists only what its
// source touches), so that player's objects come from memory during this one's work (the first
// player of a claimed chunk is not prefetched: the chunk was not known before; one in 32).
// The update duration (statistics) is measured around 1-3. Nothing a player computes depends
// on another player's live state, on the worker that runs it or on the order of players
// within a frame, so the snapshots are bit-identical for any N, any claiming order and any
// number of background threads.
//
// Background systems of rate R run every P = max(1, round(frameRate / R)) frames at phase
// (player index mod P): due at frame k when k mod P == phase. One that asks for an early first
// run within W = min(P, floor(seconds x frameRate)) frames (System::background_first_run_within_s)
// also runs at frame 1 + (index mod W) when its phase would first come after frame W.
//
// Every phase_sample_every()-th frame is timed phase by phase (phase_timer.hpp): the main
// thread's laps from the start of the update to publication, the background pass, and (from
// the Simulation) the handoff to the I/O handlers; phase_summary() has their statistics.
//
// The per-frame path allocates nothing, looks nothing up by name, holds no lock while players
// run, and does no I/O.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "aerie/core/clock.hpp"
#include "aerie/core/hot_memory.hpp"
#include "aerie/core/phase_timer.hpp"
#include "aerie/core/snapshot.hpp"
#include "aerie/core/worker_pool.hpp"

namespace aerie::core {

class Player;
class System;
class Service;

class FrameScheduler final {
 public:
  // `players` in snapshot order; their reset() must have run. tc_threads >= 1.
  FrameScheduler(Simulation& sim, std::vector<Player*> players, unsigned tc_threads,
                 unsigned bg_threads);
  FrameScheduler(const FrameScheduler&) = delete;
  FrameScheduler& operator=(const FrameScheduler&) = delete;
  ~FrameScheduler();

  // Publishes snapshot 0 from the players' current (initial) state.
  void publish_initial();
  // The snapshots lose their detail records and players stop writing them: no one reads
  // them (Simulation::attach_io). Between frames only.
  void drop_details();

  struct Timing {
    Clock::Time start{0};  // when the time-critical work of the frame began
    Clock::Time end{0};    // when its snapshot was published
  };
  // Runs frame k = published().frame() + 1; see the file comment.
  Timing run_frame(Clock& clock);
  // Waits for background work still running (call before reading systems' state).
  void finish_background();

  const Snapshot& published() const { return buffers_[published_]; }
  unsigned tc_threads() const { return tc_threads_; }
  unsigned bg_threads() const { return bg_threads_; }
  // The TC worker that ran each player in the last frame (by player index).
  const std::vector<std::uint16_t>& worker_of_player() const { return worker_of_player_; }
  // How many players ahead run_tc prefetches (0: off); between frames, main thread.
  std::size_t prefetch_ahead() const { return prefetch_ahead_; }
  void set_prefetch_ahead(std::size_t players) { prefetch_ahead_ = players; }
  // Players a worker claims at a time (kClaimChunk; AERIE_CLAIM_CHUNK overrides it; 0: the
  // fixed split); between frames, main thread.
  static constexpr std::size_t kClaimChunk = 32;
  std::size_t claim_chunk() const { return claim_chunk_; }
  void set_claim_chunk(std::size_t players) { claim_chunk_ = players; }
  // Whether workers run their players stage by stage (the default; see the file comment:
  // the results are the same either way); between frames, main thread.
  bool staged() const { return staged_; }
  void set_staged(bool staged) { staged_ = staged; }
  // Whether the TC pass runs the fixed split (from the first frame on; see the file comment).
  bool fixed_split() const { return claim_chunk_ == 0 || fixed_players_ > 0; }
  // Players that asked for a fixed worker (counted at the first frame).
  std::size_t fixed_worker_players() const { return fixed_players_; }
  // For tests: TC worker `worker` sleeps this long at the start of its share of every frame
  // (a worker woken late); between frames, main thread.
  void set_tc_start_delay(unsigned worker, std::chrono::microseconds delay);
  // Number of systems with background work.
  std::size_t background_systems() const { return bg_count_; }

  // Phase timing: one frame in phase_sample_every() (10; 0: never; the environment variable
  // AERIE_PHASE_SAMPLE_EVERY overrides it, to measure what timing costs).
  std::uint64_t phase_sample_every() const { return phase_every_; }
  // Whether the frame run last was timed, and adding to its sample (the handoff, measured by
  // the Simulation after run_frame). Main thread.
  bool last_frame_timed() const { return timed_; }
  void add_to_last_sample(PhaseId phase, std::int64_t ns);
  PhaseSummary phase_summary() const { return phase_samples_.summarize(phase_every_); }

 private:
  // Lists every player's hot memory (hot_regions_) and stage count (stages_), at the first
  // frame.
  void collect_hot_memory();
  void collect_stages();
  struct BgItem {
    System* system;
  };
  struct BgGroup {
    std::uint64_t period = 1;  // 0: the early first runs, by_phase[k] due at frame k only
    std::vector<std::vector<BgItem>> by_phase;  // size == period
    const std::vector<BgItem>& due(std::uint64_t k) const;
  };

  static void tc_job(void* self, unsigned worker);
  static void bg_job(void* self, unsigned worker);
  void run_tc(unsigned worker);
  // Runs players [begin, end) on `worker` stage by stage: step, publish, record; prefetches
  // within the range.
  void run_players(const FrameContext& ctx, std::size_t begin, std::size_t end, PhaseLaps* laps);
  void run_bg(unsigned worker, unsigned workers);
  bool any_background_due(std::uint64_t k) const;

  Simulation& sim_;
  std::vector<Player*> players_;
  // Every player's hot memory (Player::hot_memory), flattened: player i's regions are
  // [hot_begin_[i], hot_begin_[i + 1]). run_tc prefetches them prefetch_ahead_ players ahead.
  std::vector<MemoryRegion> hot_regions_;
  std::vector<std::uint32_t> hot_begin_;
  std::size_t prefetch_ahead_ = 1;
  std::vector<std::uint8_t> stages_;  // by player: tc_stages()
  unsigned max_stages_ = 1;
  bool staged_ = true;
  std::size_t claim_chunk_ = kClaimChunk;
  std::size_t fixed_players_ = 0;
  bool first_frame_prepared_ = false;
  std::vector<std::chrono::microseconds> start_delay_;  // by TC worker; empty: none
  unsigned tc_threads_;
  unsigned bg_threads_;
  std::vector<std::int32_t> id_index_;
  Snapshot buffers_[2];
  int published_ = 0;
  std::vector<std::uint16_t> worker_of_player_;
  std::vector<BgGroup> bg_groups_;
  std::size_t bg_count_ = 0;
  std::vector<Service*> services_;

  // The frame being run (read by the jobs).
  std::uint64_t frame_ = 0;
  double time_s_ = 0.0;
  double dt_s_ = 0.0;
  // The next player index to claim in the TC pass, on its own cache line (the workers'
  // fetch_add would otherwise bounce the line of the fields the jobs read).
  alignas(64) std::atomic<std::size_t> next_claim_{0};
  alignas(64) std::uint64_t bg_frame_ = 0;  // frame whose background work is running or last ran
  bool bg_pending_ = false;                 // background outputs of bg_frame_ wait to be applied
  const Snapshot* bg_previous_ = nullptr;   // the snapshot the background work reads

  // Phase timing (phase_timer.hpp): a lap timer per TC worker, each on its own cache line.
  struct alignas(64) WorkerLaps {
    PhaseLaps laps;
  };
  std::uint64_t phase_every_ = 10;
  bool timed_ = false;     // the frame being run (or run last) is timed
  bool bg_timed_ = false;  // the background work running on bg threads belongs to a timed frame
  const Clock* clock_ = nullptr;
  std::vector<WorkerLaps> laps_;
  std::int64_t bg_ns_ = 0;  // background worker 0's time in a timed frame (bg threads)
  PhaseRecorder phase_samples_;

  std::unique_ptr<WorkerPool> tc_pool_;  // tc_threads - 1 threads (worker 0 is the caller)
  std::unique_ptr<WorkerPool> bg_pool_;  // bg_threads threads (or none)
};

}  // namespace aerie::core
