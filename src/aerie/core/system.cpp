#include "aerie/core/system.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/core/player.hpp"

namespace aerie::core {

namespace {
const Registration<System, Component> kSystemType{
    "System", "A device or function owned by a player. The base System does nothing."};
}  // namespace

void System::declare_slots(SlotTable<System>& /*t*/) {}

Simulation* System::simulation() const {
  return owner_ != nullptr ? owner_->simulation() : nullptr;
}

Station* System::station() const {
  return owner_ != nullptr ? owner_->station() : nullptr;
}

}  // namespace aerie::core
