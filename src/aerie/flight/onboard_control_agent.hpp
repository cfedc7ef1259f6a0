#pragma once
// OnboardControlAgent (OCA): the sandbox where swarm algorithms live (thesis 3.1). Derive
// from it, implement decide(), register the class, and use it from a scenario as a UAV's
// `oca`.
//
// Scheduling (deterministic for any number of threads): the agent runs in the background
// pass at `rate` (0.2 to 50 Hz). An agent due at frame k sees snapshot k-1 (its own state
// and everybody else's as published at the end of frame k-1); the waypoint it returns
// takes effect at the start of frame k+1. Agents of one rate are spread evenly over the
// frames of their period by their player's index (the core's rule), so 5,000 agents at
// 0.2 Hz run 20 a frame rather than 5,000 every 250th frame. The first decision does not wait
// for that phase (up to 5 s at 0.2 Hz, long enough for UAVs started 100 m apart head-on to
// meet): it comes within `firstDecisionWithin` (1 s) of the start, spread over its frames by
// player index, and the regular phase follows.
//
// What decide() sees (AgentView): its own published state, the time, and neighbour queries
// (players within a range, optionally only UAVs or one side) answered from an index built
// once per frame for all agents; means over a range that spans the field come from
// aggregates, so they cost O(cells), not O(N). decide() must only read the view and write
// the agent's own members.

#include <cstdint>

#include "aerie/core/slot.hpp"
#include "aerie/core/snapshot.hpp"
#include "aerie/core/system.hpp"
#include "aerie/flight/neighbour_index.hpp"

namespace aerie::flight {

class SwarmWorld;
class UAV;
struct UavDetail;

struct AgentView {
  const core::PlayerState& own;
  const core::Snapshot& snapshot;
  const NeighbourIndex& index;
  std::uint32_t self;  // own slot in the index
  const SwarmWorld& world;
  double time_s;  // time of the snapshot

  // Calls visit(const Neighbour&) for every player within range_m (not self). Neighbour
  // positions and velocities are in the simulation's NED frame.
  template <class Visit>
  void for_each_neighbour(double range_m, NeighbourFilter filter, Visit&& visit) const {
    index.for_each_within({own.pos_ned_m, range_m, filter, self}, visit);
  }
  NeighbourSums neighbour_sums(double range_m, NeighbourFilter filter = {}) const {
    return index.sums_within({own.pos_ned_m, range_m, filter, self});
  }
  // The published state of the player behind an index slot (Neighbour::index).
  const core::PlayerState& player(std::uint32_t slot) const;
};

class OnboardControlAgent : public core::System {
 public:
  static void declare_slots(core::SlotTable<OnboardControlAgent>& t);

  double background_rate_hz() const override { return rate_hz_; }
  double background_first_run_within_s() const override { return first_decision_within_s_; }
  void reset(core::Simulation& sim) override;
  void update_data(const core::FrameContext& ctx) final;
  void apply_staged(const core::FrameContext& ctx) final;

  // True once a waypoint of this agent has reached the autopilot.
  bool has_waypoint() const { return applied_; }
  // The last waypoint decided (NED from the reference point), and how many decisions so far.
  const Vec3& last_waypoint_ned_m() const { return last_; }
  std::uint64_t decisions() const { return decisions_; }

  // Adds what the agent publishes for the views to its UAV's detail record (uav_detail.hpp),
  // e.g. the Reynolds vectors. Called from the time-critical pass while the background pass
  // may be running decide(): read only what publish_staged() copied, never what decide()
  // writes. The default adds nothing.
  virtual void write_detail(UavDetail& /*detail*/) const {}

 protected:
  // The algorithm: from the view, set `waypoint_ned_m` and return true, or return false to
  // leave the autopilot's waypoint as it is.
  virtual bool decide(const AgentView& view, Vec3& waypoint_ned_m) = 0;
  // Main thread, at the start of the frame where a decision takes effect (no background work
  // runs then): publish what decide() staged beside the waypoint, for write_detail.
  virtual void publish_staged() {}
  // The shortest range the agent queries, used as the index's cell size (0: no preference).
  virtual double preferred_cell_m() const { return 0.0; }

 private:
  double rate_hz_ = 0.2;
  double first_decision_within_s_ = 1.0;
  UAV* uav_ = nullptr;
  SwarmWorld* world_ = nullptr;
  Vec3 staged_;
  bool staged_valid_ = false;
  bool applied_ = false;
  Vec3 last_;
  std::uint64_t decisions_ = 0;
};

}  // namespace aerie::flight
