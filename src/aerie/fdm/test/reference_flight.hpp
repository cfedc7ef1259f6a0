#pragma once
// Test helper: reads a JSBSim reference flight (CSV with a header row) and replays it through
// aerie::fdm::fly(), the code path of `aerie fly`, collecting the largest errors in a window.

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "aerie/base/units.hpp"
#include "aerie/fdm/flight.hpp"
#include "test_data.hpp"

namespace aerie::fdm::testing {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::map<std::string, std::size_t> col;
  [[nodiscard]] double at(std::size_t r, const std::string& name) const {
    return rows[r][col.at(name)];
  }
};

inline Table read_csv(const std::string& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return t;
  std::stringstream hs(line);
  std::string f;
  while (std::getline(hs, f, ',')) {
    t.col[f] = t.header.size();
    t.header.push_back(f);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ls(line);
    while (std::getline(ls, f, ',')) row.push_back(std::stod(f));
    t.rows.push_back(std::move(row));
  }
  return t;
}

inline InitialState initial_state_from_row0(const Table& t) {
  constexpr double d2r = units::kDegToRad;
  InitialState s;
  s.lat_deg = t.at(0, "lat_deg");
  s.lon_deg = t.at(0, "lon_deg");
  s.alt_msl_ft = t.at(0, "alt_msl_ft");
  s.phi_rad = t.at(0, "phi_deg") * d2r;
  s.theta_rad = t.at(0, "theta_deg") * d2r;
  s.psi_rad = t.at(0, "psi_deg") * d2r;
  s.uvw_fps = {t.at(0, "u_fps"), t.at(0, "v_fps"), t.at(0, "w_fps")};
  s.pqr_rad_s = {t.at(0, "p_rad_s"), t.at(0, "q_rad_s"), t.at(0, "r_rad_s")};
  s.prop_rpm = t.at(0, "prop_rpm");
  s.controls = {t.at(0, "aileron_cmd"), t.at(0, "elevator_cmd"), t.at(0, "rudder_cmd"),
                t.at(0, "throttle_cmd")};
  return s;
}

inline double wrap_deg(double d) {
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

struct Errors {
  double alt_ft = 0, vtrue_kts = 0, phi_deg = 0, theta_deg = 0, psi_deg = 0, pos_ft = 0,
         rpm_frac = 0;
  double t_alt = 0, t_vtrue = 0, t_phi = 0, t_theta = 0, t_psi = 0, t_pos = 0, t_rpm = 0;
};

// Replays `name` (e.g. "a_cruise" with controls "a_controls") with the model and returns the
// largest errors over frames with time <= window_s.
inline Errors replay(const AircraftModel& m, const std::string& flight, const std::string& controls,
                     double window_s, std::string& error) {
  const Table ref = read_csv(data_dir() + flight + ".csv");
  Errors e;
  if (ref.rows.empty()) {
    error = "cannot read " + flight;
    return e;
  }
  const double dt = 1.0 / 120.0;
  const InitialState init = initial_state_from_row0(ref);
  auto rows = read_controls_csv(data_dir() + controls + ".csv", dt, init.controls, error);
  if (!rows) return e;
  std::map<long, std::size_t> by_frame;
  for (std::size_t r = 0; r < ref.rows.size(); ++r)
    by_frame[static_cast<long>(ref.at(r, "frame"))] = r;
  const long last = static_cast<long>(std::lround(window_s * 120.0));
  rows->resize(static_cast<std::size_t>(last));
  auto track = [](double err, double& worst, double& when, double t) {
    if (err > worst) {
      worst = err;
      when = t;
    }
  };
  fly(
      m, init, *rows, dt,
      [&](long frame, const AircraftState& s, const Controls&) {
        auto it = by_frame.find(frame);
        if (it == by_frame.end()) return;
        const std::size_t r = it->second;
        const FlightData d = m.data(s);
        const double t = ref.at(r, "time_s");
        track(std::fabs(d.alt_msl_ft - ref.at(r, "alt_msl_ft")), e.alt_ft, e.t_alt, t);
        track(std::fabs(d.vtrue_kts - ref.at(r, "vtrue_kts")), e.vtrue_kts, e.t_vtrue, t);
        track(std::fabs(wrap_deg(d.phi_deg - ref.at(r, "phi_deg"))), e.phi_deg, e.t_phi, t);
        track(std::fabs(d.theta_deg - ref.at(r, "theta_deg")), e.theta_deg, e.t_theta, t);
        track(std::fabs(wrap_deg(d.psi_deg - ref.at(r, "psi_deg"))), e.psi_deg, e.t_psi, t);
        const double lat = ref.at(r, "lat_deg") * std::numbers::pi / 180.0;
        const double dn =
            (d.lat_deg - ref.at(r, "lat_deg")) * std::numbers::pi / 180.0 * 20902254.0;
        const double de = (d.lon_deg - ref.at(r, "lon_deg")) * std::numbers::pi / 180.0 *
                          20925646.0 * std::cos(lat);
        track(std::hypot(dn, de), e.pos_ft, e.t_pos, t);
        track(std::fabs(d.prop_rpm - ref.at(r, "prop_rpm")) / ref.at(r, "prop_rpm"), e.rpm_frac,
              e.t_rpm, t);
      },
      error);
  return e;
}

inline std::string describe(const Errors& e) {
  std::ostringstream o;
  o << "alt " << e.alt_ft << " ft @" << e.t_alt << "s, vtrue " << e.vtrue_kts << " kt @"
    << e.t_vtrue << "s, phi " << e.phi_deg << " @" << e.t_phi << "s, theta " << e.theta_deg << " @"
    << e.t_theta << "s, psi " << e.psi_deg << " @" << e.t_psi << "s, pos " << e.pos_ft << " ft @"
    << e.t_pos << "s, rpm " << 100.0 * e.rpm_frac << " % @" << e.t_rpm << "s";
  return o.str();
}

}  // namespace aerie::fdm::testing
