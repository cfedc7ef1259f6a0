// SimAP's control laws flying the real Rascal 110 flight model (no simulation tree): the
// laws are tuned here, and the acceptance figures are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "aerie/base/geodesy.hpp"
#include "aerie/base/units.hpp"
#include "aerie/fdm/aircraft.hpp"
#include "aerie/flight/simap_law.hpp"

namespace aerie::flight {
namespace {

using units::deg_to_rad;
using units::kFootToMeter;

constexpr double kLat = 39.0084648, kLon = -104.8887177;

std::shared_ptr<const fdm::AircraftModel> rascal() {
  static std::shared_ptr<const fdm::AircraftModel> model = [] {
    fdm::LoadReport report;
    auto m = fdm::AircraftModel::load(AERIE_SOURCE_DIR "/aircraft/rascal110", report);
    EXPECT_TRUE(m) << report.format();
    return m;
  }();
  return model;
}

// One Rascal under SimAP, stepped at 120 Hz with the autopilot at 50 Hz.
struct Flight {
  std::shared_ptr<const fdm::AircraftModel> model = rascal();
  fdm::AircraftState state;
  geo::LocalFrame frame{{deg_to_rad(kLat), deg_to_rad(kLon), 0.0}};
  SimAPGains gains;
  SimAPMemory memory;
  std::uint64_t steps = 0;
  std::uint64_t frames = 0;
  fdm::FlightData data;

  // Starts from the reference flights' trimmed state (45 kt, 14,000 ft, heading north; the
  // figures of ../shared/reference/jsbsim-rascal/README.md), so the test does not depend
  // on the trim routine.
  Flight() {
    fdm::InitialState ic;
    ic.lat_deg = kLat;
    ic.lon_deg = kLon;
    ic.alt_msl_ft = 14000.0;
    ic.phi_rad = deg_to_rad(-0.012540903141154299);
    ic.theta_rad = deg_to_rad(0.78155689352741142);
    ic.uvw_fps = {75.944377543555646, -3.9444196770129294e-05, 1.0360018433783154};
    ic.prop_rpm = 4336.4517131537532;
    ic.controls = {0.027093252546266506, -0.16341852628858583, 0.023552712669175253,
                   0.15552751661017611};
    state = model->make_state();
    model->initialize(state, ic);
    memory.reset(
        {ic.controls.aileron, ic.controls.elevator, ic.controls.rudder, ic.controls.throttle},
        ic.theta_rad);
    data = model->data(state);
  }
  double alt_m() const { return data.alt_geod_ft * kFootToMeter; }
  Vec3 ned() const {
    return frame.to_ned({deg_to_rad(data.lat_deg), deg_to_rad(data.lon_deg), alt_m()});
  }
  void frame_step(const PilotTarget& target) {
    const Vec3 p = ned();
    PilotInput in{p.x,
                  p.y,
                  alt_m(),
                  deg_to_rad(data.phi_deg),
                  deg_to_rad(data.theta_deg),
                  deg_to_rad(data.psi_deg),
                  data.pqr_rad_s.x,
                  data.pqr_rad_s.y,
                  data.pqr_rad_s.z,
                  units::kt_to_mps(data.vtrue_kts),
                  data.vned_fps * kFootToMeter};
    const ControlCommands c = simap_step(gains, memory, in, target, 0.02);
    model->set_controls(state, {c.aileron, c.elevator, c.rudder, c.throttle});
    ++frames;
    const double t_end = static_cast<double>(frames) * 0.02;
    while (static_cast<double>(steps) / 120.0 < t_end - 1e-9) {
      model->step(state, 1.0 / 120.0);
      ++steps;
    }
    data = model->data(state);
  }
};

TEST(SimAPFlight, CapturesAWaypoint2kmAwayThenHoldsAltitude) {
  // Start heading north at 14,000 ft; the waypoint is 2 km to the east-south-east and
  // 300 ft higher, so the autopilot has to turn through more than 90 degrees and climb.
  for (double throttle : {1.0, -1.0}) {
    Flight f;
    if (throttle < 0.0) {
      f.gains.airspeed_hold = true;  // and the airspeed-hold variant
    } else {
      f.gains.throttle = throttle;
    }
    const double target_alt_m = 14300.0 * kFootToMeter;
    const Vec3 wp = Vec3{-500.0, 1936.0, 0.0};  // 2.0 km from the start
    ASSERT_NEAR(norm(wp), 2000.0, 1.0);
    double capture_s = -1.0;
    for (int k = 0; k < 120 * 50 && capture_s < 0.0; ++k) {
      f.frame_step({wp.x, wp.y, target_alt_m});
      const Vec3 p = f.ned();
      if (std::hypot(p.x - wp.x, p.y - wp.y) < 100.0) capture_s = k * 0.02;
    }
    ASSERT_GT(capture_s, 0.0) << "throttle " << throttle;
    EXPECT_LT(capture_s, 120.0);
    // Then hold the altitude within 50 ft from the capture on, through a 135 degree turn
    // toward a far point and 3 minutes of flight.
    const Vec3 far = Vec3{30000.0, -30000.0, 0.0};
    double worst_ft = 0.0;
    for (int k = 0; k < 180 * 50; ++k) {
      f.frame_step({far.x, far.y, target_alt_m});
      if (std::getenv("SIMAP_TRACE") && k % 500 == 0) {
        const Vec3 p = f.ned();
        std::printf(
            "t=%6.1f n=%8.1f e=%8.1f alt_ft=%8.1f kt=%5.1f phi=%6.1f theta=%5.1f psi=%6.1f "
            "ail=%6.3f ele=%6.3f rud=%6.3f\n",
            f.frames * 0.02, p.x, p.y, f.alt_m() / kFootToMeter, f.data.vtrue_kts, f.data.phi_deg,
            f.data.theta_deg, f.data.psi_deg, 0.0, 0.0, 0.0);
      }
      worst_ft = std::max(worst_ft, std::abs(f.alt_m() - target_alt_m) / kFootToMeter);
      ASSERT_FALSE(f.state.failed);
    }
    std::printf("throttle %g: captured at %.1f s, then altitude within %.1f ft, %.1f kt\n",
                throttle, capture_s, worst_ft, f.data.vtrue_kts);
    EXPECT_LT(worst_ft, 50.0);
  }
}

}  // namespace
}  // namespace aerie::flight
