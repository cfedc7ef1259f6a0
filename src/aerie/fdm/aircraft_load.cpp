// Loading a JSBSim <fdm_config> into an AircraftModel: metrics, mass balance, propulsion (engine
// and thruster files), ground reactions, flight control, aerodynamics.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/earth.hpp"
#include "aerie/fdm/jsbsim_units.hpp"

namespace aerie::fdm {

namespace {

using jsbsim::kLbToSlug;

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

std::string indexed(std::string_view base, std::size_t i, std::string_view leaf) {
  std::string r(base);
  r += '[';
  r += std::to_string(i);
  r += ']';
  r += leaf;
  return r;
}

// FGMassBalance::GetPointmassInertia: parallel-axis contribution of a point mass.
Mat3 point_mass_inertia(double mass_slug, const Vec3& loc_in, const Vec3& cg_in) {
  const Vec3 v = structural_to_body(loc_in, cg_in);
  const Vec3 sv = mass_slug * v;
  const double xx = sv.x * v.x, yy = sv.y * v.y, zz = sv.z * v.z;
  const double xy = -sv.x * v.y, xz = -sv.x * v.z, yz = -sv.y * v.z;
  Mat3 m;
  m.m[0][0] = yy + zz;
  m.m[0][1] = m.m[1][0] = xy;
  m.m[0][2] = m.m[2][0] = xz;
  m.m[1][1] = xx + zz;
  m.m[1][2] = m.m[2][1] = yz;
  m.m[2][2] = xx + yy;
  return m;
}

// Reads a propeller <table> (type internal, lookup by value) into a LookupTable.
LookupTable read_lookup_table(pugi::xml_node table, const XmlDocument& doc, LoadReport& report) {
  LookupTable t;
  pugi::xml_node data = table.child("tableData");
  if (!data) {
    report.error(doc.where(table), "table without <tableData>");
    return t;
  }
  std::istringstream in{std::string(data.text().get())};
  std::vector<std::vector<double>> lines;
  std::string line;
  int line_no = doc.line_of(data.first_child());  // where the text starts
  for (; std::getline(in, line); ++line_no) {
    std::istringstream ls(line);
    std::vector<double> row;
    std::string tok;
    while (ls >> tok) {
      double v = 0.0;
      if (parse_number_text(tok, v) != NumberText::kFinite) {
        report.error(str_cat({doc.file_name(), ":", std::to_string(line_no), ": <tableData>"}),
                     "bad number '" + tok + "' in table (a finite number is needed)");
        return LookupTable{};
      }
      row.push_back(v);
    }
    if (!row.empty()) lines.push_back(std::move(row));
  }
  if (lines.empty()) {
    report.error(doc.where(data), "empty table");
    return t;
  }
  if (lines[0].size() == 2 &&
      std::all_of(lines.begin(), lines.end(), [](const auto& r) { return r.size() == 2; })) {
    for (const auto& r : lines) {
      t.row_bp.push_back(r[0]);
      t.values.push_back(r[1]);
    }
  } else {
    // 2-D: first line holds the column breakpoints.
    t.col_bp = lines[0];
    for (std::size_t i = 1; i < lines.size(); ++i) {
      if (lines[i].size() != t.col_bp.size() + 1) {
        report.error(doc.where(data), "table row " + std::to_string(i) + " has " +
                                          std::to_string(lines[i].size()) + " values, expected " +
                                          std::to_string(t.col_bp.size() + 1));
        return LookupTable{};
      }
      t.row_bp.push_back(lines[i][0]);
      t.values.insert(t.values.end(), lines[i].begin() + 1, lines[i].end());
    }
    if (t.row_bp.empty()) {
      report.error(doc.where(data), "2-D table without rows");
      return LookupTable{};
    }
  }
  for (std::size_t i = 1; i < t.row_bp.size(); ++i) {
    if (!(t.row_bp[i] > t.row_bp[i - 1])) {
      report.error(doc.where(data), "table breakpoints must increase");
      return LookupTable{};
    }
  }
  return t;
}

// The entry `name` of `dir`, matched without regard to case. Anything but a folder counts, so
// that a FIFO or a device of that name is refused by name when it is read, not passed over.
std::optional<std::filesystem::path> find_file_ci(const std::filesystem::path& dir,
                                                  const std::string& name) {
  std::error_code ec;
  auto usable = [&](const std::filesystem::path& p) {
    return std::filesystem::exists(p, ec) && !std::filesystem::is_directory(p, ec);
  };
  if (usable(dir / name)) return dir / name;
  if (!std::filesystem::is_directory(dir, ec)) return std::nullopt;
  const std::string want = lower(name);
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (lower(entry.path().filename().string()) == want && usable(entry.path()))
      return entry.path();
  }
  return std::nullopt;
}

}  // namespace

class AircraftLoader {
 public:
  AircraftLoader(AircraftModel& m, const XmlDocument& doc, std::filesystem::path dir,
                 LoadReport& report)
      : m_(m), doc_(doc), dir_(std::move(dir)), report_(report) {}

  void load();

 private:
  PropertyId written(std::string_view name, std::string_view source = "engine") {
    const PropertyId id = m_.catalog_.intern(name);
    m_.catalog_.note_written(id, source);
    return id;
  }
  void intern_slots();
  void metrics(pugi::xml_node el);
  void mass_balance(pugi::xml_node el);
  void propulsion(pugi::xml_node el);
  void engine(pugi::xml_node el, std::size_t index);
  bool thruster(pugi::xml_node el, Engine& e, std::size_t index);
  void ground(pugi::xml_node el);
  void aerodynamics(pugi::xml_node el);
  std::optional<std::filesystem::path> engine_file(const std::string& name);

  // child_number_as for a physical quantity that must be positive (a wing area, a mass, an
  // inertia, a power, a diameter) or at least not negative (a tail arm, a friction
  // coefficient): a value that breaks it is an error at the child element, naming it and its
  // line. `fallback` (not checked) when there is no such child.
  enum class Need : std::uint8_t { kPositive, kNonNegative };
  double quantity(pugi::xml_node parent, const char* name, std::string_view unit, double fallback,
                  Need need, const XmlDocument& doc);

  AircraftModel& m_;
  const XmlDocument& doc_;
  std::filesystem::path dir_;
  LoadReport& report_;
  // mass items gathered before the CG is known
  struct MassItem {
    double weight_lbf;
    Vec3 loc_in;
  };
  std::vector<MassItem> items_;
  double empty_weight_ = 0.0;
  Vec3 empty_cg_;
  Mat3 base_j_;
};

void AircraftLoader::intern_slots() {
  // The catalog is empty here: slot i is the i-th name (kModelSlots relies on it).
  for (std::size_t i = 0; i < std::size(kModelSlotSpecs); ++i) {
    const ModelSlotSpec& spec = kModelSlotSpecs[i];
    const PropertyId id = written(spec.name, spec.input ? "input" : "engine");
    if (id != i) {
      report_.error(
          doc_.where(doc_.root()),
          str_cat({"internal: ", spec.name, " is not the model's slot ", std::to_string(i)}));
    }
  }
  m_.slots_ = kModelSlots;
  m_.catalog_.set_initial(kModelSlots.gear_cmd, 1.0);
  m_.catalog_.set_initial(kModelSlots.gear_pos, 1.0);
}

void AircraftLoader::metrics(pugi::xml_node el) {
  constexpr Need kPos = Need::kPositive, kNonNeg = Need::kNonNegative;
  m_.wing_area_ = quantity(el, "wingarea", "FT2", 0.0, kPos, doc_);
  m_.wing_span_ = quantity(el, "wingspan", "FT", 0.0, kPos, doc_);
  m_.chord_ = quantity(el, "chord", "FT", 0.0, kPos, doc_);
  m_.wing_incidence_ = child_number_as(el, "wing_incidence", "RAD", 0.0, doc_, report_);
  const double htail_area = quantity(el, "htailarea", "FT2", 0.0, kNonNeg, doc_);
  const double htail_arm = quantity(el, "htailarm", "FT", 0.0, kNonNeg, doc_);
  const double vtail_area = quantity(el, "vtailarea", "FT2", 0.0, kNonNeg, doc_);
  const double vtail_arm = quantity(el, "vtailarm", "FT", 0.0, kNonNeg, doc_);
  bool have_rp = false;
  for (pugi::xml_node loc : el.children("location")) {
    const std::string name = loc.attribute("name").as_string();
    const Vec3 v = triplet_as(loc, "IN", doc_, report_);
    if (name == "AERORP") {
      m_.aero_rp_in_ = v;
      have_rp = true;
    } else if (name == "EYEPOINT") {
      m_.eyepoint_in_ = v;
    } else if (name == "VRP") {
      m_.vrp_in_ = v;
    } else {
      report_.warning(doc_.where(loc), "unknown location name '" + name + "' ignored");
    }
  }
  if (!have_rp) report_.warning(doc_.where(el), "no AERORP location: the origin is used");
  if (!el.child("wingarea")) report_.error(doc_.where(el), "metrics needs <wingarea>");
  auto constant = [&](const char* name, double value) {
    m_.catalog_.define_constant(name, value, "metrics");
  };
  constant("metrics/Sw-sqft", m_.wing_area_);
  constant("metrics/bw-ft", m_.wing_span_);
  constant("metrics/cbarw-ft", m_.chord_);
  constant("metrics/iw-rad", m_.wing_incidence_);
  constant("metrics/iw-deg", m_.wing_incidence_ * units::kRadToDeg);  // GetWingIncidenceDeg
  constant("metrics/Sh-sqft", htail_area);
  constant("metrics/lh-ft", htail_arm);
  constant("metrics/Sv-sqft", vtail_area);
  constant("metrics/lv-ft", vtail_arm);
  const double cbar = m_.chord_, sw = m_.wing_area_;
  constant("metrics/lh-norm", cbar != 0.0 ? htail_arm / cbar : 0.0);
  constant("metrics/lv-norm", m_.wing_span_ != 0.0 ? vtail_arm / m_.wing_span_ : 0.0);
  constant("metrics/vbarh-norm", (cbar * sw) != 0.0 ? htail_arm * htail_area / (cbar * sw) : 0.0);
  constant("metrics/vbarv-norm",
           (m_.wing_span_ * sw) != 0.0 ? vtail_arm * vtail_area / (m_.wing_span_ * sw) : 0.0);
  constant("metrics/aero-rp-x-in", m_.aero_rp_in_.x);
  constant("metrics/aero-rp-y-in", m_.aero_rp_in_.y);
  constant("metrics/aero-rp-z-in", m_.aero_rp_in_.z);
}

void AircraftLoader::mass_balance(pugi::xml_node el) {
  const double ixx = quantity(el, "ixx", "SLUG*FT2", 0.0, Need::kPositive, doc_);
  const double iyy = quantity(el, "iyy", "SLUG*FT2", 0.0, Need::kPositive, doc_);
  const double izz = quantity(el, "izz", "SLUG*FT2", 0.0, Need::kPositive, doc_);
  double ixy = child_number_as(el, "ixy", "SLUG*FT2", 0.0, doc_, report_);
  double ixz = child_number_as(el, "ixz", "SLUG*FT2", 0.0, doc_, report_);
  double iyz = child_number_as(el, "iyz", "SLUG*FT2", 0.0, doc_, report_);
  if (std::string_view(el.attribute("negated_crossproduct_inertia").as_string()) == "false") {
    ixy = -ixy;
    ixz = -ixz;
    iyz = -iyz;
  }
  // FGMassBalance: the body frame is the structural frame turned 180 deg about y.
  base_j_.m[0][0] = ixx;
  base_j_.m[1][1] = iyy;
  base_j_.m[2][2] = izz;
  base_j_.m[0][1] = base_j_.m[1][0] = -ixy;
  base_j_.m[0][2] = base_j_.m[2][0] = ixz;
  base_j_.m[1][2] = base_j_.m[2][1] = -iyz;
  pugi::xml_node w = el.child("emptywt");
  if (!w) report_.error(doc_.where(el), "mass_balance needs <emptywt>");
  empty_weight_ = quantity(el, "emptywt", "LBS", 0.0, Need::kPositive, doc_);
  pugi::xml_node cg = el.child("location");
  if (!cg) report_.error(doc_.where(el), "mass_balance needs <location name=\"CG\">");
  empty_cg_ = cg ? triplet_as(cg, "IN", doc_, report_) : Vec3{};
  for (pugi::xml_node pm : el.children("pointmass")) {
    const double wt = quantity(pm, "weight", "LBS", 0.0, Need::kNonNegative, doc_);
    pugi::xml_node loc = pm.child("location");
    if (!loc) {
      report_.error(doc_.where(pm), "pointmass without <location>");
      continue;
    }
    if (pm.child("form")) report_.warning(doc_.where(pm), "pointmass <form> inertia is ignored");
    items_.push_back({wt, triplet_as(loc, "IN", doc_, report_)});
  }
  for (pugi::xml_node c : el.children()) {
    const std::string_view n = c.name();
    if (c.type() != pugi::node_element) continue;
    if (n != "ixx" && n != "iyy" && n != "izz" && n != "ixy" && n != "ixz" && n != "iyz" &&
        n != "emptywt" && n != "location" && n != "pointmass" && n != "documentation")
      report_.warning(doc_.where(c), "unknown element in <mass_balance> ignored");
  }
}

std::optional<std::filesystem::path> AircraftLoader::engine_file(const std::string& name) {
  const std::string file = name + ".xml";
  if (auto p = find_file_ci(dir_ / "Engines", file)) return p;
  if (auto p = find_file_ci(dir_ / ".." / ".." / "engine", file)) return p;
  if (auto p = find_file_ci(dir_ / "engine", file)) return p;
  return std::nullopt;
}

double AircraftLoader::quantity(pugi::xml_node parent, const char* name, std::string_view unit,
                                double fallback, Need need, const XmlDocument& doc) {
  const pugi::xml_node c = parent.child(name);
  if (!c) return fallback;
  const std::size_t errors = report_.error_count();
  const double v = number_as(c, unit, doc, report_);
  if (report_.error_count() != errors) return v;  // not a finite number, or a bad unit: said
  if (need == Need::kPositive ? v > 0.0 : v >= 0.0) return v;
  report_.error(doc.where(c), str_cat({"<", name, "> must be ",
                                       need == Need::kPositive ? "positive" : "zero or positive",
                                       ", not ", trimmed_text(c)}));
  return v;
}

bool AircraftLoader::thruster(pugi::xml_node el, Engine& e, std::size_t index) {
  pugi::xml_node loc = el.child("location");
  if (loc) {
    e.thruster_location_in = triplet_as(loc, "IN", doc_, report_);
  } else {
    report_.warning(doc_.where(el), "thruster without <location>: the origin is used");
  }
  pugi::xml_node orient = el.child("orient");
  if (orient) {
    const Vec3 o = triplet_as(orient, "RAD", doc_, report_);
    e.thruster_transform = force_transform(o.x, o.y, o.z);
  }
  const std::string file = el.attribute("file").as_string();
  if (file.empty()) {
    report_.error(doc_.where(el), "thruster needs a file= attribute");
    return false;
  }
  auto path = engine_file(file);
  if (!path) {
    report_.error(doc_.where(el),
                  "thruster file '" + file + ".xml' not found in Engines/ or ../../engine/");
    return false;
  }
  const XmlDocument tdoc = XmlDocument::load_file(*path, report_);
  if (!tdoc.ok()) return false;
  pugi::xml_node root = tdoc.root();
  const std::string kind = root.name();
  if (kind == "direct") {
    e.thruster = ThrusterKind::kDirect;
    return true;
  }
  if (kind != "propeller") {
    report_.error(tdoc.where(root),
                  "thruster type <" + kind + "> is not supported (propeller, direct)");
    return false;
  }
  e.thruster = ThrusterKind::kPropeller;
  Propeller& p = e.prop;
  p.ixx_slug_ft2 = quantity(root, "ixx", "SLUG*FT2", 0.0, Need::kPositive, tdoc);
  p.diameter_ft = quantity(root, "diameter", "FT", 0.0, Need::kPositive, tdoc);
  {
    const double d = p.diameter_ft;
    p.d4 = d * d * d * d;
    p.d5 = p.d4 * d;
    p.disk_area_ft2 = 0.25 * d * d * std::numbers::pi;
  }
  const double blades = quantity(root, "numblades", "", 2.0, Need::kPositive, tdoc);
  if (blades >= 1.0 && blades <= 100.0 && blades == std::floor(blades)) {
    p.blades = static_cast<int>(blades);
  } else if (blades > 0.0) {  // not positive: already reported
    report_.error(tdoc.where(root.child("numblades")),
                  "<numblades> must be a whole number, 1 to 100");
  }
  p.gear_ratio = quantity(root, "gearratio", "", 1.0, Need::kPositive, tdoc);
  p.min_pitch_deg = child_number_as(root, "minpitch", "", 0.0, tdoc, report_);
  p.max_pitch_deg = child_number_as(root, "maxpitch", "", 0.0, tdoc, report_);
  p.min_rpm = quantity(root, "minrpm", "", 0.0, Need::kNonNegative, tdoc);
  if (root.child("maxrpm")) {
    p.max_rpm = quantity(root, "maxrpm", "", 0.0, Need::kNonNegative, tdoc);
    p.constant_speed = true;
  }
  if (root.child("constspeed"))
    p.constant_speed = child_number_as(root, "constspeed", "", 0.0, tdoc, report_) != 0.0;
  p.ct_factor = child_number_as(root, "ct_factor", "", 1.0, tdoc, report_);
  p.cp_factor = child_number_as(root, "cp_factor", "", 1.0, tdoc, report_);
  if (pugi::xml_node s = el.child("sense")) p.sense = number(s, doc_, report_) >= 0.0 ? 1.0 : -1.0;
  if (pugi::xml_node pf = el.child("p_factor")) p.p_factor = number(pf, doc_, report_);
  if (p.p_factor < 0.0) report_.warning(doc_.where(el), "p_factor must not be negative");
  for (pugi::xml_node t : root.children("table")) {
    const std::string name = t.attribute("name").as_string();
    LookupTable table = read_lookup_table(t, tdoc, report_);
    if (name == "C_THRUST")
      p.c_thrust = std::move(table);
    else if (name == "C_POWER")
      p.c_power = std::move(table);
    else if (name == "CT_MACH")
      p.ct_mach = std::move(table);
    else if (name == "CP_MACH")
      p.cp_mach = std::move(table);
    else
      report_.warning(tdoc.where(t), "unknown propeller table '" + name + "' ignored");
  }
  if (p.c_thrust.empty() || p.c_power.empty()) {
    report_.error(tdoc.where(root), "propeller needs C_THRUST and C_POWER tables");
    return false;
  }
  if (p.variable_pitch() && (p.c_thrust.col_bp.empty() || p.c_power.col_bp.empty()))
    report_.warning(tdoc.where(root), "variable-pitch propeller with 1-D tables: pitch is ignored");
  if (!root.child("diameter") || !root.child("ixx")) {
    report_.error(tdoc.where(root), "propeller needs a positive <diameter> and <ixx>");
    return false;
  }
  p.thrust_power_share_rows = !p.variable_pitch() && p.c_thrust.col_bp.empty() &&
                              p.c_power.col_bp.empty() && p.c_thrust.row_bp.size() > 1 &&
                              p.c_thrust.row_bp == p.c_power.row_bp;
  const PropertyId pitch = e.pitch;
  m_.catalog_.set_initial(pitch, p.min_pitch_deg);
  (void)index;
  return true;
}

void AircraftLoader::engine(pugi::xml_node el, std::size_t i) {
  Engine e;
  e.throttle_pos = written(indexed("fcs/throttle-pos-norm", i, ""));
  e.advance_pos = written(indexed("fcs/advance-pos-norm", i, ""));
  e.throttle_cmd = written(indexed("fcs/throttle-cmd-norm", i, ""), "input");
  const PropertyId advance_cmd = written(indexed("fcs/advance-cmd-norm", i, ""), "input");
  m_.catalog_.set_initial(advance_cmd, 1.0);
  const std::string base = indexed("propulsion/engine", i, "");
  e.rpm = written(base + "/propeller-rpm");
  e.engine_rpm = written(base + "/engine-rpm");
  e.pitch = written(base + "/blade-angle", "input");
  e.thrust = written(base + "/thrust-lbs");
  e.power_hp = written(base + "/power-hp");
  e.advance_ratio = written(base + "/advance-ratio");
  e.torque = written(base + "/propeller-torque-ftlb");
  e.power_required = written(base + "/propeller-power-ftlbps");
  e.induced_velocity = written(base + "/prop-induced-velocity_fps");
  e.acting_y = m_.catalog_.add_hidden(base + "/acting-y");
  e.acting_z = m_.catalog_.add_hidden(base + "/acting-z");
  e.c_thrust_row = m_.catalog_.add_hidden(base + "/c-thrust-row");
  e.c_power_row = m_.catalog_.add_hidden(base + "/c-power-row");

  const std::string file = el.attribute("file").as_string();
  auto path = file.empty() ? std::nullopt : engine_file(file);
  if (!path) {
    report_.error(doc_.where(el),
                  file.empty()
                      ? std::string("engine needs a file= attribute")
                      : "engine file '" + file + ".xml' not found in Engines/ or ../../engine/");
    return;
  }
  const XmlDocument edoc = XmlDocument::load_file(*path, report_);
  if (!edoc.ok()) return;
  pugi::xml_node root = edoc.root();
  const std::string kind = root.name();
  if (kind == "electric_engine") {
    e.kind = EngineKind::kElectric;
    e.power_watts = quantity(root, "power", "WATTS", jsbsim::kHpToWatts, Need::kPositive, edoc);
  } else {
    report_.error(edoc.where(root), "engine type <" + kind +
                                        "> is not supported yet (only electric_engine; piston, "
                                        "turbine, turboprop and rocket engines are not)");
    return;
  }
  pugi::xml_node t = el.child("thruster");
  if (!t) {
    report_.error(doc_.where(el), "engine without <thruster>");
    return;
  }
  if (!thruster(t, e, i)) return;
  // The thruster's acting point starts at its location (P-factor shifts it).
  m_.catalog_.set_initial(e.acting_y, e.thruster_location_in.y);
  m_.catalog_.set_initial(e.acting_z, e.thruster_location_in.z);
  m_.engines_.push_back(std::move(e));
}

void AircraftLoader::propulsion(pugi::xml_node el) {
  std::size_t index = 0;
  for (pugi::xml_node c : el.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string_view n = c.name();
    if (n == "engine") {
      engine(c, index++);
    } else if (n == "tank") {
      pugi::xml_node loc = c.child("location");
      const double contents = quantity(c, "contents", "LBS", 0.0, Need::kNonNegative, doc_);
      if (!loc) {
        report_.error(doc_.where(c), "tank without <location>");
        continue;
      }
      items_.push_back({contents, triplet_as(loc, "IN", doc_, report_)});
    } else if (n != "documentation" && n != "dump-rate") {
      report_.warning(doc_.where(c), "unknown element in <propulsion> ignored");
    }
  }
}

void AircraftLoader::ground(pugi::xml_node el) {
  std::size_t i = 0;
  for (pugi::xml_node c : el.children("contact")) {
    GearContact g;
    g.name = c.attribute("name").as_string();
    const std::string type = c.attribute("type").as_string();
    if (type == "BOGEY") {
      g.type = GearContact::Type::kBogey;
    } else if (type == "STRUCTURE") {
      g.type = GearContact::Type::kStructure;
    } else {
      report_.error(doc_.where(c), "contact type must be BOGEY or STRUCTURE, not '" + type + "'");
      continue;
    }
    pugi::xml_node loc = c.child("location");
    if (!loc) {
      report_.error(doc_.where(c), "contact without <location>");
      continue;
    }
    g.location_in = triplet_as(loc, "IN", doc_, report_);
    constexpr Need kPos = Need::kPositive, kNonNeg = Need::kNonNegative;
    g.static_friction = quantity(c, "static_friction", "", 0.0, kNonNeg, doc_);
    g.dynamic_friction = quantity(c, "dynamic_friction", "", 0.0, kNonNeg, doc_);
    g.rolling_friction = quantity(c, "rolling_friction", "", 0.0, kNonNeg, doc_);
    g.spring_lbf_ft = quantity(c, "spring_coeff", "LBS/FT", 0.0, kPos, doc_);
    g.damping_lbf_s_ft = quantity(c, "damping_coeff", "LBS/FT/SEC", 0.0, kNonNeg, doc_);
    g.rebound_damping_lbf_s_ft =
        quantity(c, "damping_coeff_rebound", "LBS/FT/SEC", g.damping_lbf_s_ft, kNonNeg, doc_);
    g.max_steer_rad = child_number_as(c, "max_steer", "RAD", 0.0, doc_, report_);
    g.retractable = child_number_as(c, "retractable", "", 0.0, doc_, report_) != 0.0;
    const std::string brake = c.child("brake_group").text().get();
    const std::string b = std::string(trimmed_text(c.child("brake_group")));
    const ModelSlots& s = m_.slots_;
    g.has_brake = true;
    if (b == "LEFT")
      g.brake = s.left_brake;
    else if (b == "RIGHT")
      g.brake = s.right_brake;
    else if (b == "CENTER")
      g.brake = s.center_brake;
    else
      g.has_brake = false;
    (void)brake;
    g.steer = s.steer_cmd;
    g.gear_pos = s.gear_pos;
    const std::string base = indexed("gear/unit", i, "");
    g.wow = written(base + "/WOW");
    g.compression = written(base + "/compression-ft");
    m_.gear_.push_back(std::move(g));
    ++i;
  }
}

void AircraftLoader::aerodynamics(pugi::xml_node el) {
  using FA = AircraftModel::ForceAxes;
  using MA = AircraftModel::MomentAxes;
  bool have_force_axes = false;
  for (pugi::xml_node c : el.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string_view n = c.name();
    if (n == "function") {
      m_.aero_pre_.push_back(Function::compile(c, doc_, m_.catalog_, report_));
      continue;
    }
    if (n == "alphalimits" || n == "hysteresis_limits" || n == "documentation") continue;
    if (n != "axis") {
      report_.warning(doc_.where(c), "unknown element in <aerodynamics> ignored");
      continue;
    }
    const std::string axis = c.attribute("name").as_string();
    const std::string frame = lower(c.attribute("frame").as_string());
    int idx = -1;
    bool force = true;
    FA fa = FA::kWind;
    if (axis == "DRAG" || axis == "LIFT") {
      idx = axis == "DRAG" ? 0 : 2;
      fa = FA::kWind;
    } else if (axis == "SIDE") {
      idx = 1;
      fa = have_force_axes ? m_.force_axes_ : FA::kWind;
    } else if (axis == "AXIAL" || axis == "NORMAL") {
      idx = axis == "AXIAL" ? 0 : 2;
      fa = FA::kBodyAxialNormal;
    } else if (axis == "X" || axis == "Y" || axis == "Z") {
      idx = axis[0] - 'X';
      fa = frame == "wind" ? FA::kWind : frame == "stability" ? FA::kStability : FA::kBody;
    } else if (axis == "ROLL" || axis == "PITCH" || axis == "YAW") {
      force = false;
      idx = axis == "ROLL" ? 3 : axis == "PITCH" ? 4 : 5;
      m_.moment_axes_ = frame == "wind"        ? MA::kWind
                        : frame == "stability" ? MA::kStability
                                               : MA::kBody;
    } else {
      report_.error(doc_.where(c), "unknown aerodynamic axis '" + axis + "'");
      continue;
    }
    if (force && axis != "SIDE") {
      if (have_force_axes && m_.force_axes_ != fa)
        report_.warning(doc_.where(c), "mixed aerodynamic axis systems");
      m_.force_axes_ = fa;
      have_force_axes = true;
    }
    for (pugi::xml_node f : c.children()) {
      if (f.type() != pugi::node_element) continue;
      if (std::string_view(f.name()) != "function") {
        if (std::string_view(f.name()) != "documentation")
          report_.warning(doc_.where(f), "only <function> elements belong in an <axis>");
        continue;
      }
      Function fn = Function::compile(f, doc_, m_.catalog_, report_);
      if (force && std::string_view(f.attribute("apply_at_cg").as_string()) == "true")
        m_.aero_at_cg_[idx].push_back(std::move(fn));
      else
        m_.aero_[idx].push_back(std::move(fn));
    }
  }
  m_.aero_pre_list_ = Function::concatenate(m_.aero_pre_);
  for (std::size_t i = 0; i < 6; ++i) m_.aero_list_[i] = Function::concatenate(m_.aero_[i]);
  for (std::size_t i = 0; i < 3; ++i) {
    m_.aero_at_cg_list_[i] = Function::concatenate(m_.aero_at_cg_[i]);
  }
  // In the order a step evaluates them (AircraftModel::run_forces).
  const Function* const lists[9] = {
      &m_.aero_list_[0],       &m_.aero_list_[1],       &m_.aero_list_[2],
      &m_.aero_at_cg_list_[0], &m_.aero_at_cg_list_[1], &m_.aero_at_cg_list_[2],
      &m_.aero_list_[3],       &m_.aero_list_[4],       &m_.aero_list_[5]};
  m_.aero_sums_ = CoefficientSums::build(lists);
}

void AircraftLoader::load() {
  pugi::xml_node root = doc_.root();
  if (std::string_view(root.name()) != "fdm_config") {
    report_.error(doc_.where(root), "not a JSBSim aircraft: the root element must be <fdm_config>");
    return;
  }
  m_.name_ = root.attribute("name").as_string();
  intern_slots();
  if (pugi::xml_node el = root.child("metrics"))
    metrics(el);
  else
    report_.error(doc_.where(root), "missing <metrics>");
  if (pugi::xml_node el = root.child("mass_balance"))
    mass_balance(el);
  else
    report_.error(doc_.where(root), "missing <mass_balance>");
  if (pugi::xml_node el = root.child("ground_reactions")) ground(el);
  if (pugi::xml_node el = root.child("propulsion")) propulsion(el);

  // Mass properties: constant, since the supported engines burn no fuel.
  double weight = empty_weight_;
  Vec3 moment = empty_weight_ * empty_cg_;
  for (const MassItem& it : items_) {
    weight += it.weight_lbf;
    moment += it.weight_lbf * it.loc_in;
  }
  if (!(weight > 0.0) || !std::isfinite(weight)) {
    report_.error(doc_.where(root), "the aircraft weight must be positive");
    weight = 1.0;
  }
  m_.weight_lbf_ = weight;
  m_.mass_slug_ = weight * kLbToSlug;
  m_.inverse_mass_ = 1.0 / m_.mass_slug_;  // as Vec3's division by the mass computes it
  m_.cg_in_ = moment / weight;
  Mat3 j = base_j_ + point_mass_inertia(kLbToSlug * empty_weight_, empty_cg_, m_.cg_in_);
  for (const MassItem& it : items_)
    j = j + point_mass_inertia(kLbToSlug * it.weight_lbf, it.loc_in, m_.cg_in_);
  m_.j_ = j;
  if (!(std::fabs(determinant(j)) >= 1e-12) || !std::isfinite(determinant(j))) {
    report_.error(doc_.where(root), "the inertia matrix is singular");
    m_.jinv_ = Mat3::identity();
  } else {
    m_.jinv_ = inverse(j);
  }
  auto constant = [&](const char* name, double v) {
    m_.catalog_.define_constant(name, v, "mass balance");
  };
  constant("inertia/weight-lbs", weight);
  constant("inertia/mass-slugs", m_.mass_slug_);
  constant("inertia/cg-x-in", m_.cg_in_.x);
  constant("inertia/cg-y-in", m_.cg_in_.y);
  constant("inertia/cg-z-in", m_.cg_in_.z);
  constant("inertia/ixx-slugs_ft2", j.m[0][0]);
  constant("inertia/iyy-slugs_ft2", j.m[1][1]);
  constant("inertia/izz-slugs_ft2", j.m[2][2]);

  // Flight control: systems, then autopilot, then flight_control (FGFDMExec::LoadModel order).
  std::vector<pugi::xml_node> fcs_elements;
  for (pugi::xml_node s : root.children("system")) fcs_elements.push_back(s);
  if (pugi::xml_node a = root.child("autopilot")) fcs_elements.push_back(a);
  if (pugi::xml_node f = root.child("flight_control")) fcs_elements.push_back(f);
  {
    FlightControlSystem loaded =
        FlightControlSystem::load(fcs_elements, doc_, dir_, m_.catalog_, report_);
    // Keep the pass-throughs registered before loading.
    for (std::size_t i = 0; i < m_.engines_.size(); ++i) {
      const PropertyId cmd = m_.catalog_.intern(indexed("fcs/throttle-cmd-norm", i, ""));
      const PropertyId adv = m_.catalog_.intern(indexed("fcs/advance-cmd-norm", i, ""));
      loaded.add_passthrough(cmd, m_.engines_[i].throttle_pos);
      loaded.add_passthrough(adv, m_.engines_[i].advance_pos);
    }
    m_.fcs_ = std::move(loaded);
  }
  if (pugi::xml_node el = root.child("aerodynamics"))
    aerodynamics(el);
  else
    report_.error(doc_.where(root), "missing <aerodynamics>");

  for (pugi::xml_node c : root.children()) {
    if (c.type() != pugi::node_element) continue;
    const std::string_view n = c.name();
    static constexpr std::string_view known[] = {
        "fileheader",   "metrics", "mass_balance", "ground_reactions",
        "propulsion",   "system",  "autopilot",    "flight_control",
        "aerodynamics", "input",   "output",       "documentation"};
    if (std::find(std::begin(known), std::end(known), n) == std::end(known))
      report_.warning(doc_.where(c),
                      std::string("<") + std::string(n) + "> is not supported and is ignored");
  }
  // Euler angles cost three inverse trigonometric calls a step: computed only if read.
  ModelSlots& s = m_.slots_;
  for (const char* n : {"attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad",
                        "attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg"}) {
    if (m_.catalog_.find(n)) m_.euler_read_ = true;
  }
  m_.gamma_read_ = m_.catalog_.find("flight-path/gamma-rad").has_value();
  // Computed by a step only when read; otherwise they stay 0 and are constants of the model
  // (read by name from outside, they give 0 as before).
  auto late = [&](std::string_view name, bool computed) {
    return computed ? written(name) : m_.catalog_.define_constant(name, 0.0, "engine");
  };
  s.gamma = late("flight-path/gamma-rad", m_.gamma_read_);
  s.phi = late("attitude/phi-rad", m_.euler_read_);
  s.theta = late("attitude/theta-rad", m_.euler_read_);
  s.psi = late("attitude/psi-rad", m_.euler_read_);
  s.phi_deg = late("attitude/phi-deg", m_.euler_read_);
  s.theta_deg = late("attitude/theta-deg", m_.euler_read_);
  s.psi_deg = late("attitude/psi-deg", m_.euler_read_);
  // Derived slots: a group a model reads is stored by each step, per aircraft; the others are
  // the model's, computed when read by name (AircraftModel::shared_value).
  for (const DerivedSlotSpec& d : kDerivedSlotSpecs) {
    if (m_.catalog_.find(d.name)) m_.derived_stored_[static_cast<int>(d.group)] = true;
  }
  // A height over the wingspan needs one (JSBSim would divide by 0 and read inf or NaN).
  for (const char* n : {"aero/h_b-cg-ft", "aero/h_b-mac-ft"}) {
    if (m_.catalog_.find(n) && !(m_.wing_span_ > 0.0)) {
      const pugi::xml_node metrics = root.child("metrics");
      report_.error(doc_.where(metrics ? metrics : root),
                    std::string(n) +
                        " is read (the height over the wingspan): metrics needs "
                        "<wingspan>");
    }
  }
  for (const DerivedSlotSpec& d : kDerivedSlotSpecs) {
    s.*(d.field) = late(d.name, m_.derived_stored_[static_cast<int>(d.group)]);
  }
  // Lever arms of the model's constant points (the CG is fixed): once here, not every step.
  m_.aero_rp_body_ = structural_to_body(m_.aero_rp_in_, m_.cg_in_);
  for (Engine& e : m_.engines_) {
    e.thruster_location_body = structural_to_body(e.thruster_location_in, m_.cg_in_);
  }
  m_.catalog_.report_unwritten(report_);
}

AircraftModel::~AircraftModel() = default;

std::shared_ptr<const AircraftModel> AircraftModel::load(const std::filesystem::path& path,
                                                         LoadReport& report) {
  std::error_code ec;
  std::filesystem::path file = path;
  if (std::filesystem::is_directory(path, ec)) {
    std::filesystem::path dir = path;
    if (dir.filename().empty()) dir = dir.parent_path();
    auto found = find_file_ci(dir, dir.filename().string() + ".xml");
    if (!found) {
      report.error(path.string(), "no " + dir.filename().string() + ".xml in the aircraft folder");
      return nullptr;
    }
    file = *found;
  }
  const XmlDocument doc = XmlDocument::load_file(file, report);
  if (!doc.ok()) return nullptr;
  return load_document(doc, file.parent_path(), report);
}

std::shared_ptr<const AircraftModel> AircraftModel::load_string(
    std::string_view xml, const std::filesystem::path& aircraft_dir, LoadReport& report) {
  const XmlDocument doc = XmlDocument::load_string(xml, "<string>", report);
  if (!doc.ok()) return nullptr;
  return load_document(doc, aircraft_dir, report);
}

std::shared_ptr<const AircraftModel> AircraftModel::load_document(
    const XmlDocument& doc, const std::filesystem::path& aircraft_dir, LoadReport& report) {
  std::shared_ptr<AircraftModel> m(new AircraftModel());
  AircraftLoader(*m, doc, aircraft_dir, report).load();
  if (report.has_errors()) return nullptr;
  m->finish_layout();
  // Which slots are constants nothing reads is known only at the end of a load, when every
  // function and component has its slots: a second load of the same document interns them
  // into slots after the per-aircraft ones (the others keep their order, so the compiled code
  // is the same). Loading is deterministic, so it comes out so; if not, the first load stands.
  const std::vector<std::string> shared = m->catalog_.shareable_names();
  if (shared.empty()) return m;
  std::shared_ptr<AircraftModel> two(new AircraftModel());
  two->catalog_.reserve_shared(shared, m->catalog_.size() - shared.size());
  LoadReport again;  // the same diagnostics as the first load's, already in `report`
  AircraftLoader(*two, doc, aircraft_dir, again).load();
  if (again.has_errors() || !two->catalog_.layout_complete() ||
      two->catalog_.size() != m->catalog_.size()) {
    return m;
  }
  two->finish_layout();
  return two;
}

void AircraftModel::finish_layout() {
  const std::vector<double> all = catalog_.initial_values();
  const auto split = static_cast<std::ptrdiff_t>(catalog_.per_aircraft_size());
  initial_props_.assign(all.begin(), all.begin() + split);
  shared_props_.assign(all.begin() + split, all.end());
  derived_.assign(shared_props_.size(), nullptr);
  for (const DerivedSlotSpec& d : kDerivedSlotSpecs) {
    const PropertyId id = slots_.*(d.field);
    if (!derived_stored_[static_cast<int>(d.group)] && id >= initial_props_.size())
      derived_[id - initial_props_.size()] = d.field;
  }
}

}  // namespace aerie::fdm
