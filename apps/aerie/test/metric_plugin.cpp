// A user metric as a swarm developer writes one (docs/experiments.md): one file, built as a
// plugin, loaded with --plugin and named with --metric. It reports the highest altitude any UAV
// reached and the frames it saw, so a test can tell it was fed every frame.
#include <algorithm>
#include <limits>

#include "aerie/core/factory.hpp"
#include "aerie/core/plugin.hpp"
#include "aerie/flight/run_metric.hpp"

AERIE_DECLARE_PLUGIN()

namespace {

class MaxAltitude final : public aerie::flight::RunMetric {
 public:
  void observe(const aerie::core::Snapshot& s) override {
    ++frames_;
    for (const aerie::core::PlayerState& p : s.players()) max_m_ = std::max(max_m_, p.alt_m);
  }
  std::vector<Value> values() const override {
    return {{"max_altitude_m", max_m_}, {"max_altitude_frames", static_cast<double>(frames_)}};
  }

 private:
  double max_m_ = -std::numeric_limits<double>::infinity();
  long frames_ = 0;
};

const aerie::core::Registration<MaxAltitude, aerie::flight::RunMetric> kMaxAltitudeType{
    "MaxAltitude", "Test metric: the highest altitude of any player over the run"};

}  // namespace
