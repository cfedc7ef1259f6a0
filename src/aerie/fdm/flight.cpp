#include "aerie/fdm/flight.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "aerie/base/units.hpp"
#include "aerie/fdm/text_file.hpp"

namespace aerie::fdm {
namespace {

using units::kDegToRad;

// The text position of an offset, "line:column" (both from 1, columns in bytes).
std::string line_col(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

// An iterator over the text that counts what nlohmann's parser has read: at a key callback the
// parser has read exactly to the key's closing quote, which gives the key a position (the
// parser itself keeps positions only for syntax errors).
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  CountingIterator(const char* p, std::size_t* read) : p_(p), read_(read) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    ++*read_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  std::size_t* read_;
};

// Where each key of INIT.json ("lat_deg", "trim.vtrue_kts") and each object starts.
struct JsonPositions {
  std::map<std::string, std::size_t, std::less<>> keys;     // offset of the opening quote
  std::map<std::string, std::size_t, std::less<>> objects;  // "" for the root, "trim", ...
  std::set<std::pair<std::string, std::string>> seen;       // (object, key) pairs read
  std::string duplicate;                                    // the first key given twice
  std::size_t duplicate_at = 0;

  // Offsets of a key or an object (the start of the text if unknown: never throws).
  [[nodiscard]] std::size_t key(std::string_view path) const { return find(keys, path); }
  [[nodiscard]] std::size_t object(std::string_view path) const { return find(objects, path); }

 private:
  static std::size_t find(const std::map<std::string, std::size_t, std::less<>>& m,
                          std::string_view path) {
    const auto it = m.find(path);
    return it == m.end() ? 0 : it->second;
  }
};

// A message that quotes input (nlohmann's "last read: '...'") is cut to a readable length.
std::string capped(std::string s) {
  constexpr std::size_t kMax = 160;
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  return s;
}

// nlohmann's message without its "[json.exception...] parse error at line L, column C: " head.
std::string without_prefix(const std::string& what) {
  const std::size_t col = what.find(", column ");
  const std::size_t colon = col == std::string::npos ? col : what.find(": ", col);
  return capped(colon == std::string::npos ? what : what.substr(colon + 2));
}

// Parses INIT.json into `doc`, recording positions; false with "line:col: message" in `error`.
bool parse_json(std::string_view text, nlohmann::json& doc, JsonPositions& pos,
                std::string& error) {
  std::size_t read = 0;
  std::string top_key;  // the depth-1 key whose value is being read
  auto record = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start && depth <= 1) {
      pos.objects.emplace(depth == 0 ? std::string() : top_key, read - 1);
    } else if (event == Event::key && depth <= 2) {
      const std::string& key = parsed.get_ref<const std::string&>();
      if (depth == 1) top_key = key;
      const std::string parent = depth == 1 ? std::string() : top_key;
      std::string path = depth == 1 ? key : top_key + "." + key;
      // The opening quote: back from the closing one (text[read - 1]) past escaped quotes.
      std::size_t at = read >= 2 ? read - 2 : 0;
      while (at > 0 && !(text[at] == '"' && text[at - 1] != '\\')) --at;
      pos.keys.emplace(path, at);
      if (!pos.seen.emplace(parent, key).second && pos.duplicate.empty()) {
        pos.duplicate = std::move(path);
        pos.duplicate_at = at;
      }
    }
    return true;
  };
  const CountingIterator begin(text.data(), &read), end(text.data() + text.size(), &read);
  try {
    doc = nlohmann::json::parse(begin, end, record);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts from 1 and names the last character read (one past the end at its end).
    error = line_col(text, e.byte > 0 ? e.byte - 1 : 0) + ": " + without_prefix(e.what());
    return false;
  } catch (const nlohmann::json::exception& e) {
    // A number out of the range of a double ("number overflow parsing '1e999'"): find it.
    const std::string what = e.what();
    const std::size_t q = what.find('\'');
    const std::string token =
        q == std::string::npos ? std::string() : what.substr(q + 1, what.size() - q - 2);
    const std::size_t at = token.empty() ? std::string_view::npos : text.rfind(token, read);
    error = line_col(text, at == std::string_view::npos ? read : at) + ": " +
            capped(what.substr(what.find(']') + 2));
    return false;
  }
  return true;
}

// The number at key `path` of `obj` (finite), or an error at the key.
bool finite_number(const nlohmann::json& value, std::string_view text, const JsonPositions& pos,
                   const std::string& path, double& out, std::string& error) {
  if (value.is_number()) {
    out = value.get<double>();
    if (std::isfinite(out)) return true;
  }
  error = line_col(text, pos.key(path)) + ": \"" + path + "\" must be a finite number";
  return false;
}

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
  nlohmann::json doc;
  JsonPositions pos;
  if (!parse_json(text, doc, pos, error)) return std::nullopt;
  const auto at = [&](std::size_t offset) { return line_col(text, offset) + ": "; };
  if (!doc.is_object()) {
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    error = at(first == std::string_view::npos ? 0 : first) + "INIT.json holds one JSON object";
    return std::nullopt;
  }
  if (!pos.duplicate.empty()) {
    error = at(pos.duplicate_at) + "duplicate key \"" + pos.duplicate + "\"";
    return std::nullopt;
  }
  InitFile f;
  if (const auto t = doc.find("trim"); t != doc.end()) {
    if (!t->is_object()) {
      error = at(pos.key("trim")) + "\"trim\" must be an object";
      return std::nullopt;
    }
    for (const auto& [k, v] : doc.items()) {
      if (k != "trim") {
        error = at(pos.key(k)) + "unknown key \"" + k + "\" (a trim request holds only \"trim\")";
        return std::nullopt;
      }
    }
    f.is_trim = true;
    TrimRequest& r = f.trim;
    const std::pair<const char*, double*> fields[] = {
        {"vtrue_kts", &r.vtrue_kts}, {"alt_msl_ft", &r.alt_msl_ft},
        {"lat_deg", &r.lat_deg},     {"lon_deg", &r.lon_deg},
        {"psi_deg", &r.psi_deg},     {"turn_rate_deg_s", &r.turn_rate_deg_s}};
    for (const auto& item : t->items()) {
      const std::string& k = item.key();  // not a structured binding: lambdas capture it
      const std::string path = "trim." + k;
      const auto field = std::find_if(std::begin(fields), std::end(fields),
                                      [&](const auto& fd) { return k == fd.first; });
      if (field == std::end(fields)) {
        error = at(pos.key(path)) + "unknown key \"" + path + "\"";
        return std::nullopt;
      }
      if (!finite_number(item.value(), text, pos, path, *field->second, error)) return std::nullopt;
    }
    if (!t->contains("vtrue_kts") || !t->contains("alt_msl_ft")) {
      error = at(pos.object("trim")) + "\"trim\" needs vtrue_kts and alt_msl_ft";
      return std::nullopt;
    }
    return f;
  }
  static constexpr std::string_view kRequired[] = {"lat_deg",   "lon_deg", "alt_msl_ft", "phi_deg",
                                                   "theta_deg", "psi_deg", "u_fps",      "v_fps",
                                                   "w_fps",     "p_rad_s", "q_rad_s",    "r_rad_s"};
  static constexpr std::string_view kOptional[] = {"prop_rpm", "aileron_cmd", "elevator_cmd",
                                                   "rudder_cmd", "throttle_cmd"};
  std::map<std::string, double, std::less<>> vals;
  for (const auto& item : doc.items()) {
    const std::string& k = item.key();
    const auto is = [&](std::string_view n) { return n == k; };
    if (std::none_of(std::begin(kRequired), std::end(kRequired), is) &&
        std::none_of(std::begin(kOptional), std::end(kOptional), is)) {
      error = at(pos.key(k)) + "unknown key \"" + k + "\"";
      return std::nullopt;
    }
    if (!finite_number(item.value(), text, pos, k, vals[k], error)) return std::nullopt;
  }
  for (const std::string_view r : kRequired) {
    if (!vals.contains(r)) {
      error = at(pos.object("")) + "missing \"" + std::string(r) + "\"";
      return std::nullopt;
    }
  }
  const auto get = [&](std::string_view k) {
    const auto it = vals.find(k);
    return it == vals.end() ? 0.0 : it->second;
  };
  InitialState& s = f.state;
  s.lat_deg = get("lat_deg");
  s.lon_deg = get("lon_deg");
  s.alt_msl_ft = get("alt_msl_ft");
  s.phi_rad = get("phi_deg") * kDegToRad;
  s.theta_rad = get("theta_deg") * kDegToRad;
  s.psi_rad = get("psi_deg") * kDegToRad;
  s.uvw_fps = {get("u_fps"), get("v_fps"), get("w_fps")};
  s.pqr_rad_s = {get("p_rad_s"), get("q_rad_s"), get("r_rad_s")};
  s.prop_rpm = get("prop_rpm");
  s.controls = {get("aileron_cmd"), get("elevator_cmd"), get("rudder_cmd"), get("throttle_cmd")};
  if (std::fabs(s.lat_deg) > 90.0) {
    error = at(pos.key("lat_deg")) + "lat_deg must be within [-90, 90]";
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
      // 1e15 frames bound the cast to long (beyond it the conversion is undefined).
      if (f != std::floor(f) || f < 1.0 || f > 1e15) {
        error = "line " + std::to_string(line_no) + ": frame must be a whole number from 1 to 1e15";
        return std::nullopt;
      }
      row.frame = static_cast<long>(f);
    } else {
      double t = 0.0;
      if (!get(c_time, t)) return std::nullopt;
      if (!(std::fabs(t / dt) <= 1e15)) {
        error = "line " + std::to_string(line_no) + ": time out of range";
        return std::nullopt;
      }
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
      error = "the aircraft failed at frame " + std::to_string(frame) +
              " (t = " + std::to_string(s.eom.time_s) + " s): " + std::string(describe(s.failure));
      return false;
    }
    row(frame, s, c.controls);
  }
  return true;
}

}  // namespace aerie::fdm
