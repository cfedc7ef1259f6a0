#include "aerie/hil/lockstep_stage.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "aerie/flight/uav.hpp"
#include "aerie/hil/pixhawk_ap.hpp"

namespace aerie::hil {

void LockstepStage::enroll(flight::UAV& uav, PixhawkAP& pilot, unsigned tc_threads) {
  if (!uav.simulated_here()) return;  // fed by another node, or already ours
  const unsigned workers = std::max(1U, tc_threads);
  if (groups_.size() < workers) {
    groups_.resize(workers);
    held_.resize(workers);
    stats_.resize(workers);
  }
  auto m = std::make_unique<Member>();
  m->stage = this;
  m->uav = &uav;
  m->pilot = &pilot;
  uav.set_state_source(m.get());
  pilot.drive_steps();
  members_.push_back(std::move(m));
  for (std::size_t w = 0; w < workers; ++w) {
    groups_[w].reserve(members_.size());
    held_[w].reserve(members_.size());
  }
}

void LockstepStage::Member::update_state(const core::FrameContext& ctx,
                                         core::PlayerState& /*state: the UAV writes its own*/) {
  stage->run(ctx, *this);
}

void LockstepStage::run(const core::FrameContext& ctx, Member& m) {
  if (m.done_frame == ctx.frame) return;  // stepped with its group earlier in this frame
  const unsigned w = ctx.worker;
  if (!m.learned) {
    // The first frame: one by one (each UAV's first step waits for its autopilot to connect).
    if (w < groups_.size()) {
      groups_[w].push_back(&m);
      m.worker = w;
      m.learned = true;
    }
    m.done_frame = ctx.frame;
    if (!m.uav->begin_tc(ctx)) {
      do {
        if (!m.pilot->held_step_answered()) m.pilot->flush_links();
        m.pilot->finish_held_step();
      } while (!m.uav->continue_tc(ctx));
    }
    return;
  }
  if (m.worker != w) {
    throw std::logic_error("LockstepStage: a UAV moved from time-critical worker " +
                           std::to_string(m.worker) + " to " + std::to_string(w));
  }
  std::vector<Member*>& held = held_[w];
  Stats& stats = stats_[w];
  ++stats.group_frames;
  held.clear();
  for (Member* x : groups_[w]) {
    if (x->done_frame == ctx.frame) continue;
    x->done_frame = ctx.frame;  // its own step_tc, later in this frame, finds it done
    if (!x->uav->begin_tc(ctx)) held.push_back(x);
  }
  // Round the held UAVs in player order until every one has finished its frame.
  while (!held.empty()) {
    ++stats.rounds;
    stats.held_steps += held.size();
    std::size_t kept = 0;
    for (Member* x : held) {
      if (!x->pilot->held_step_answered()) {
        // About to wait: send what every UAV of the group queued since (their next sensors),
        // so their answers come while this one's does. The transports' first send wakes the
        // I/O thread: the one system call of the wait besides the wait itself.
        for (Member* y : groups_[w]) y->pilot->flush_links();
      }
      x->pilot->finish_held_step();
      if (!x->uav->continue_tc(ctx)) held[kept++] = x;
    }
    held.resize(kept);
  }
}

LockstepStage::Stats LockstepStage::stats() const {
  Stats sum;
  for (const Stats& s : stats_) {
    sum.group_frames += s.group_frames;
    sum.held_steps += s.held_steps;
    sum.rounds += s.rounds;
  }
  return sum;
}

}  // namespace aerie::hil
