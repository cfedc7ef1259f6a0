#pragma once
// Station: the root of the simulation tree (OpenEaagles's Station). Holds the simulation and
// the I/O handlers: `ioHandlers` (file writers, hardware interfaces) and `networks`
// (OpenEaagles's name for network interfaces such as DIS). The Station starts them with the
// run and stops them after it; each runs on its own thread and meets the frame only through
// its mailbox and input queue (io_handler.hpp), never on the time-critical path.
//
// Slots: simulation (required), ioHandlers, networks (lists of IoHandler).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "aerie/core/component.hpp"
#include "aerie/core/io_handler.hpp"
#include "aerie/core/slot.hpp"

namespace aerie::core {

class Simulation;

class Station final : public Component {
 public:
  static void declare_slots(SlotTable<Station>& t);

  Station();
  ~Station() override;

  Simulation* simulation() const { return simulation_; }
  const std::vector<IoHandler*>& io_handlers() const { return io_handlers_; }
  const std::vector<IoHandler*>& networks() const { return networks_; }

  // A handler the command line adds (e.g. --summary FILE); owned by the Station, named `label`
  // in messages (e.g. "--summary"). Before start_io.
  IoHandler& add_io_handler(std::unique_ptr<IoHandler> handler, std::string label = {});
  // Every handler, in the order they start: ioHandlers, networks, then the added ones.
  std::vector<IoHandler*> all_io_handlers() const;

  // After the simulation is initialised, before its first frame: checks the outputs against
  // each other and against `inputs` (the scenario's files), opens and starts every handler
  // and attaches them to the simulation. Throws BadInput (nothing started) on a refusal.
  void start_io(const std::vector<std::filesystem::path>& inputs);
  // After the run: lets every handler finish and returns their errors (failed writes).
  std::vector<std::string> finish_io(const RunReport& report);
  // After finish_io: each handler's console text, in start order, joined.
  std::string io_console_reports() const;

 private:
  Simulation* simulation_ = nullptr;
  std::vector<IoHandler*> io_handlers_;
  std::vector<IoHandler*> networks_;
  std::vector<IoHandler*> added_;
  std::unique_ptr<IoHub> hub_;
};

}  // namespace aerie::core
