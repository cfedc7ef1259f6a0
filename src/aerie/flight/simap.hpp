#pragma once
// SimAP: the simulated PID autopilot of the thesis (4.1.1), a SwarmAutopilot. It steers
// toward the waypoint with roll (and coordinated yaw), holds the waypoint's altitude with
// pitch, and holds the throttle constant (100 % by default, as in the thesis) or, with
// airspeedHold, flies a commanded airspeed. The control laws are in simap_law.hpp; every
// gain and limit is a slot, with defaults tuned for the Rascal 110 at 14,000 ft.
// The same class flies navigators and swarming UAVs unchanged.

#include "aerie/core/slot.hpp"
#include "aerie/flight/simap_law.hpp"
#include "aerie/flight/swarm_autopilot.hpp"

namespace aerie::flight {

// The gains are a private base so that their members can be bound as slots directly.
class SimAP final : public SwarmAutopilot, private SimAPGains {
 public:
  static void declare_slots(core::SlotTable<SimAP>& t);

  void engage(VehicleDynamics& vehicle) override;
  void update_tc(const core::FrameContext& ctx) override;
  void hot_memory(core::HotMemory& out) const override { out.add_object(*this); }

  const SimAPGains& gains() const { return *this; }
  SimAPGains& gains() { return *this; }
  const ControlCommands& commands() const { return commands_; }
  // The point actually flown to this frame (the waypoint, or a point on the loiter circle).
  const PilotTarget& target() const { return target_; }
  bool loitering() const { return loitering_; }

 private:
  PilotTarget steer_point(const VehicleState& own);

  SimAPMemory memory_;
  ControlCommands commands_;
  PilotTarget target_;
  bool loitering_ = false;
  Vec3 loiter_centre_;
};

}  // namespace aerie::flight
