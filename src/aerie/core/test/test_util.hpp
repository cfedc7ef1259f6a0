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

struct Loaded {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  std::unique_ptr<Station> station;

  std::string messages() const { return diags.format(sources); }
  Simulation& sim() const { return *station->simulation(); }
};

inline std::unique_ptr<Loaded> load_text(std::string_view text,
                                         std::string_view name = "test.edl") {
  auto out = std::make_unique<Loaded>();
  edl::ReadOptions options;
  auto doc = edl::read_string(text, name, options, out->sources, out->diags);
  if (doc) out->station = build_scenario(*doc, out->sources, out->diags);
  return out;
}

}  // namespace aerie::core::testing
