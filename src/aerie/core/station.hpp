#pragma once
// Station: the root of the simulation tree (OpenEaagles's Station). Holds the simulation and
// the I/O handlers (network and hardware interfaces; they run on their own thread and meet
// the frame through queues, never on the time-critical path).
//
// Slots: simulation (required), ioHandlers (a list of components, kept for the I/O layer).

#include <vector>

#include "aerie/core/component.hpp"
#include "aerie/core/slot.hpp"

namespace aerie::core {

class Simulation;

class Station final : public Component {
 public:
  static void declare_slots(SlotTable<Station>& t);

  Simulation* simulation() const { return simulation_; }
  const std::vector<Component*>& io_handlers() const { return io_handlers_; }

 private:
  Simulation* simulation_ = nullptr;
  std::vector<Component*> io_handlers_;
};

}  // namespace aerie::core
