#pragma once
// Loading a scenario: read the file (EDL reader), build the tree (Factory), report problems.
//
// The top-level form is a Station, or a bare Simulation, which gets a default Station.

#include <filesystem>
#include <memory>

#include "aerie/core/station.hpp"
#include "aerie/edl/reader.hpp"
#include "aerie/edl/source.hpp"

namespace aerie::core {

// Builds the tree of a parsed document. Null when there were errors (all in `diags`).
std::unique_ptr<Station> build_scenario(const edl::Document& doc, const edl::SourceManager& sources,
                                        edl::Diagnostics& diags);

// Reads and builds a scenario file. Null when there were errors (all in `diags`).
std::unique_ptr<Station> load_scenario(const std::filesystem::path& file,
                                       const edl::ReadOptions& options, edl::SourceManager& sources,
                                       edl::Diagnostics& diags);

}  // namespace aerie::core
