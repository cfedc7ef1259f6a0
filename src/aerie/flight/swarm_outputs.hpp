#pragma once
// The swarm layer's run outputs, as I/O handlers (core/io_handler.hpp): each runs on its own
// thread and gets every snapshot it asks for, in order, so the files are complete and the same
// for any number of threads. A scenario lists them in its Station's `ioHandlers`; the command
// line's --summary and --trajectories add the same handlers.
//
//   ioHandlers: { ( TrajectoryWriter file: "tracks.csv" rate: ( Hertz 1 ) )
//                 ( SummaryWriter file: "summary.json" ) }
//
//  - SummaryWriter feeds a SwarmSummary (swarm_summary.hpp) from every snapshot, writes it as
//    JSON to `file` (if given) when the run ends and prints it (unless print: false).
//  - TrajectoryWriter writes every UAV's position and attitude as CSV every 1/rate seconds of
//    simulated time, as the run goes (an interrupted run keeps what was published).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "aerie/core/io_handler.hpp"
#include "aerie/core/output_file.hpp"
#include "aerie/core/service.hpp"
#include "aerie/flight/run_metric.hpp"
#include "aerie/flight/swarm_summary.hpp"

namespace aerie::flight {

class SummaryWriter final : public core::IoHandler {
 public:
  static void declare_slots(core::SlotTable<SummaryWriter>& t);

  Delivery delivery() const override { return Delivery::Every; }
  // The summary reads states only; a user metric may read the UAV detail.
  bool reads_details() const override { return !metrics_.empty(); }
  std::vector<std::filesystem::path> output_paths() const override;
  void open(const core::Simulation& sim) override;
  void on_start(const core::Snapshot& initial) override { on_snapshot(initial, {}); }
  void on_snapshot(const core::Snapshot& published, const core::FrameRecord& timing) override;
  void on_finish(const core::RunReport& report) override;
  std::string console_report() const override;

  void set_file(std::string file) { file_ = std::move(file); }
  // The run's metrics (SwarmSummary::metrics and every RunMetric's values) as flat JSON,
  // written whole at the end under a temporary name and renamed: the file exists only for a
  // run that finished, which is how `aerie experiment` knows what to skip when it resumes.
  void set_metrics_file(std::string file) { metrics_file_ = std::move(file); }
  // Adopts a user metric (a RunMetric built by the factory from --metric TYPE).
  void add_metric(std::unique_ptr<RunMetric> metric);
  void set_print(bool print) { print_ = print; }
  // After the run (the handler's thread has ended).
  const SwarmSummary& summary() const { return summary_; }

 private:
  std::string write_metrics() const;

  std::string file_;
  std::string metrics_file_;
  std::vector<RunMetric*> metrics_;  // the `metrics` slot and add_metric, children of this
  bool print_ = true;
  double near_miss_m_ = SummarySettings{}.near_miss_m;
  SummarySettings settings_;
  SwarmSummary summary_;
  std::vector<std::uint8_t> swarming_;    // by snapshot index
  nlohmann::json routes_;                 // navigators' waypoints, written with the summary
  std::vector<core::Service*> services_;  // sections they add (summary_key)
  SummaryFrame frame_;
  bool any_uav_ = false;
  core::OutputFile out_;
};

class TrajectoryWriter final : public core::FileHandler {
 public:
  static void declare_slots(core::SlotTable<TrajectoryWriter>& t);

  Delivery delivery() const override { return Delivery::Every; }
  std::uint64_t stride() const override { return stride_; }
  bool reads_details() const override { return false; }
  void open(const core::Simulation& sim) override;
  void on_start(const core::Snapshot& initial) override { on_snapshot(initial, {}); }
  void on_snapshot(const core::Snapshot& published, const core::FrameRecord& timing) override;
  void on_finish(const core::RunReport& report) override;

  void set_rate_hz(double rate_hz) { rate_hz_ = rate_hz; }
  std::uint64_t rows_written() const { return rows_; }  // after the run

 private:
  double rate_hz_ = 1.0;
  std::uint64_t stride_ = 1;
  std::vector<std::string> roles_;  // by snapshot index (UAV::role)
  std::uint64_t rows_ = 0;
  core::OutputFile out_;
};

}  // namespace aerie::flight
