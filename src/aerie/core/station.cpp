#include "aerie/core/station.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/core/simulation.hpp"

namespace aerie::core {

namespace {
const Registration<Station, Component> kStationType{
    "Station", "Root of the simulation tree: the simulation and the I/O handlers."};
}  // namespace

void Station::declare_slots(SlotTable<Station>& t) {
  t.component("simulation", &Station::simulation_, "The simulation").required();
  t.list("ioHandlers", &Station::io_handlers_,
         "Network and hardware interfaces (run off the time-critical path)");
}

}  // namespace aerie::core
