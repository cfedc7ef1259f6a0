#pragma once
// Player: a simulated entity (aircraft, target, marker) in the simulation's `players` list.
//
// Slots (OpenEaagles names): id, type, side, initXPos / initYPos (north / east offsets from
// the simulation's reference point) or initLatitude / initLongitude, initAlt, initHeading,
// initVelocity, and `systems`, the list of systems it owns.
//
// Every frame the scheduler runs the player's time-critical step (step_tc, in stages: see
// tc_stages), which applies nothing itself and calls the virtual update_tc(ctx). The base
// update_tc runs the player's systems in order and then moves the player at constant velocity
// along its heading in the reference point's tangent plane. Derived players (e.g. a UAV whose
// flight model system writes the state) override update_tc, or split it in stages.
// A player writes only its own state(); other players are seen through ctx.previous.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "aerie/core/component.hpp"
#include "aerie/core/phase_timer.hpp"
#include "aerie/core/slot.hpp"
#include "aerie/core/snapshot.hpp"
#include "aerie/core/system.hpp"

namespace aerie::core {

class Station;

// Where a player's state comes from when it is not simulated here (a federation's other node
// owns it, disnet/remote_player.hpp): step_tc calls update_state instead of update_tc, so the
// player's own systems no longer move it. Set up before the first frame; main thread only.
class StateSource {
 public:
  virtual ~StateSource() = default;
  virtual void update_state(const FrameContext& ctx, PlayerState& state) = 0;
  // As System::needs_fixed_tc_worker, for what update_state does.
  virtual bool needs_fixed_tc_worker() const { return false; }
  // As System::hot_memory, for what update_state touches every frame.
  virtual void hot_memory(HotMemory& /*out*/) const {}
};

class Player : public Component {
 public:
  static void declare_slots(SlotTable<Player>& t);

  std::uint32_t id() const { return id_; }
  const std::string& player_type() const { return type_; }
  Side side() const { return side_; }
  // Tags published in PlayerState::flags (bits of player_flags::kTagMask) that tell players
  // apart for the layers above; the core gives none.
  virtual std::uint8_t tags() const { return 0; }

  // Initial conditions, SI.
  double init_north_m() const { return init_north_m_; }
  double init_east_m() const { return init_east_m_; }
  bool has_init_lat_lon() const;
  double init_lat_rad() const { return init_lat_rad_; }
  double init_lon_rad() const { return init_lon_rad_; }
  double init_alt_m() const { return init_alt_m_; }
  double init_heading_rad() const { return init_heading_rad_; }
  double init_velocity_mps() const { return init_velocity_mps_; }

  // The player's live state: written only by this player during its update.
  const PlayerState& state() const { return state_; }
  PlayerState& state() { return state_; }

  // Position in the snapshot (the order of the scenario's players list).
  std::size_t index() const { return index_; }
  Simulation* simulation() const { return simulation_; }
  Station* station() const;
  // Every system of this player, nested ones included, in tree order. The base update_tc runs
  // the direct ones (from any slot, in source order); a system runs the systems nested in it.
  const std::vector<System*>& systems() const { return all_systems_; }

  // A player that stands for others (e.g. a randomly placed swarm) returns them here; they
  // replace it in the simulation's players list when the simulation is initialised, before
  // any reset, and it keeps owning them. The default: the player itself.
  virtual std::vector<Player*> expand(Simulation& /*sim*/, std::uint64_t /*seed*/) {
    return {this};
  }

  // Called once by Simulation::initialize: links the player and its systems to the tree and
  // sets the state from the initial conditions. Overrides call the base first.
  virtual void reset(Simulation& sim, std::size_t index, std::uint16_t type_index);

  // Fills this player's detail record in the snapshot being written (detail.size() bytes, as
  // reserved with Simulation::reserve_player_detail): called by the scheduler right after
  // step_tc, on the same thread, so it may read what the player's own update wrote; never
  // what background work writes at the same time (stage it and publish it in apply_staged).
  // Called only when some player reserved a detail; the default leaves the bytes as they are
  // (zero). Write all of them or none, so the published bytes never depend on the frame.
  virtual void write_detail(std::span<std::byte> /*detail*/) const {}
  // What the player does, in a word or two, for the views (e.g. "navigator"); the core's
  // default is its type name.
  virtual std::string role() const { return std::string(type_name()); }
  // How the views name it: its label in the scenario (`uav7:`), else its type and id.
  std::string callsign() const;

  // Frame k's time-critical step: every stage (below) in order.
  void step_tc(const FrameContext& ctx) {
    const unsigned stages = tc_stages();
    for (unsigned stage = 0; stage < stages; ++stage) step_tc_stage(ctx, stage, stages);
  }
  // The step in stages, for the scheduler: it runs stage s of every player of a claimed chunk
  // before stage s + 1 of any (scheduler.hpp), so that each stage's code and the data its
  // players share (a flight model's tables) stay in the caches from one player to the next,
  // instead of being evicted by the other stages' at every player. Results do not change:
  // a player's stages still run in order, and it reads other players only in ctx.previous.
  // 1 for a player fed from elsewhere, else update_tc_stages(); fixed after reset.
  unsigned tc_stages() const { return state_source_ != nullptr ? 1U : update_tc_stages(); }
  // The phase (phase_timer.hpp) a stage's time is charged to on a timed frame: the
  // scheduler laps when it changes, once per stage of a chunk rather than once per player.
  // "other" for a player fed from elsewhere, else update_tc_stage_phase(stage).
  PhaseId tc_stage_phase(unsigned stage) const {
    return state_source_ != nullptr ? phases::kOther : update_tc_stage_phase(stage);
  }
  // Stage `stage` of `stages` (== tc_stages()); the last one stamps the state's time.
  void step_tc_stage(const FrameContext& ctx, unsigned stage, unsigned stages) {
    if (state_source_ != nullptr) {
      state_source_->update_state(ctx, state_);
    } else {
      update_tc_stage(ctx, stage);
    }
    if (stage + 1 == stages) state_.time_s = ctx.time_s;
  }
  // Adds the memory step_tc touches every frame (hot_memory.hpp), after reset: the scheduler
  // prefetches the next player's while one runs. The default: the Player part of the object
  // and what its direct systems add; a derived player adds its whole object.
  virtual void hot_memory(HotMemory& out) const;
  // What step_tc touches now: hot_memory(), or with a state source only the Player part and
  // what the source adds (the player's own systems do not run).
  void step_hot_memory(HotMemory& out) const;
  // Whether step_tc must run on the same time-critical worker every frame (see
  // System::needs_fixed_tc_worker): the default asks the state source and every system.
  virtual bool needs_fixed_tc_worker() const;
  // See StateSource; null (the default) simulates the player here. Not owned.
  void set_state_source(StateSource* source) { state_source_ = source; }
  bool simulated_here() const { return state_source_ == nullptr; }

  void validate(edl::Diagnostics& diags) const override;

 protected:
  // One frame of time-critical work; see the file comment.
  virtual void update_tc(const FrameContext& ctx);
  // The same work in stages (see tc_stages): a player that splits it returns how many
  // stages (1 to 255) and runs stage s in update_tc_stage(ctx, s). The default: one stage,
  // update_tc.
  virtual unsigned update_tc_stages() const { return 1; }
  virtual void update_tc_stage(const FrameContext& ctx, unsigned /*stage*/) { update_tc(ctx); }
  // See tc_stage_phase. The default: "other" (a player that laps itself in update_tc keeps
  // its own phases).
  virtual PhaseId update_tc_stage_phase(unsigned /*stage*/) const { return phases::kOther; }
  void update_systems_tc(const FrameContext& ctx) {
    for (System* s : tc_systems_) s->update_tc(ctx);
  }
  // Straight-line motion at the current NED velocity; updates lat/lon/alt.
  void integrate_constant_velocity(double dt_s);

 private:
  std::uint32_t id_ = 0;
  std::string type_;
  Side side_ = Side::Blue;
  double init_north_m_ = 0.0;
  double init_east_m_ = 0.0;
  double init_lat_rad_ = 0.0;
  double init_lon_rad_ = 0.0;
  double init_alt_m_ = 0.0;
  double init_heading_rad_ = 0.0;
  double init_velocity_mps_ = 0.0;
  std::vector<System*> systems_slot_;  // the `systems` slot: direct children

  PlayerState state_{};
  StateSource* state_source_ = nullptr;
  Simulation* simulation_ = nullptr;
  std::size_t index_ = 0;
  std::vector<System*> all_systems_;
  std::vector<System*> tc_systems_;
};

}  // namespace aerie::core
