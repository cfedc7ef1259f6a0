#pragma once
// Helpers for core tests: build scenarios from EDL text and inspect their diagnostics.

#include <memory>
#include <string>
#include <string_view>

#include "aerie/core/scenario.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/station.hpp"
#include "aerie/edl/reader.hpp"

namespace aerie::core::testing {

using Loaded = LoadedScenario;

inline std::unique_ptr<Loaded> load_text(std::string_view text,
                                         std::string_view name = "test.edl") {
  return load_scenario_text(text, name);
}

}  // namespace aerie::core::testing
