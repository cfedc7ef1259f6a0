#pragma once
// Test helper: where the fdm tests find their data. Everything a test needs is in the
// repository (AERIE_SOURCE_DIR), so a fresh clone passes without ../shared beside it.

#include <string>

namespace aerie::fdm::testing {

// The real-JSBSim reference flights of the Rascal 110 (CSV), with a trailing '/'.
inline std::string data_dir() {
  return std::string(AERIE_SOURCE_DIR) + "/src/aerie/fdm/test/data/jsbsim-rascal/";
}
// Our own Rascal 110 definition (aircraft/rascal110).
inline std::string rascal_dir() {
  return std::string(AERIE_SOURCE_DIR) + "/aircraft/rascal110";
}
// The ArduPilot/FlightGear JSBSim model the reference flights were made with (test data only;
// see data/rascal110-jsbsim/README.md for its origin and licence).
inline std::string reference_model_path() {
  return std::string(AERIE_SOURCE_DIR) +
         "/src/aerie/fdm/test/data/rascal110-jsbsim/Rascal110-JSBSim.xml";
}

}  // namespace aerie::fdm::testing
