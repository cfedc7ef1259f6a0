#pragma once
// The outputs of `run` and `sweep` and the run itself with its I/O handlers (and DisNetIO's
// part of the summary). The flags
// (--stats, --frames-csv, --summary, --trajectories) are shortcuts that add the same handlers
// a scenario can list in its Station's `ioHandlers`. Header-only, as scenario_options.hpp.

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "aerie/core/errors.hpp"
#include "aerie/core/factory.hpp"
#include "aerie/core/output_handlers.hpp"
#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/disnet/dis_net_io.hpp"
#include "aerie/flight/swarm_outputs.hpp"
#include "number_options.hpp"
#include "scenario_options.hpp"

namespace aerie::app {

struct OutputFlags {
  std::string stats;         // StatsWriter
  std::string frames_csv;    // FrameLogWriter
  std::string summary;       // SummaryWriter file
  std::string trajectories;  // TrajectoryWriter
  double trajectory_rate_hz = 1.0;
  std::string metrics;                    // SummaryWriter metrics file
  std::vector<std::string> metric_types;  // RunMetric types to add to it
};

inline void add_output_options(CLI::App& sub, OutputFlags& f) {
  sub.add_option("--stats", f.stats, "Write the frame statistics as JSON to FILE (StatsWriter)")
      ->type_name("FILE");
  sub.add_option("--frames-csv", f.frames_csv,
                 "Write one row per frame (frame,sim_time_s,update_ms,lag_ms,late) to FILE "
                 "(FrameLogWriter)")
      ->type_name("FILE");
  sub.add_option("--summary", f.summary,
                 "Write the swarm summary (separation, near misses, radius, groups, losses) as "
                 "JSON to FILE (SummaryWriter); the summary is printed whenever the scenario has "
                 "UAVs")
      ->type_name("FILE");
  sub.add_option("--trajectories", f.trajectories,
                 "Write every UAV's position and attitude to FILE as CSV (TrajectoryWriter)")
      ->type_name("FILE");
  sub.add_option("--trajectory-rate", f.trajectory_rate_hz,
                 "Rows per UAV per simulated second in --trajectories (default 1)")
      ->check(finite_positive())
      ->type_name("HZ");
  sub.add_option("--metrics", f.metrics,
                 "Write the run's behaviour metrics as JSON to FILE when the run ends "
                 "(docs/experiments.md)")
      ->type_name("FILE");
  sub.add_option(
         "--metric", f.metric_types,
         "Add a user metric (a RunMetric type, e.g. from --plugin) to --metrics; repeatable")
      ->type_name("TYPE")
      ->allow_extra_args(false);
}

// The RunMetric a --metric names, or BadInput naming the registered ones.
inline std::unique_ptr<flight::RunMetric> make_run_metric(const std::string& type) {
  const core::Factory& f = core::Factory::instance();
  const core::TypeInfo* base = f.find("RunMetric");
  const core::TypeInfo* t = f.find(type);
  if (t == nullptr || !f.is_a(*t, base) || !t->create) {
    std::vector<std::string> known;
    for (const core::TypeInfo* i : f.types()) {
      if (i != base && f.is_a(*i, base) && i->create) known.push_back(i->name);
    }
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw core::BadInput("--metric " + type + ": not a RunMetric type (known: " +
                         (list.empty() ? std::string("none; load one with --plugin") : list) + ")");
  }
  return std::unique_ptr<flight::RunMetric>(static_cast<flight::RunMetric*>(t->create().release()));
}

// Adds the handlers the flags ask for; with `print_summary`, a SummaryWriter prints the swarm
// summary at the end even without --summary.
inline void add_output_handlers(core::Station& station, const OutputFlags& f, bool print_summary) {
  if (!f.stats.empty()) {
    auto h = std::make_unique<core::StatsWriter>();
    h->set_file(f.stats);
    station.add_io_handler(std::move(h), "--stats");
  }
  if (!f.frames_csv.empty()) {
    auto h = std::make_unique<core::FrameLogWriter>();
    h->set_file(f.frames_csv);
    station.add_io_handler(std::move(h), "--frames-csv");
  }
  if (!f.metric_types.empty() && f.metrics.empty()) {
    throw core::BadInput("--metric needs --metrics FILE to write its values to");
  }
  if (print_summary || !f.summary.empty() || !f.metrics.empty()) {
    auto h = std::make_unique<flight::SummaryWriter>();
    h->set_file(f.summary);
    h->set_print(print_summary);
    h->set_metrics_file(f.metrics);
    for (const std::string& type : f.metric_types) h->add_metric(make_run_metric(type));
    station.add_io_handler(std::move(h), "--summary");
  }
  if (!f.trajectories.empty()) {
    auto h = std::make_unique<flight::TrajectoryWriter>();
    h->set_file(f.trajectories);
    h->set_rate_hz(f.trajectory_rate_hz);
    station.add_io_handler(std::move(h), "--trajectories");
  }
}

// Every DisNetIO of the Station reports in the run summary's "dis" section (--summary), with
// `timestamps` ("relative" or "absolute"; empty: the scenario's) set first. Set-up, before
// the handlers start. Returns how many there are.
inline int enrol_dis_in_summary(core::Station& station, core::Simulation& sim,
                                const std::string& timestamps = {}) {
  int found = 0;
  for (core::IoHandler* h : station.all_io_handlers()) {
    if (auto* d = dynamic_cast<disnet::DisNetIO*>(h)) {
      if (!timestamps.empty()) d->set_absolute_timestamps(timestamps == "absolute");
      d->enroll_summary(sim);
      ++found;
    }
  }
  return found;
}

// What a run with its handlers gave.
struct RunOutcome {
  core::RunResult result;
  core::StatsSummary stats;
  std::vector<std::string> errors;  // failed writes: exit code 1 after reporting them
  std::string console;              // the handlers' closing text (the swarm summary)
};

// Starts the Station's handlers: throws BadInput before the first frame when one refuses (an
// unwritable file, two outputs naming one file, an output naming the scenario).
inline void start_handlers(core::LoadedScenario& s) {
  s.station->start_io(s.files());
}

// Runs the initialised simulation with its started handlers, and lets every handler finish.
inline RunOutcome run_with_handlers(core::LoadedScenario& s, const std::string& scenario_name,
                                    const core::RunOptions& opt, std::uint64_t seed) {
  core::Station& station = *s.station;
  core::Simulation& sim = s.sim();
  RunOutcome out;
  core::SteadyClock clock;
  core::FrameStats stats(sim.frame_period_s());
  out.result = sim.run(opt, clock, stats);
  out.stats = stats.summarize();
  core::RunReport report;
  report.stats = out.stats;
  report.info = run_info(scenario_name, sim, opt, seed, out.result);
  out.errors = station.finish_io(report);
  out.console = station.io_console_reports();
  return out;
}

}  // namespace aerie::app
