#include "aerie/core/scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include "aerie/core/io_handler.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/system.hpp"

namespace aerie::core {

namespace {
// [begin, end) of chunk w of n items split into `workers` contiguous chunks.
inline std::size_t chunk_begin(std::size_t n, unsigned w, unsigned workers) {
  return n * w / workers;
}
}  // namespace

FrameScheduler::FrameScheduler(Simulation& sim, std::vector<Player*> players, unsigned tc_threads,
                               unsigned bg_threads)
    : sim_(sim),
      players_(std::move(players)),
      tc_threads_(std::max(1U, tc_threads)),
      bg_threads_(bg_threads),
      worker_of_player_(players_.size(), 0) {
  std::uint32_t max_id = 0;
  for (const Player* p : players_) max_id = std::max(max_id, p->id());
  id_index_.assign(static_cast<std::size_t>(max_id) + 1, -1);
  for (std::size_t i = 0; i < players_.size(); ++i) {
    id_index_[players_[i]->id()] = static_cast<std::int32_t>(i);
  }
  for (auto& b : buffers_) b.reset(players_.size(), &id_index_, sim.player_detail_size());

  const double rate = sim.frame_rate_hz();
  BgGroup first_runs{0, {}};
  for (std::size_t i = 0; i < players_.size(); ++i) {
    for (System* s : players_[i]->systems()) {
      const double r = s->background_rate_hz();
      if (!(r > 0.0)) continue;
      const auto period =
          static_cast<std::uint64_t>(std::max(1.0, std::round(rate / std::min(r, rate))));
      auto g = std::find_if(bg_groups_.begin(), bg_groups_.end(),
                            [&](const BgGroup& x) { return x.period == period; });
      if (g == bg_groups_.end()) {
        bg_groups_.push_back({period, std::vector<std::vector<BgItem>>(period)});
        g = bg_groups_.end() - 1;
      }
      g->by_phase[i % period].push_back({s});
      ++bg_count_;
      const double first_s = s->background_first_run_within_s();
      if (!(first_s > 0.0)) continue;
      const auto window = static_cast<std::uint64_t>(
          std::clamp(std::floor(first_s * rate), 1.0, static_cast<double>(period)));
      const std::uint64_t regular_first = i % period == 0 ? period : i % period;
      if (regular_first <= window) continue;
      first_runs.by_phase.resize(std::max<std::size_t>(first_runs.by_phase.size(), window + 1));
      first_runs.by_phase[1 + (i % window)].push_back({s});
    }
  }
  if (!first_runs.by_phase.empty()) bg_groups_.push_back(std::move(first_runs));
  std::sort(bg_groups_.begin(), bg_groups_.end(),
            [](const BgGroup& a, const BgGroup& b) { return a.period < b.period; });

  services_ = sim.services();
  if (const char* ahead = std::getenv("AERIE_PREFETCH_AHEAD")) {
    prefetch_ahead_ = std::strtoull(ahead, nullptr, 10);
  }
  if (const char* chunk = std::getenv("AERIE_CLAIM_CHUNK")) {
    claim_chunk_ = std::strtoull(chunk, nullptr, 10);
  }
  if (const char* staged = std::getenv("AERIE_TC_STAGED")) {
    staged_ = std::strtoull(staged, nullptr, 10) != 0;
  }
  if (const char* every = std::getenv("AERIE_PHASE_SAMPLE_EVERY")) {
    phase_every_ = std::strtoull(every, nullptr, 10);
  }
  laps_.resize(tc_threads_);
  if (phase_every_ > 0) {
    // Ten minutes of samples, so recording does not reallocate in an ordinary run.
    phase_samples_.reserve(static_cast<std::size_t>(600.0 * rate) / phase_every_ + 1);
  }
  tc_pool_ = std::make_unique<WorkerPool>(tc_threads_ - 1, 1);
  if (bg_threads_ > 0) bg_pool_ = std::make_unique<WorkerPool>(bg_threads_, 0);
}

FrameScheduler::~FrameScheduler() {
  finish_background();
}

void FrameScheduler::collect_hot_memory() {
  // A player fed from elsewhere (Player::set_state_source: a federation's other node, a
  // lockstep HIL stage) runs none of its own systems: its flight model's memory would be
  // fetched for nothing, so only what step_tc touches is listed (Player::step_hot_memory).
  HotMemory hot;
  hot_regions_.clear();
  hot_begin_.clear();
  hot_begin_.reserve(players_.size() + 1);
  for (const Player* p : players_) {
    hot_begin_.push_back(static_cast<std::uint32_t>(hot_regions_.size()));
    hot.clear();
    p->step_hot_memory(hot);
    hot_regions_.insert(hot_regions_.end(), hot.regions().begin(), hot.regions().end());
  }
  hot_begin_.push_back(static_cast<std::uint32_t>(hot_regions_.size()));
}

void FrameScheduler::collect_stages() {
  stages_.resize(players_.size());
  max_stages_ = 1;
  for (std::size_t i = 0; i < players_.size(); ++i) {
    const unsigned n = players_[i]->tc_stages();
    if (n < 1 || n > std::numeric_limits<std::uint8_t>::max()) {
      throw std::logic_error("player " + std::to_string(players_[i]->id()) + ": " +
                             std::to_string(n) + " time-critical stages (1 to 255)");
    }
    stages_[i] = static_cast<std::uint8_t>(n);
    max_stages_ = std::max(max_stages_, n);
  }
}

void FrameScheduler::drop_details() {
  for (auto& b : buffers_) b.drop_details();
}

void FrameScheduler::publish_initial() {
  Snapshot& s = buffers_[published_];
  for (std::size_t i = 0; i < players_.size(); ++i) {
    s.data()[i] = players_[i]->state();
    if (s.detail_size() > 0) players_[i]->write_detail(s.detail_data(i));
  }
  s.stamp(0, 0.0);
}

const std::vector<FrameScheduler::BgItem>& FrameScheduler::BgGroup::due(std::uint64_t k) const {
  static const std::vector<BgItem> kNone;
  if (period == 0) return k < by_phase.size() ? by_phase[k] : kNone;
  return by_phase[k % period];
}

bool FrameScheduler::any_background_due(std::uint64_t k) const {
  for (const auto& g : bg_groups_) {
    if (!g.due(k).empty()) return true;
  }
  return false;
}

void FrameScheduler::finish_background() {
  if (!bg_pool_) return;
  bg_pool_->wait();
  if (bg_timed_) {  // the background work of a timed frame ran on the bg threads
    bg_timed_ = false;
    add_to_last_sample(phases::kBackground, bg_ns_);
  }
}

void FrameScheduler::set_tc_start_delay(unsigned worker, std::chrono::microseconds delay) {
  if (worker >= tc_threads_) {
    throw std::out_of_range("FrameScheduler::set_tc_start_delay: worker " + std::to_string(worker) +
                            " of " + std::to_string(tc_threads_));
  }
  start_delay_.resize(tc_threads_, std::chrono::microseconds{0});
  start_delay_[worker] = delay;
}

void FrameScheduler::add_to_last_sample(PhaseId phase, std::int64_t ns) {
  phase_samples_.add_to_last(phase, ns);
}

FrameScheduler::Timing FrameScheduler::run_frame(Clock& clock) {
  finish_background();
  Timing t;
  t.start = clock.now();

  const Snapshot& previous = buffers_[published_];
  frame_ = previous.frame() + 1;
  dt_s_ = sim_.frame_period_s();
  time_s_ = static_cast<double>(frame_) * dt_s_;
  timed_ = phase_every_ > 0 && frame_ % phase_every_ == 0;
  PhaseLaps* laps = nullptr;
  if (timed_) {
    clock_ = &clock;
    laps = &laps_[0].laps;
    laps->start(clock, t.start, phases::kAgentsApplied);
    t_phase_laps = laps;
  }

  // 1. Outputs staged by the background work of frame k-1 take effect now.
  if (bg_pending_) {
    const FrameContext ctx{frame_, time_s_, dt_s_, previous, sim_, 0};
    for (const auto& g : bg_groups_) {
      for (const BgItem& item : g.due(bg_frame_)) item.system->apply_staged(ctx);
    }
    bg_pending_ = false;
  }
  lap(phases::kOther);
  // 1b. Inputs from the I/O handlers due at this frame.
  if (IoHub* io = sim_.io()) io->apply_inputs(frame_, sim_);
  const bool bg_due = any_background_due(frame_);
  // 1c. Services prepare what the background work of frame k reads from snapshot k-1.
  if (bg_due) {
    for (Service* s : services_) s->before_background(previous);
    lap(phases::kOther);  // a service names its own phase (SwarmWorld: the neighbour index)
  }
  // 2. Background work of frame k on its own threads, alongside the time-critical pass.
  if (bg_due && bg_pool_) {
    bg_frame_ = frame_;
    bg_previous_ = &previous;
    bg_pending_ = true;
    bg_timed_ = timed_;
    bg_pool_->launch(&FrameScheduler::bg_job, this);
  }
  // 3. Time-critical pass and publication.
  if (!first_frame_prepared_) {  // state sources and systems are all in place by now
    fixed_players_ = static_cast<std::size_t>(
        std::count_if(players_.begin(), players_.end(),
                      [](const Player* p) { return p->needs_fixed_tc_worker(); }));
    collect_hot_memory();
    collect_stages();
    first_frame_prepared_ = true;
  }
  buffers_[1 - published_].stamp(frame_, time_s_);
  next_claim_.store(0, std::memory_order_relaxed);  // published to the workers by launch()
  tc_pool_->launch(&FrameScheduler::tc_job, this);
  run_tc(0);
  lap(phases::kWait);
  tc_pool_->wait();
  published_ = 1 - published_;
  t.end = clock.now();
  if (laps != nullptr) {
    laps->stop(t.end);
    t_phase_laps = nullptr;
  }

  // 4. Without background threads, the background work runs on the TC workers now; it
  // still reads snapshot k-1, which stays intact until frame k+1 writes it.
  if (bg_due && !bg_pool_) {
    bg_frame_ = frame_;
    bg_previous_ = &previous;
    bg_pending_ = true;
    tc_pool_->launch(&FrameScheduler::bg_job, this);
    run_bg(0, tc_threads_);
    tc_pool_->wait();
    if (laps != nullptr) laps->add(phases::kBackground, (clock.now() - t.end).count());
  }
  if (laps != nullptr) phase_samples_.record(laps->ns());
  return t;
}

void FrameScheduler::tc_job(void* self, unsigned worker) {
  static_cast<FrameScheduler*>(self)->run_tc(worker);
}

void FrameScheduler::bg_job(void* self, unsigned worker) {
  auto* s = static_cast<FrameScheduler*>(self);
  s->run_bg(worker, s->bg_pool_ ? s->bg_threads_ : s->tc_threads_);
}

void FrameScheduler::run_tc(unsigned worker) {
  const Snapshot& previous = buffers_[published_];
  const FrameContext ctx{frame_, time_s_, dt_s_, previous, sim_, worker};
  // A timed frame: worker 0's laps run since the frame began; the others' start here.
  PhaseLaps* laps = timed_ ? &laps_[worker].laps : nullptr;
  if (laps != nullptr && worker != 0) {
    laps->start(*clock_, clock_->now(), phases::kOther);
    t_phase_laps = laps;
  }
  if (!start_delay_.empty() && start_delay_[worker].count() > 0) {
    std::this_thread::sleep_for(start_delay_[worker]);
  }
  const std::size_t n = players_.size();
  if (fixed_split() || tc_threads_ == 1) {  // one worker: one range, prefetched throughout
    run_players(ctx, chunk_begin(n, worker, tc_threads_), chunk_begin(n, worker + 1, tc_threads_),
                laps);
  } else {
    const std::size_t chunk = claim_chunk_;
    for (;;) {
      const std::size_t begin = next_claim_.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n) break;
      run_players(ctx, begin, std::min(n, begin + chunk), laps);
    }
  }
  if (laps != nullptr && worker != 0) t_phase_laps = nullptr;
}

void FrameScheduler::run_players(const FrameContext& ctx, std::size_t begin, std::size_t end,
                                 PhaseLaps* laps) {
  Snapshot& write = buffers_[1 - published_];
  PlayerState* out = write.data();
  const bool details = write.detail_size() > 0;
  const auto w16 = static_cast<std::uint16_t>(ctx.worker);
  const unsigned passes = staged_ ? max_stages_ : 1;
  // Stage by stage over blocks of a claim chunk's size: a whole range (one worker, the fixed
  // split) would have its first stage's data evicted before its second stage came back to it.
  const std::size_t block =
      passes > 1 ? (claim_chunk_ > 0 ? claim_chunk_ : kClaimChunk) : end - begin;
  for (std::size_t block_begin = begin; block_begin < end; block_begin += block) {
    const std::size_t block_end = std::min(end, block_begin + block);
    for (unsigned pass = 0; pass < passes; ++pass) {
      const bool last_pass = pass + 1 == passes;
      for (std::size_t i = block_begin; i < block_end; ++i) {
        // The player prefetch_ahead_ places on (within this range: the players past it may be
        // another worker's) comes from memory while this one runs. In the first pass only:
        // the later ones find a block's data in the outer caches, where the first left it,
        // and prefetching it again cost more than it saved (docs/swarm.md).
        if (pass == 0 && prefetch_ahead_ > 0 && prefetch_ahead_ < end - i) {
          if (laps != nullptr) laps->enter(phases::kPrefetch);
          const std::size_t next = i + prefetch_ahead_;
          for (std::uint32_t r = hot_begin_[next]; r < hot_begin_[next + 1]; ++r) {
            prefetch_region(hot_regions_[r]);
          }
        }
        Player* p = players_[i];
        if (!staged_) {
          if (laps != nullptr) laps->enter(phases::kOther);
          p->step_tc(ctx);
        } else if (pass < stages_[i]) {
          if (laps != nullptr) laps->enter(p->tc_stage_phase(pass));
          p->step_tc_stage(ctx, pass, stages_[i]);
        }
        if (!last_pass) continue;
        if (laps != nullptr) laps->enter(phases::kPublish);
        out[i] = p->state();
        if (details) p->write_detail(write.detail_data(i));
        worker_of_player_[i] = w16;
      }
    }
  }
  if (laps != nullptr) laps->enter(phases::kOther);
}

void FrameScheduler::run_bg(unsigned worker, unsigned workers) {
  // Snapshot k-1, fixed at launch: the TC pass may publish frame k meanwhile.
  const FrameContext ctx{
      bg_frame_, static_cast<double>(bg_frame_) * dt_s_, dt_s_, *bg_previous_, sim_, worker};
  const bool timed = bg_pool_ && bg_timed_ && worker == 0;
  // The steady clock, not the frame's: this job may outlive the run_frame call (and the Clock
  // its caller passed, often a local), since the next frame is what waits for it.
  using Steady = std::chrono::steady_clock;
  const Steady::time_point start = timed ? Steady::now() : Steady::time_point{};
  for (const auto& g : bg_groups_) {
    const auto& due = g.due(bg_frame_);
    const std::size_t end = chunk_begin(due.size(), worker + 1, workers);
    for (std::size_t i = chunk_begin(due.size(), worker, workers); i < end; ++i) {
      due[i].system->update_data(ctx);
    }
  }
  if (timed) {
    bg_ns_ = std::chrono::duration_cast<std::chrono::nanoseconds>(Steady::now() - start).count();
  }
}

}  // namespace aerie::core
