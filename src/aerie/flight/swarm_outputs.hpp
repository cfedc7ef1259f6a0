#pragma once
// The swarm layer's run outputs, as frame observers of a simulation (they run on the main
// thread after each published frame, outside the timed update):
//  - SummaryObserver feeds a SwarmSummary (see swarm_summary.hpp) from every snapshot;
//  - TrajectoryWriter writes every UAV's position and attitude at a chosen rate to CSV.
//    Formatting and file I/O run on a writer thread fed by a queue, off the frame path; the
//    frame only copies the UAVs' rows into a recycled buffer.
// SwarmOutputs bundles both for `aerie run --summary FILE --trajectories FILE`.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "aerie/core/simulation.hpp"
#include "aerie/flight/swarm_summary.hpp"

namespace aerie::flight {

class SummaryObserver final : public core::FrameObserver {
 public:
  // `sim` must be initialised (its players are final).
  SummaryObserver(const core::Simulation& sim, SummarySettings settings = {});
  void on_start(const core::Snapshot& initial) override { on_frame(initial, {}); }
  void on_frame(const core::Snapshot& published, const core::FrameRecord& timing) override;
  const SwarmSummary& summary() const { return summary_; }

 private:
  SwarmSummary summary_;
  std::vector<std::uint8_t> swarming_;  // by snapshot index
  SummaryFrame frame_;
};

class TrajectoryWriter final : public core::FrameObserver {
 public:
  struct Row {
    double time_s;
    std::uint32_t id;
    double lat_deg, lon_deg, alt_m, north_m, east_m, down_m, phi_deg, theta_deg, psi_deg, tas_mps;
  };
  // Opens `path` (throws std::runtime_error if it cannot) and writes a row per UAV every
  // 1/rate_hz of simulated time (every frame if the rate is at least the frame rate).
  TrajectoryWriter(const std::string& path, double rate_hz);
  ~TrajectoryWriter() override;
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;

  void on_start(const core::Snapshot& initial) override { on_frame(initial, {}); }
  void on_frame(const core::Snapshot& published, const core::FrameRecord& timing) override;
  // Writes what is queued and closes the file.
  void finish();
  std::uint64_t rows_written() const;

 private:
  void run();

  std::ofstream out_;
  double period_s_;
  double next_s_ = 0.0;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::vector<Row>> queue_;
  std::vector<std::vector<Row>> free_;
  bool done_ = false;
  std::uint64_t rows_ = 0;
  std::thread thread_;
};

struct SwarmOutputOptions {
  std::string summary_json;   // empty: no file
  bool print_summary = true;  // print the summary text at the end
  std::string trajectories_csv;
  double trajectory_rate_hz = 1.0;
  SummarySettings summary;
};

// Attaches the observers to an initialised simulation; finish() writes the files and
// returns the summary text (empty if there are no UAVs).
class SwarmOutputs final {
 public:
  SwarmOutputs(core::Simulation& sim, const SwarmOutputOptions& options);
  std::string finish();
  const SummaryObserver* summary() const { return summary_.get(); }

 private:
  SwarmOutputOptions options_;
  std::unique_ptr<SummaryObserver> summary_;
  std::unique_ptr<TrajectoryWriter> trajectories_;
  bool any_uav_ = false;
};

}  // namespace aerie::flight
