#pragma once
// Service: state that the systems of one simulation share (an aircraft model cache, the
// neighbour index of the published snapshot), owned by the Simulation and found by type:
//
//   SwarmWorld& world = sim.service<SwarmWorld>();   // in a reset(): created on first use
//
// Services are created during set-up (Simulation::initialize, on the main thread) and live as
// long as the simulation; systems keep the reference they got. Nothing is found by scanning
// players or built lazily under a lock during a frame: a service that prepares data for the
// background pass does it in before_background(), an explicit stage of the frame.

#include <string>
#include <utility>
#include <vector>

#include "aerie/core/snapshot.hpp"

namespace aerie::core {

class Service {
 public:
  Service() = default;
  Service(const Service&) = delete;
  Service& operator=(const Service&) = delete;
  virtual ~Service();

  // Main thread, at the start of frame k when background work is due at k, before it starts:
  // prepare what it will read from `previous` (snapshot k-1). Inside the timed update.
  virtual void before_background(const Snapshot& /*previous*/) {}

  // What the service adds to the run summary (--summary), as a JSON text under
  // summary_key(), read after the last frame; empty (the default): nothing. Hardware in the
  // loop reports its links and counters here.
  virtual std::string summary_key() const { return {}; }
  virtual std::string summary_json() const { return {}; }
  // What the service adds to the run's metrics (--metrics, an experiment's runs.csv): names
  // (letters, digits, '_') and numbers, read after the last frame; none by default. Hardware
  // in the loop reports its link losses here.
  using Metric = std::pair<std::string, double>;
  virtual std::vector<Metric> run_metrics() const { return {}; }
};

}  // namespace aerie::core
