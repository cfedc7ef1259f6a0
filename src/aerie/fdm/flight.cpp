#include "aerie/fdm/flight.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <variant>

#include "aerie/base/units.hpp"
#include "aerie/fdm/text_file.hpp"

namespace aerie::fdm {
namespace {

using units::kDegToRad;

// A tiny JSON reader for objects of numbers and nested objects (all INIT.json needs).
class JsonReader {
 public:
  explicit JsonReader(std::string_view t) : t_(t) {}
  using Object = std::map<std::string, std::variant<double, std::map<std::string, double>>>;

  bool read(Object& out, std::string& error) {
    skip();
    if (!expect('{', error)) return false;
    skip();
    if (peek() == '}') {
      ++i_;
      return end(error);
    }
    while (true) {
      std::string key;
      if (!string(key, error)) return false;
      skip();
      if (!expect(':', error)) return false;
      skip();
      if (peek() == '{') {
        std::map<std::string, double> inner;
        if (!flat(inner, error)) return false;
        out[key] = inner;
      } else {
        double v = 0.0;
        if (!number(v, error)) return false;
        out[key] = v;
      }
      skip();
      if (peek() == ',') {
        ++i_;
        skip();
        continue;
      }
      if (!expect('}', error)) return false;
      return end(error);
    }
  }

 private:
  bool flat(std::map<std::string, double>& out, std::string& error) {
    if (!expect('{', error)) return false;
    skip();
    if (peek() == '}') {
      ++i_;
      return true;
    }
    while (true) {
      skip();
      std::string key;
      if (!string(key, error)) return false;
      skip();
      if (!expect(':', error)) return false;
      skip();
      double v = 0.0;
      if (!number(v, error)) return false;
      out[key] = v;
      skip();
      if (peek() == ',') {
        ++i_;
        continue;
      }
      return expect('}', error);
    }
  }
  bool end(std::string& error) {
    skip();
    if (i_ != t_.size()) return fail("unexpected text after the object", error);
    return true;
  }
  char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
  void skip() {
    while (i_ < t_.size() && std::isspace(static_cast<unsigned char>(t_[i_]))) ++i_;
  }
  bool fail(const std::string& what, std::string& error) const {
    int line = 1, col = 1;
    for (std::size_t k = 0; k < i_ && k < t_.size(); ++k) {
      if (t_[k] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    error = std::to_string(line) + ":" + std::to_string(col) + ": " + what;
    return false;
  }
  bool expect(char c, std::string& error) {
    if (peek() != c) return fail(std::string("expected '") + c + "'", error);
    ++i_;
    return true;
  }
  bool string(std::string& s, std::string& error) {
    if (!expect('"', error)) return false;
    while (i_ < t_.size() && t_[i_] != '"') {
      if (t_[i_] == '\\') return fail("escapes are not supported in keys", error);
      s += t_[i_++];
    }
    return expect('"', error);
  }
  bool number(double& v, std::string& error) {
    const char* b = t_.data() + i_;
    const char* e = t_.data() + t_.size();
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || ptr == b || !std::isfinite(v))
      return fail("expected a finite number", error);
    i_ += static_cast<std::size_t>(ptr - b);
    return true;
  }
  std::string_view t_;
  std::size_t i_ = 0;
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      std::string_view f = line.substr(start, i - start);
      while (!f.empty() && std::isspace(static_cast<unsigned char>(f.front()))) f.remove_prefix(1);
      while (!f.empty() && std::isspace(static_cast<unsigned char>(f.back()))) f.remove_suffix(1);
      out.push_back(f);
      start = i + 1;
    }
  }
  return out;
}

bool parse_double(std::string_view f, double& v) {
  auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  return ec == std::errc() && ptr == f.data() + f.size() && std::isfinite(v);
}

}  // namespace

std::optional<InitFile> parse_init_json(std::string_view text, std::string& error) {
  JsonReader::Object obj;
  if (!JsonReader(text).read(obj, error)) return std::nullopt;
  InitFile f;
  if (auto it = obj.find("trim"); it != obj.end()) {
    const auto* t = std::get_if<std::map<std::string, double>>(&it->second);
    if (!t) {
      error = "\"trim\" must be an object";
      return std::nullopt;
    }
    f.is_trim = true;
    for (const auto& [k, v] : *t) {
      if (k == "vtrue_kts")
        f.trim.vtrue_kts = v;
      else if (k == "alt_msl_ft")
        f.trim.alt_msl_ft = v;
      else if (k == "lat_deg")
        f.trim.lat_deg = v;
      else if (k == "lon_deg")
        f.trim.lon_deg = v;
      else if (k == "psi_deg")
        f.trim.psi_deg = v;
      else if (k == "turn_rate_deg_s")
        f.trim.turn_rate_deg_s = v;
      else {
        error = "unknown key \"trim." + k + "\"";
        return std::nullopt;
      }
    }
    if (!t->contains("vtrue_kts") || !t->contains("alt_msl_ft")) {
      error = "\"trim\" needs vtrue_kts and alt_msl_ft";
      return std::nullopt;
    }
    return f;
  }
  static const char* required[] = {"lat_deg",   "lon_deg", "alt_msl_ft", "phi_deg",
                                   "theta_deg", "psi_deg", "u_fps",      "v_fps",
                                   "w_fps",     "p_rad_s", "q_rad_s",    "r_rad_s"};
  std::map<std::string, double> vals;
  for (const auto& [k, v] : obj) {
    const double* d = std::get_if<double>(&v);
    if (!d) {
      error = "\"" + k + "\" must be a number";
      return std::nullopt;
    }
    vals[k] = *d;
  }
  for (const char* r : required) {
    if (!vals.contains(r)) {
      error = std::string("missing \"") + r + "\"";
      return std::nullopt;
    }
  }
  static const char* known[] = {"prop_rpm", "aileron_cmd", "elevator_cmd", "rudder_cmd",
                                "throttle_cmd"};
  for (const auto& [k, v] : vals) {
    bool ok = false;
    for (const char* r : required) ok = ok || k == r;
    for (const char* r : known) ok = ok || k == r;
    if (!ok) {
      error = "unknown key \"" + k + "\"";
      return std::nullopt;
    }
  }
  InitialState& s = f.state;
  s.lat_deg = vals["lat_deg"];
  s.lon_deg = vals["lon_deg"];
  s.alt_msl_ft = vals["alt_msl_ft"];
  s.phi_rad = vals["phi_deg"] * kDegToRad;
  s.theta_rad = vals["theta_deg"] * kDegToRad;
  s.psi_rad = vals["psi_deg"] * kDegToRad;
  s.uvw_fps = {vals["u_fps"], vals["v_fps"], vals["w_fps"]};
  s.pqr_rad_s = {vals["p_rad_s"], vals["q_rad_s"], vals["r_rad_s"]};
  s.prop_rpm = vals["prop_rpm"];
  s.controls = {vals["aileron_cmd"], vals["elevator_cmd"], vals["rudder_cmd"],
                vals["throttle_cmd"]};
  if (std::fabs(s.lat_deg) > 90.0) {
    error = "lat_deg must be within [-90, 90]";
    return std::nullopt;
  }
  return f;
}

std::string init_json(const InitialState& s) {
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "{\n  \"lat_deg\": %.17g,\n  \"lon_deg\": %.17g,\n  \"alt_msl_ft\": %.17g,\n"
                "  \"phi_deg\": %.17g,\n  \"theta_deg\": %.17g,\n  \"psi_deg\": %.17g,\n"
                "  \"u_fps\": %.17g,\n  \"v_fps\": %.17g,\n  \"w_fps\": %.17g,\n"
                "  \"p_rad_s\": %.17g,\n  \"q_rad_s\": %.17g,\n  \"r_rad_s\": %.17g,\n"
                "  \"prop_rpm\": %.17g,\n  \"aileron_cmd\": %.17g,\n  \"elevator_cmd\": %.17g,\n"
                "  \"rudder_cmd\": %.17g,\n  \"throttle_cmd\": %.17g\n}\n",
                s.lat_deg, s.lon_deg, s.alt_msl_ft, s.phi_rad / kDegToRad, s.theta_rad / kDegToRad,
                s.psi_rad / kDegToRad, s.uvw_fps.x, s.uvw_fps.y, s.uvw_fps.z, s.pqr_rad_s.x,
                s.pqr_rad_s.y, s.pqr_rad_s.z, s.prop_rpm, s.controls.aileron, s.controls.elevator,
                s.controls.rudder, s.controls.throttle);
  return buf;
}

std::optional<std::vector<ControlRow>> parse_controls_csv(std::string_view text, double dt,
                                                          const Controls& initial,
                                                          std::string& error) {
  std::vector<ControlRow> rows;
  std::size_t pos = 0;
  int line_no = 0;
  int c_frame = -1, c_time = -1, c_ail = -1, c_elev = -1, c_rud = -1, c_thr = -1;
  std::size_t ncols = 0;
  Controls current = initial;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) {
      if (pos > text.size()) break;
      continue;
    }
    const auto fields = split(line);
    if (ncols == 0) {
      ncols = fields.size();
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const int c = static_cast<int>(i);
        if (fields[i] == "frame")
          c_frame = c;
        else if (fields[i] == "time_s")
          c_time = c;
        else if (fields[i] == "aileron_cmd")
          c_ail = c;
        else if (fields[i] == "elevator_cmd")
          c_elev = c;
        else if (fields[i] == "rudder_cmd")
          c_rud = c;
        else if (fields[i] == "throttle_cmd")
          c_thr = c;
      }
      if (c_frame < 0 && c_time < 0) {
        error = "line 1: the header needs a frame or a time_s column";
        return std::nullopt;
      }
      continue;
    }
    if (fields.size() != ncols) {
      error = "line " + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
              " fields, the header has " + std::to_string(ncols);
      return std::nullopt;
    }
    auto get = [&](int c, double& v) {
      if (c < 0) return true;
      if (!parse_double(fields[static_cast<std::size_t>(c)], v)) {
        error = "line " + std::to_string(line_no) + ", column " + std::to_string(c + 1) +
                ": not a number: '" + std::string(fields[static_cast<std::size_t>(c)]) + "'";
        return false;
      }
      return true;
    };
    ControlRow row;
    if (c_frame >= 0) {
      double f = 0.0;
      if (!get(c_frame, f)) return std::nullopt;
      if (f != std::floor(f) || f < 1.0) {
        error = "line " + std::to_string(line_no) + ": frame must be a whole number >= 1";
        return std::nullopt;
      }
      row.frame = static_cast<long>(f);
    } else {
      double t = 0.0;
      if (!get(c_time, t)) return std::nullopt;
      row.frame = std::lround(t / dt);
    }
    if (!get(c_ail, current.aileron) || !get(c_elev, current.elevator) ||
        !get(c_rud, current.rudder) || !get(c_thr, current.throttle))
      return std::nullopt;
    row.controls = current;
    const long expected = rows.empty() ? 1 : rows.back().frame + 1;
    if (row.frame != expected) {
      error = "line " + std::to_string(line_no) + ": frame " + std::to_string(row.frame) +
              ", expected " + std::to_string(expected) + " (one row per step, no gaps)";
      return std::nullopt;
    }
    rows.push_back(row);
  }
  return rows;
}

std::optional<std::vector<ControlRow>> read_controls_csv(const std::string& path, double dt,
                                                         const Controls& initial,
                                                         std::string& error) {
  const std::optional<std::string> text = read_text_file(path, error);
  if (!text) {
    error = path + ": " + error;
    return std::nullopt;
  }
  auto rows = parse_controls_csv(*text, dt, initial, error);
  if (!rows) error = path + ":" + error;
  return rows;
}

const std::vector<std::string>& output_columns() {
  static const std::vector<std::string> cols = {
      "frame",        "time_s",     "lat_deg",        "lon_deg",   "alt_msl_ft",  "phi_deg",
      "theta_deg",    "psi_deg",    "u_fps",          "v_fps",     "w_fps",       "p_rad_s",
      "q_rad_s",      "r_rad_s",    "vtrue_kts",      "alpha_deg", "beta_deg",    "aileron_cmd",
      "elevator_cmd", "rudder_cmd", "throttle_cmd",   "prop_rpm",  "thrust_lbs",  "lat_gc_deg",
      "alt_geod_ft",  "ecef_x_ft",  "ecef_y_ft",      "ecef_z_ft", "v_north_fps", "v_east_fps",
      "v_down_fps",   "qbar_psf",   "engine_power_hp"};
  return cols;
}

std::vector<double> output_row(const AircraftModel& m, const AircraftState& s, long frame,
                               const Controls& c) {
  const FlightData d = m.data(s);
  return {static_cast<double>(frame),
          d.time_s,
          d.lat_deg,
          d.lon_deg,
          d.alt_msl_ft,
          d.phi_deg,
          d.theta_deg,
          d.psi_deg,
          d.uvw_fps.x,
          d.uvw_fps.y,
          d.uvw_fps.z,
          d.pqr_rad_s.x,
          d.pqr_rad_s.y,
          d.pqr_rad_s.z,
          d.vtrue_kts,
          d.alpha_deg,
          d.beta_deg,
          c.aileron,
          c.elevator,
          c.rudder,
          c.throttle,
          d.prop_rpm,
          d.thrust_lbs,
          d.lat_gc_deg,
          d.alt_geod_ft,
          d.ecef_ft.x,
          d.ecef_ft.y,
          d.ecef_ft.z,
          d.vned_fps.x,
          d.vned_fps.y,
          d.vned_fps.z,
          d.qbar_psf,
          d.engine_power_hp};
}

std::string format_csv_row(const std::vector<double>& values) {
  std::string out;
  char buf[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out += ',';
    if (i == 0)
      std::snprintf(buf, sizeof buf, "%ld", static_cast<long>(values[i]));
    else
      std::snprintf(buf, sizeof buf, "%.17g", values[i]);
    out += buf;
  }
  return out;
}

bool fly(const AircraftModel& m, const InitialState& init, const std::vector<ControlRow>& controls,
         double dt,
         const std::function<void(long frame, const AircraftState&, const Controls&)>& row,
         std::string& error) {
  AircraftState s = m.make_state();
  m.initialize(s, init);
  row(0, s, init.controls);
  long frame = 0;
  for (const ControlRow& c : controls) {
    if (c.frame != frame + 1) {
      error = "control rows must follow each other from frame 1 (got frame " +
              std::to_string(c.frame) + ")";
      return false;
    }
    m.set_controls(s, c.controls);
    m.step(s, dt);
    frame = c.frame;
    if (s.failed) {
      error = "the aircraft state went non-finite at frame " + std::to_string(frame);
      return false;
    }
    row(frame, s, c.controls);
  }
  return true;
}

}  // namespace aerie::fdm
