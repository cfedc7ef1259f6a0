#pragma once
// Flying a control sequence and logging it: the engine behind `aerie fly` and the validation
// tests (both go through fly()).
//
// INIT.json: a flat object with lat_deg, lon_deg, alt_msl_ft, phi_deg, theta_deg, psi_deg,
// u_fps, v_fps, w_fps, p_rad_s, q_rad_s, r_rad_s, prop_rpm and the frame-0 commands
// aileron_cmd, elevator_cmd, rudder_cmd, throttle_cmd; or {"trim": {"vtrue_kts": ..,
// "alt_msl_ft": .., "lat_deg": .., "lon_deg": .., "psi_deg": .., "turn_rate_deg_s": ..}}.
// CONTROLS.csv: frame,time_s,aileron_cmd,elevator_cmd,rudder_cmd,throttle_cmd (columns found by
// header name; frame wins over time_s), one row per step from frame 1 with no gaps; the row of
// frame n holds the command set before step n.
// OUT.csv: one row per step from frame 0 with the reference's columns, 17 significant digits.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/trim.hpp"

namespace aerie::fdm {

struct InitFile {
  bool is_trim = false;
  InitialState state;
  TrimRequest trim;
};

// Parses INIT.json text (with nlohmann_json: strict JSON). On error returns nullopt and sets
// `error` to "line:column: message", the position of the syntax error, of the offending key
// (unknown, duplicated, not a finite number, out of range) or of the object missing a key.
std::optional<InitFile> parse_init_json(std::string_view text, std::string& error);
// An INIT.json for a state (what `aerie trim` prints).
std::string init_json(const InitialState& s);

struct ControlRow {
  long frame = 0;
  Controls controls;
};

// Reads CONTROLS.csv. Missing command columns keep `initial`'s value. Errors name line and column.
std::optional<std::vector<ControlRow>> read_controls_csv(const std::string& path, double dt,
                                                         const Controls& initial,
                                                         std::string& error);
std::optional<std::vector<ControlRow>> parse_controls_csv(std::string_view text, double dt,
                                                          const Controls& initial,
                                                          std::string& error);

// The logged columns, in order.
const std::vector<std::string>& output_columns();
// One output row for the state at `frame` with the commands in force.
std::vector<double> output_row(const AircraftModel& m, const AircraftState& s, long frame,
                               const Controls& c);
std::string format_csv_row(const std::vector<double>& values);

// Flies from `init` (frame 0) through every control row; calls `row` for frame 0 and after
// each step. Stops early (returns false, with `error` giving the frame and the reason) if the
// aircraft fails (a crash, a non-finite state or one outside the envelope: the failed frame's
// row is not written) or the rows have a gap.
bool fly(const AircraftModel& m, const InitialState& init, const std::vector<ControlRow>& controls,
         double dt,
         const std::function<void(long frame, const AircraftState&, const Controls&)>& row,
         std::string& error);

}  // namespace aerie::fdm
