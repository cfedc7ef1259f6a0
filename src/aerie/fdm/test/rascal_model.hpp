#pragma once
// Test helper: our Rascal 110 (aircraft/rascal110) loaded once per test program, its XML text,
// and trim requests at the reference flights' place (psi 30 deg), for the tests that fly it.

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/trim.hpp"
#include "test_data.hpp"

namespace aerie::fdm::testing {

inline std::string rascal_xml() {
  std::ifstream in(rascal_dir() + "/rascal110.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::shared_ptr<const AircraftModel> rascal() {
  static std::shared_ptr<const AircraftModel> m = [] {
    LoadReport report;
    auto model = AircraftModel::load(rascal_dir(), report);
    EXPECT_FALSE(report.has_errors()) << report.format();
    return model;
  }();
  return m;
}

// The Rascal with `function_xml` (one <function>) first in its aerodynamics: a probe that makes
// the model read slots it would not read otherwise, so that its steps store them. Null, with a
// test failure, when the text does not load.
inline std::shared_ptr<const AircraftModel> rascal_reading(const std::string& function_xml) {
  std::string xml = rascal_xml();
  const std::string tag = "<aerodynamics>";
  const std::size_t at = xml.find(tag);
  EXPECT_NE(at, std::string::npos) << "rascal110.xml has no " << tag;
  if (at == std::string::npos) return nullptr;
  xml.insert(at + tag.size(), function_xml);
  LoadReport report;
  auto model = AircraftModel::load_string(xml, rascal_dir(), report);
  EXPECT_NE(model, nullptr) << report.format();
  return model;
}

inline TrimRequest request(double kts, double alt_ft, double turn = 0.0) {
  TrimRequest r;
  r.vtrue_kts = kts;
  r.alt_msl_ft = alt_ft;
  r.lat_deg = 39.0084648;
  r.lon_deg = -104.8887177;
  r.psi_deg = 30.0;
  r.turn_rate_deg_s = turn;
  return r;
}

}  // namespace aerie::fdm::testing
