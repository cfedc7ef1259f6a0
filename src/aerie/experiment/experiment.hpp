#pragma once
// An experiment: one scenario run over a grid of macro values and seeds (grid.hpp), each run
// an `aerie run ... --fast --metrics runs/<point>/seed-<s>/metrics.json` of its own, and the
// CSVs that gather their metrics (docs/experiments.md). The experiment folder holds
//   experiment.json   what was asked (this Spec), so `--collect DIR` and a resume need nothing else
//   runs/<point>/seed-<s>/metrics.json, log.txt   per run; metrics.json appears only when the run
//                     finished, so a run without it is run again on resume; summary.json too
//                     when the Spec asks for summaries
//   runs.csv          one row per finished run: the varied values, the seed, every metric
//   summary.csv       one row per grid point and metric: n, mean, sd, min, max, 95 % CI of the mean

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerie/experiment/grid.hpp"

namespace aerie::experiment {

struct Spec {
  std::string scenario;                   // as given to `aerie run` (absolute)
  std::vector<std::string> defines;       // fixed -D NAME[=VALUE] of every run
  std::vector<std::string> includes;      // -I
  std::vector<std::string> plugins;       // --plugin
  std::vector<std::string> metric_types;  // --metric
  std::vector<Factor> factors;            // --vary
  std::vector<std::uint64_t> seeds;
  double duration_s = 0.0;
  // Each run also writes its run summary (summary.json, as `aerie run --summary`): set when
  // the scenario has a DisNetIO, whose figures only the summary's "dis" section carries.
  bool summaries = false;

  nlohmann::json to_json() const;
  // Throws std::invalid_argument naming the field that is missing or wrong.
  static Spec from_json(const nlohmann::json& j);
};

// The command line of one run, the aerie binary first.
std::vector<std::string> run_argv(const Spec& spec, const PlannedRun& run, const std::string& aerie,
                                  const std::filesystem::path& dir);
// One line of a plan: makes the run's folder, runs it with its output in log.txt.
std::string plan_line(const std::vector<std::string>& argv, const std::filesystem::path& run_dir);
std::string shell_quote(std::string_view word);

std::filesystem::path metrics_path(const std::filesystem::path& dir, const PlannedRun& run);
std::filesystem::path summary_path(const std::filesystem::path& dir, const PlannedRun& run);
bool run_done(const std::filesystem::path& dir, const PlannedRun& run);

struct Collected {
  std::size_t done = 0;              // runs with metrics, in runs.csv
  std::size_t missing = 0;           // runs not (yet) finished
  std::vector<std::string> metrics;  // the metric names, in column order
};
// Reads every finished run's metrics and writes runs.csv and summary.csv in `dir`. Throws
// std::runtime_error naming the file on a metrics file it cannot read or a write that fails.
Collected collect(const Spec& spec, const std::filesystem::path& dir);

// CSV field: quoted when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view s);
// A number as CSV writes it (%.10g); empty for a value that is not finite.
std::string csv_number(double v);

}  // namespace aerie::experiment
