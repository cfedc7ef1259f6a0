#pragma once
// The grid of an experiment: the values of each varied macro, crossed with each other and with
// the seeds. A run is one point of the grid and one seed; its folder under the experiment's
// runs/ names both, so the folders alone say what each run was (docs/experiments.md).

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aerie::experiment {

// One varied macro: `--vary NAME=V1,V2,...`.
struct Factor {
  std::string name;
  std::vector<std::string> values;
};

// Parses "NAME=V1,V2,..."; throws std::invalid_argument with the reason.
Factor parse_factor(std::string_view text);
// Parses "1-20", "3", "1,4,9-12" into seeds in the order given; throws std::invalid_argument.
std::vector<std::uint64_t> parse_seeds(std::string_view text);

struct PlannedRun {
  std::vector<std::pair<std::string, std::string>> point;  // (macro, value), in factor order
  std::uint64_t seed = 0;
  std::size_t point_index = 0;  // index of `point` in the grid, for aggregation
  std::string folder;           // relative to the experiment folder: runs/<point>/seed-<seed>
};

// Every point of the grid, the first factor varying slowest; then each point times each seed.
// Throws std::invalid_argument on a macro varied twice or a grid of no point.
std::vector<PlannedRun> expand(const std::vector<Factor>& factors,
                               const std::vector<std::uint64_t>& seeds);

// The folder name of a grid point: NAME=VALUE joined by '+', each byte outside [A-Za-z0-9._-]
// written as '%XX', so that distinct points always have distinct folders.
std::string point_folder(const std::vector<std::pair<std::string, std::string>>& point);

}  // namespace aerie::experiment
