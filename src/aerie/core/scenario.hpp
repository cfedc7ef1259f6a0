#pragma once
// Loading a scenario: read the file (EDL reader), build the tree (Factory), report problems.
//
// The top-level form is a Station, or a bare Simulation, which gets a default Station.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/core/station.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/edl/source.hpp"

namespace aerie::core {

// Builds the tree of a parsed document. Null when there were errors (all in `diags`).
std::unique_ptr<Station> build_scenario(const edl::Document& doc, const edl::SourceManager& sources,
                                        edl::Diagnostics& diags);

// A scenario read and built, with the files it came from and every message about it.
struct LoadedScenario {
  edl::SourceManager sources;
  edl::Diagnostics diags;
  std::unique_ptr<Station> station;      // null when it could not be built
  std::vector<std::string> macros_read;  // edl::Document::macros_read (sorted)

  bool ok() const { return station != nullptr && !diags.has_errors(); }
  std::string messages() const { return diags.format(sources); }
  Simulation& sim() const;
  // Every file that was read (the scenario and its includes), for outputs that must not
  // overwrite them.
  std::vector<std::filesystem::path> files() const;
};

// Reads and builds a scenario file, or EDL text shown in messages as `name`.
std::unique_ptr<LoadedScenario> load_scenario(const std::filesystem::path& file,
                                              const edl::ReadOptions& options);
std::unique_ptr<LoadedScenario> load_scenario_text(std::string_view text, std::string_view name,
                                                   const edl::ReadOptions& options = {});

// Reads and builds a scenario file. Null when there were errors (all in `diags`).
std::unique_ptr<Station> load_scenario(const std::filesystem::path& file,
                                       const edl::ReadOptions& options, edl::SourceManager& sources,
                                       edl::Diagnostics& diags);

}  // namespace aerie::core
