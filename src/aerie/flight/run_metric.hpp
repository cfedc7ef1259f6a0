#pragma once
// RunMetric: a user's own behaviour metric of a run, one class in one file, registered with the
// factory like an agent and loaded with --plugin:
//
//   class MaxAltitude final : public aerie::flight::RunMetric {
//     void observe(const aerie::core::Snapshot& s) override { ... }
//     std::vector<Value> values() const override { return {{"max_altitude_m", max_}}; }
//   };
//   const aerie::core::Registration<MaxAltitude, aerie::flight::RunMetric> kType{"MaxAltitude",
//   "..."};
//
// `aerie run --metrics FILE --metric MaxAltitude` (or `( SummaryWriter metrics: { ( MaxAltitude ) }
// )` in a scenario) feeds it every published frame, in order, on the summary's thread, and
// writes its values beside the built-in metrics; `aerie experiment` puts them in runs.csv and
// summary.csv. A value that is not finite is written as "no value" (JSON null, empty CSV cell).

#include <string>
#include <utility>
#include <vector>

#include "aerie/core/component.hpp"
#include "aerie/core/snapshot.hpp"

namespace aerie::core {
class Simulation;
}

namespace aerie::flight {

class RunMetric : public core::Component {
 public:
  using Value = std::pair<std::string, double>;

  // Once before the first frame (the players are initialised).
  virtual void begin(const core::Simulation& /*sim*/) {}
  // Every published frame, the initial one (frame 0) first.
  virtual void observe(const core::Snapshot& published) = 0;
  // At the end of the run: names (letters, digits, '_') and values.
  virtual std::vector<Value> values() const = 0;
};

}  // namespace aerie::flight
