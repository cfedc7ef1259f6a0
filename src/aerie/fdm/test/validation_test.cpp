// The four validations of the engine: replay each real-JSBSim reference flight of the Rascal 110
// from its row-0 state and commands through fly() (the `aerie fly` code path) and compare every
// logged frame in the window with the acceptance tolerances (docs/fdm.md, Validation).
#include <gtest/gtest.h>

#include <iostream>

#include "aerie/fdm/aircraft.hpp"
#include "reference_flight.hpp"

namespace aerie::fdm {
namespace {

using testing::Errors;

std::shared_ptr<const AircraftModel> rascal() {
  static std::shared_ptr<const AircraftModel> m = [] {
    LoadReport report;
    auto model = AircraftModel::load(testing::rascal_dir(), report);
    if (!model) std::cerr << report.format();
    return model;
  }();
  return m;
}

void check(const std::string& flight, const std::string& controls, double window_s) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  std::string error;
  const Errors e = testing::replay(*m, flight, controls, window_s, error);
  ASSERT_TRUE(error.empty()) << error;
  std::cout << flight << " (0-" << window_s << " s): " << testing::describe(e) << "\n";
  EXPECT_LE(e.alt_ft, 5.0);
  EXPECT_LE(e.vtrue_kts, 0.5);
  EXPECT_LE(e.phi_deg, 1.0);
  EXPECT_LE(e.theta_deg, 1.0);
  EXPECT_LE(e.psi_deg, 2.0);
  EXPECT_LE(e.pos_ft, 30.0);
  EXPECT_LE(e.rpm_frac, 0.02);
}

TEST(Validation, CruiseMatchesJsbsimFor60s) {
  check("a_cruise", "a_controls", 60.0);
}
TEST(Validation, ElevatorStepMatchesJsbsimFor30s) {
  check("b_elevator_step", "b_controls", 30.0);
}
TEST(Validation, AileronDoubletMatchesJsbsimFor60s) {
  check("c_aileron_doublet", "c_controls", 60.0);
}
TEST(Validation, FullThrottleMatchesJsbsimFor10s) {
  check("e_full_throttle", "e_controls", 10.0);
}
// Beyond the window: the chaotic rolling and looping flight stays on JSBSim's path for
// the whole minute, which only an identical formulation can do.
TEST(Validation, FullThrottleStaysOnJsbsimsPathFor60s) {
  check("e_full_throttle", "e_controls", 60.0);
}

}  // namespace
}  // namespace aerie::fdm
