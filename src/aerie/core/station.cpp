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
         "Output writers and hardware interfaces (I/O handlers, each on its own thread)");
  t.list("networks", &Station::networks_,
         "Network interfaces, e.g. DIS (I/O handlers, each on its own thread)");
}

Station::Station() = default;

Station::~Station() {
  // Threads end before the handlers and the simulation they read are destroyed.
  if (hub_) {
    if (simulation_ != nullptr) simulation_->attach_io(nullptr);
    hub_->finish({});
  }
}

IoHandler& Station::add_io_handler(std::unique_ptr<IoHandler> handler, std::string label) {
  if (hub_) throw std::logic_error("Station::add_io_handler after start_io");
  auto* h = static_cast<IoHandler*>(adopt(std::move(handler), "(command line)", std::move(label)));
  added_.push_back(h);
  return *h;
}

std::vector<IoHandler*> Station::all_io_handlers() const {
  std::vector<IoHandler*> all = io_handlers_;
  all.insert(all.end(), networks_.begin(), networks_.end());
  all.insert(all.end(), added_.begin(), added_.end());
  return all;
}

void Station::start_io(const std::vector<std::filesystem::path>& inputs) {
  if (hub_) throw std::logic_error("Station::start_io called twice");
  if (simulation_ == nullptr || !simulation_->initialized()) {
    throw std::logic_error("Station::start_io before the simulation is initialised");
  }
  auto hub = std::make_unique<IoHub>(all_io_handlers(), inputs);
  hub->start(*simulation_);
  hub_ = std::move(hub);
  simulation_->attach_io(hub_.get());
}

std::vector<std::string> Station::finish_io(const RunReport& report) {
  if (!hub_) return {};
  simulation_->attach_io(nullptr);
  return hub_->finish(report);
}

std::string Station::io_console_reports() const {
  std::string out;
  for (const IoHandler* h : all_io_handlers()) out += h->console_report();
  return out;
}

}  // namespace aerie::core
