#pragma once
// Shared by `aerie fly` and `aerie trim`: loading an aircraft for a command, with the load
// report on stderr.

#include <iostream>
#include <memory>
#include <string>

#include "aerie/fdm/aircraft.hpp"

namespace aerie::app {

inline std::shared_ptr<const fdm::AircraftModel> load_aircraft_for_cli(const std::string& path) {
  fdm::LoadReport report;
  auto model = fdm::AircraftModel::load(path, report);
  if (!report.diagnostics().empty()) std::cerr << report.format();
  if (!model) std::cerr << "aerie: cannot load aircraft " << path << "\n";
  return model;
}

}  // namespace aerie::app
