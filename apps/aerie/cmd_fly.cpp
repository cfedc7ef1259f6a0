// `aerie fly`: fly a control sequence from an initial state (or a trim) and log every step.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>

#include "aerie/fdm/flight.hpp"
#include "aerie/fdm/text_file.hpp"
#include "command.hpp"
#include "fdm_cli.hpp"

namespace aerie::app {
namespace {

struct FlyOptions {
  std::string aircraft, init, controls, out;
  double dt = 1.0 / 120.0;
};

int run_fly(const FlyOptions& o) {
  if (!(o.dt > 0.0) || !std::isfinite(o.dt) || o.dt > 1.0) {
    std::cerr << "aerie fly: --dt must be a positive number of seconds (at most 1)\n";
    return kExitBadInput;
  }
  auto model = load_aircraft_for_cli(o.aircraft);
  if (!model) return kExitBadInput;
  std::string error;
  const std::optional<std::string> init_text = fdm::read_text_file(o.init, error);
  if (!init_text) {
    std::cerr << "aerie fly: " << o.init << ": " << error << "\n";
    return kExitBadInput;
  }
  auto init = fdm::parse_init_json(*init_text, error);
  if (!init) {
    std::cerr << "aerie fly: " << o.init << ":" << error << "\n";
    return kExitBadInput;
  }
  fdm::InitialState state = init->state;
  if (init->is_trim) {
    const fdm::TrimResult t = fdm::trim(*model, init->trim);
    if (!t.converged) {
      std::cerr << "aerie fly: " << o.init << ": trim failed: " << t.message << "\n";
      return kExitBadInput;
    }
    state = t.state;
  }
  auto rows = fdm::read_controls_csv(o.controls, o.dt, state.controls, error);
  if (!rows) {
    std::cerr << "aerie fly: " << error << "\n";
    return kExitBadInput;
  }
  errno = 0;
  std::ofstream out(o.out);
  if (!out) {
    std::cerr << "aerie fly: " << o.out
              << ": cannot write: " << (errno != 0 ? std::strerror(errno) : "cannot open") << "\n";
    return kExitBadInput;
  }
  WriteCheck written(out, o.out);
  const auto& cols = fdm::output_columns();
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << '\n';
  written.note();
  const bool ok = fdm::fly(
      *model, state, *rows, o.dt,
      [&](long frame, const fdm::AircraftState& s, const fdm::Controls& c) {
        out << fdm::format_csv_row(fdm::output_row(*model, s, frame, c)) << '\n';
        written.note();
      },
      error);
  // The rows up to a failure are worth keeping: they must have got through as well.
  if (!written.finish("fly")) return kExitInternal;
  if (!ok) {
    std::cerr << "aerie fly: " << error << "\n";
    return kExitInternal;
  }
  return kExitOk;
}

CommandRun add_fly(CLI::App& sub) {
  auto o = std::make_shared<FlyOptions>();
  sub.add_option("--aircraft", o->aircraft, "aircraft file X.xml or folder X/")->required();
  sub.add_option("--init", o->init, "INIT.json: initial state, or {\"trim\": {...}}")->required();
  sub.add_option("--controls", o->controls, "CONTROLS.csv: commands for frames 1..N")->required();
  sub.add_option("--out", o->out, "OUT.csv to write (one row per step from frame 0)")->required();
  sub.add_option("--dt", o->dt, "time step in seconds (default 1/120)");
  return [o] { return run_fly(*o); };
}

const CommandRegistration reg{"fly", "Fly a control sequence with the flight dynamics engine",
                              add_fly};

}  // namespace
}  // namespace aerie::app
