#include "aerie/core/phase_timer.hpp"

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace aerie::core {

thread_local constinit PhaseLaps* t_phase_laps = nullptr;

namespace {
struct Registry {
  std::mutex mutex;
  std::vector<std::string> names{"other",      "agents_applied", "snapshot_publish", "wait",
                                 "background", "handoff",        "prefetch"};
};
Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

PhaseId register_phase(std::string_view name) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = std::find(r.names.begin(), r.names.end(), name);
  if (it != r.names.end()) return static_cast<PhaseId>(it - r.names.begin());
  if (r.names.size() >= kMaxPhases) {
    throw std::length_error("register_phase: more than " + std::to_string(kMaxPhases) +
                            " timing phases");
  }
  r.names.emplace_back(name);
  return static_cast<PhaseId>(r.names.size() - 1);
}

std::vector<std::string> phase_names() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.names;
}

bool phase_after_update(PhaseId id) {
  return id == phases::kBackground || id == phases::kHandoff;
}

}  // namespace aerie::core
