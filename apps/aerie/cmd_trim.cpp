// `aerie trim`: steady level flight (or a steady turn) at a given speed and altitude; prints an
// INIT.json for `aerie fly` and the residual accelerations on stderr.
#include <cstdio>
#include <iostream>

#include "aerie/fdm/flight.hpp"
#include "aerie/fdm/trim.hpp"
#include "command.hpp"
#include "fdm_cli.hpp"
#include "number_options.hpp"

namespace aerie::app {
namespace {

struct TrimOptions {
  std::string aircraft;
  fdm::TrimRequest request;
};

int run_trim(const TrimOptions& o) {
  auto model = load_aircraft_for_cli(o.aircraft);
  if (!model) return kExitBadInput;
  const fdm::TrimResult t = fdm::trim(*model, o.request);  // the options' checks hold
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "residuals: udot %.3g vdot %.3g wdot %.3g ft/s^2, pdot %.3g qdot %.3g rdot %.3g "
                "rad/s^2, excess power %.3g ft*lbf/s (%d iterations)\n",
                t.uvw_dot.x, t.uvw_dot.y, t.uvw_dot.z, t.pqr_dot.x, t.pqr_dot.y, t.pqr_dot.z,
                t.excess_power, t.iterations);
  std::cerr << buf;
  if (!t.converged) {
    std::cerr << "aerie trim: no trim: " << t.message << "\n";
    return kExitBadInput;
  }
  WriteCheck written(std::cout, "stdout");
  std::cout << fdm::init_json(t.state);
  written.note();
  return written.finish("trim") ? kExitOk : kExitInternal;
}

CommandRun add_trim(CLI::App& sub) {
  auto o = std::make_shared<TrimOptions>();
  sub.add_option("--aircraft", o->aircraft, "aircraft file X.xml or folder X/")->required();
  // Every number finite: nan or inf in any of them only sent the trim looking for a solution
  // it could not find ("no trim found"), which blamed the aircraft.
  sub.add_option("--vtrue-kts", o->request.vtrue_kts, "true airspeed (kt)")
      ->required()
      ->check(finite_positive());
  sub.add_option("--alt-msl-ft", o->request.alt_msl_ft, "altitude above sea level, h-sl (ft)")
      ->required()
      ->check(finite_number());
  sub.add_option("--lat-deg", o->request.lat_deg, "geodetic latitude (deg)")
      ->check(finite_number("in [-90, 90]", [](double v) { return v >= -90.0 && v <= 90.0; }));
  sub.add_option("--lon-deg", o->request.lon_deg, "longitude (deg, east positive)")
      ->check(finite_number());
  sub.add_option("--psi-deg", o->request.psi_deg, "heading (deg)")->check(finite_number());
  sub.add_option("--turn-rate-deg-s", o->request.turn_rate_deg_s,
                 "steady level turn rate (deg/s, positive to the right; default 0)")
      ->check(finite_number());
  return [o] { return run_trim(*o); };
}

const CommandRegistration reg{"trim", "Trim an aircraft for steady level flight or a turn",
                              add_trim};

}  // namespace
}  // namespace aerie::app
