// The Rascal 110 as a whole: loading and its errors, mass properties, trim, the physical checks
// that need no reference (trim holds, energy without propulsion and drag, stall speed from the
// lift table, sitting still on the gear, a failed aircraft), crashes and the envelope, and the
// flight files of `aerie fly`.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <sys/stat.h>
#include <unistd.h>
#include <pugixml.hpp>

#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/atmosphere.hpp"
#include "aerie/fdm/earth.hpp"
#include "aerie/fdm/flight.hpp"
#include "aerie/fdm/jsbsim_units.hpp"
#include "aerie/fdm/trim.hpp"
#include "rascal_model.hpp"
#include "reference_flight.hpp"

namespace aerie::fdm {
namespace {

constexpr double kD2R = units::kDegToRad;
constexpr double kDt = 1.0 / 120.0;
using jsbsim::kKtsToFps;

using testing::rascal;
using testing::rascal_xml;
using testing::request;

TEST(Aircraft, LoadsFromFolderOrFile) {
  LoadReport a, b;
  EXPECT_NE(AircraftModel::load(testing::rascal_dir(), a), nullptr) << a.format();
  EXPECT_NE(AircraftModel::load(testing::rascal_dir() + "/rascal110.xml", b), nullptr)
      << b.format();
}

TEST(Aircraft, FolderAndFileNamesMayDifferInCase) {
  // The reference layout: aircraft/Rascal110/rascal110.xml-style names, engines two levels up
  // in engine/ as in a JSBSim root.
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("aerie_fdm_case_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "aircraft" / "Rascal110");
  std::filesystem::create_directories(root / "engine");
  std::filesystem::copy_file(testing::rascal_dir() + "/rascal110.xml",
                             root / "aircraft" / "Rascal110" / "rascal110.xml");
  for (const char* f : {"electric_2207w.xml", "prop_18x8.xml"})
    std::filesystem::copy_file(testing::rascal_dir() + "/Engines/" + f, root / "engine" / f);
  LoadReport report;
  auto m = AircraftModel::load(root / "aircraft" / "Rascal110", report);
  EXPECT_NE(m, nullptr) << report.format();
  if (m) {
    EXPECT_EQ(m->engine_count(), 1u);
  }
  std::filesystem::remove_all(root);
}

TEST(Aircraft, MassPropertiesAsJsbsim) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  EXPECT_DOUBLE_EQ(m->weight_lbf(), 14.5);
  EXPECT_NEAR(m->cg_in().x, 36.3958621, 1e-6);
  EXPECT_NEAR(m->cg_in().z, 3.3903017, 1e-6);
  EXPECT_NEAR(m->inertia().m[0][0], 1.96008, 1e-5);
  EXPECT_NEAR(m->inertia().m[1][1], 1.56008, 1e-5);
  EXPECT_NEAR(m->inertia().m[2][2], 1.91000, 1e-5);
  EXPECT_NEAR(m->inertia().m[0][2], -6.84e-5, 1e-7);
}

TEST(Aircraft, MissingEngineFileIsAnErrorWithItsLine) {
  std::string xml = rascal_xml();
  const std::string from = "file=\"prop_18x8\"";
  xml.replace(xml.find(from), from.size(), "file=\"no_such_prop\"");
  LoadReport report;
  EXPECT_EQ(AircraftModel::load_string(xml, testing::rascal_dir(), report), nullptr);
  EXPECT_TRUE(report.mentions("no_such_prop.xml' not found")) << report.format();
  EXPECT_NE(report.format().find("<string>:"), std::string::npos) << report.format();
}

TEST(Aircraft, UnknownElementsAndReadOnlyPropertiesAreReported) {
  std::string xml = rascal_xml();
  xml.replace(xml.find("</fdm_config>"), 13, "<external_reactions/></fdm_config>");
  const std::string cd0 = "<property>aero/cl-squared</property>";
  xml.replace(xml.find(cd0), cd0.size(), "<property>aero/never-written</property>");
  LoadReport report;
  EXPECT_NE(AircraftModel::load_string(xml, testing::rascal_dir(), report), nullptr);
  EXPECT_TRUE(report.mentions("not supported")) << report.format();
  EXPECT_TRUE(report.mentions("aero/never-written")) << report.format();
}

// `aerie fly --aircraft /dev/zero` read without bound: the loader refuses what is not a regular
// file (a device, a FIFO, also under the aircraft folder's name), a folder without its X.xml,
// and files over the limit, each naming the file.
TEST(Aircraft, RefusesDevicesFifosFoldersWithoutTheirFileAndHugeFiles) {
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("aerie_fdm_refuse_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "empty");
  std::filesystem::create_directories(root / "piped");
  ASSERT_EQ(::mkfifo((root / "fifo.xml").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((root / "piped" / "piped.xml").c_str(), 0600), 0);
  std::ofstream(root / "big.xml") << "<fdm_config/>";
  std::filesystem::resize_file(root / "big.xml", 100u << 20);
  const std::pair<std::filesystem::path, std::string> cases[] = {
      {"/dev/zero", "/dev/zero: error: cannot read: not a regular file"},
      {root / "fifo.xml",
       (root / "fifo.xml").string() + ": error: cannot read: not a regular file"},
      {root / "piped",
       (root / "piped" / "piped.xml").string() + ": error: cannot read: not a regular file"},
      {root / "empty", (root / "empty").string() + ": error: no empty.xml in the aircraft folder"},
      {root / "big.xml", (root / "big.xml").string() +
                             ": error: cannot read: larger than the limit of 67108864 bytes"}};
  for (const auto& [path, message] : cases) {
    LoadReport report;
    EXPECT_EQ(AircraftModel::load(path, report), nullptr) << path;
    EXPECT_EQ(report.format(), message + "\n");
  }
  std::filesystem::remove_all(root);
}

TEST(Aircraft, NotAnAircraft) {
  LoadReport report;
  EXPECT_EQ(AircraftModel::load_string("<propeller/>", ".", report), nullptr);
  EXPECT_TRUE(report.has_errors());
}

// A copy of the Rascal (aircraft file and engine files) in a folder of its own, to edit and load.
class RascalCopy {
 public:
  RascalCopy() {
    static int counter = 0;
    root_ = std::filesystem::temp_directory_path() /
            ("aerie_fdm_copy_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(dir() / "Engines");
    std::filesystem::copy_file(testing::rascal_dir() + "/rascal110.xml", dir() / "rascal110.xml");
    for (const char* f : {"electric_2207w.xml", "prop_18x8.xml"})
      std::filesystem::copy_file(testing::rascal_dir() + "/Engines/" + f, dir() / "Engines" / f);
  }
  ~RascalCopy() { std::filesystem::remove_all(root_); }
  RascalCopy(const RascalCopy&) = delete;
  RascalCopy& operator=(const RascalCopy&) = delete;
  RascalCopy(RascalCopy&&) = delete;
  RascalCopy& operator=(RascalCopy&&) = delete;

  [[nodiscard]] std::filesystem::path dir() const { return root_ / "rascal110"; }
  // Replaces the first `from` in `file` (relative to dir()) by `to`; returns its 1-based line.
  int replace(const std::string& file, const std::string& from, const std::string& to) const {
    std::string text;
    {
      std::ifstream in(dir() / file);
      std::stringstream ss;
      ss << in.rdbuf();
      text = ss.str();
    }
    const std::size_t at = text.find(from);
    if (at == std::string::npos) {
      ADD_FAILURE() << from << " not in " << file;
      return 0;
    }
    text.replace(at, from.size(), to);
    std::ofstream(dir() / file) << text;
    return 1 +
           static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }

 private:
  std::filesystem::path root_;
};

struct BadValue {
  const char* file;     // relative to the aircraft folder
  const char* from;     // text replaced
  const char* to;       // by this
  const char* element;  // the element the error names
  const char* message;  // part of the message
};

// "wingarea=nan": the element and the value put in (test names are made of it).
void PrintTo(const BadValue& b, std::ostream* os) {
  std::string value;
  bool in_tag = false;
  for (const char c : std::string_view(b.to)) {
    if (c == '<') in_tag = true;
    if (!in_tag && c == '>') value.clear();  // the end of an opening tag: the value follows
    if (!in_tag && c != '>' && !(c == ' ' && (value.empty() || value.back() == ' '))) value += c;
    if (c == '>') in_tag = false;
  }
  while (!value.empty() && value.back() == ' ') value.pop_back();
  *os << b.element << "=" << value;
}

class BadValues : public ::testing::TestWithParam<BadValue> {};

// A value a model cannot use is a load error at the element and line that hold it.
TEST_P(BadValues, AreLoadErrorsAtTheirElementAndLine) {
  const BadValue& b = GetParam();
  RascalCopy copy;
  const int line = copy.replace(b.file, b.from, b.to);
  LoadReport report;
  EXPECT_EQ(AircraftModel::load(copy.dir(), report), nullptr);
  const std::string where =
      (copy.dir() / b.file).string() + ":" + std::to_string(line) + ": <" + b.element + ">";
  bool found = false;
  for (const Diagnostic& d : report.diagnostics()) {
    found = found || (d.severity == Diagnostic::Severity::kError && d.where == where &&
                      d.message.find(b.message) != std::string::npos);
  }
  EXPECT_TRUE(found) << "expected " << where << ": error: ..." << b.message << "\n"
                     << report.format();
}

constexpr const char* kXml = "rascal110.xml";
constexpr const char* kMotor = "Engines/electric_2207w.xml";
constexpr const char* kProp = "Engines/prop_18x8.xml";
constexpr const char* kFinite = "expected a finite number";
constexpr const char* kPositive = "must be positive";

INSTANTIATE_TEST_SUITE_P(
    Aircraft, BadValues,
    ::testing::Values(
        BadValue{kXml, "> 10.57 </wingarea>", "> nan </wingarea>", "wingarea", kFinite},
        BadValue{kXml, "> 10.57 </wingarea>", "> -10.57 </wingarea>", "wingarea", kPositive},
        BadValue{kXml, "\"FT2\"> 10.57 </wingarea>", "\"M2\"> 1e308 </wingarea>", "wingarea",
                 "out of the range of a double"},
        BadValue{kXml, "> 9.17 </wingspan>", "> inf </wingspan>", "wingspan", kFinite},
        BadValue{kXml, "> 1.15 </chord>", "> -1.15 </chord>", "chord", kPositive},
        BadValue{kXml, "> 1.69 </htailarea>", "> -1.69 </htailarea>", "htailarea",
                 "must be zero or positive"},
        BadValue{kXml, "> 13 </emptywt>", "> -13 </emptywt>", "emptywt", kPositive},
        BadValue{kXml, "> 13 </emptywt>", "> NaN </emptywt>", "emptywt", kFinite},
        BadValue{kXml, "> 1.95 </ixx>", "> -1.95 </ixx>", "ixx", kPositive},
        BadValue{kXml, "> 1.55 </iyy>", "> 1e999 </iyy>", "iyy", kFinite},
        BadValue{kXml, "> 1.91 </izz>", "> 0 </izz>", "izz", kPositive},
        BadValue{kXml, "<x> 36.4 </x>", "<x> -inf </x>", "x", kFinite},
        BadValue{kXml, "> 120 </spring_coeff>", "> -120 </spring_coeff>", "spring_coeff",
                 kPositive},
        BadValue{kXml, "> 0.8 </static_friction>", "> -0.8 </static_friction>", "static_friction",
                 "must be zero or positive"},
        BadValue{kXml, "> 1.5 </contents>", "> -1.5 </contents>", "contents",
                 "must be zero or positive"},
        BadValue{kXml, "<value>0.04</value>", "<value>nan</value>", "value", kFinite},
        BadValue{kXml, "<min>-1</min>", "<min>infinity</min>", "min", "is not a finite number"},
        BadValue{kXml, "-0.26    0.056", "-0.26    inf", "tableData", "bad number \"inf\""},
        BadValue{kMotor, "> 2207.27 </power>", "> -2207.27 </power>", "power", kPositive},
        BadValue{kMotor, "> 2207.27 </power>", "> inf </power>", "power", kFinite},
        BadValue{kProp, "> 18 </diameter>", "> -18 </diameter>", "diameter", kPositive},
        BadValue{kProp, "> 0.00085 </ixx>", "> nan </ixx>", "ixx", kFinite},
        BadValue{kProp, "> 2 </numblades>", "> 2.5 </numblades>", "numblades", "whole number"},
        BadValue{kProp, "0.3   0.0655", "0.3   nan", "tableData", "bad number 'nan'"}));

TEST(Trim, ConvergesAndMatchesTheReferenceTrim) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  TrimRequest r = request(45.0, 14000.0);
  r.psi_deg = 0.0;
  const TrimResult t = trim(*m, r);
  ASSERT_TRUE(t.converged) << t.message;
  // The reference trim (JSBSim, README): throttle 0.15552751661017611, elevator
  // -0.16341852628858583, aileron 0.027093252546266506, rudder 0.023552712669175253, theta
  // 0.78155689 deg, RPM 4336.4517. JSBSim's trim stopped at wdot = 5.6e-5 ft/s^2.
  EXPECT_NEAR(t.state.controls.throttle, 0.15552751661017611, 1e-4);
  EXPECT_NEAR(t.state.controls.elevator, -0.16341852628858583, 1e-4);
  EXPECT_NEAR(t.state.controls.aileron, 0.027093252546266506, 1e-4);
  EXPECT_NEAR(t.state.controls.rudder, 0.023552712669175253, 1e-4);
  EXPECT_NEAR(t.state.theta_rad / kD2R, 0.78155689352741142, 1e-3);
  EXPECT_NEAR(t.state.prop_rpm, 4336.4517131537532, 0.5);
}

class TrimHolds : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(TrimHolds, AltitudeAndAirspeedFor10s) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  const auto [kts, alt] = GetParam();
  const TrimResult t = trim(*m, request(kts, alt));
  ASSERT_TRUE(t.converged) << t.message;
  AircraftState s = m->make_state();
  m->initialize(s, t.state);
  const FlightData d0 = m->data(s);
  double worst_alt = 0.0, worst_kts = 0.0;
  for (int i = 0; i < 1200; ++i) {
    m->step(s, kDt);
    const FlightData d = m->data(s);
    worst_alt = std::max(worst_alt, std::fabs(d.alt_msl_ft - d0.alt_msl_ft));
    worst_kts = std::max(worst_kts, std::fabs(d.vtrue_kts - kts));
  }
  EXPECT_LT(worst_alt, 1.0);
  EXPECT_LT(worst_kts, 0.05);
}

INSTANTIATE_TEST_SUITE_P(Speeds, TrimHolds,
                         ::testing::Values(std::make_tuple(45.0, 14000.0),
                                           std::make_tuple(35.0, 3000.0),
                                           std::make_tuple(60.0, 8000.0)));

TEST(Trim, SteadyTurnKeepsItsRate) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  const TrimResult t = trim(*m, request(50.0, 6000.0, 8.0));
  ASSERT_TRUE(t.converged) << t.message;
  EXPECT_GT(t.state.phi_rad, 0.1);  // banked right for a right turn
  AircraftState s = m->make_state();
  m->initialize(s, t.state);
  const double psi0 = m->data(s).psi_deg;
  const double alt0 = m->data(s).alt_msl_ft;
  for (int i = 0; i < 600; ++i) m->step(s, kDt);
  EXPECT_NEAR(std::remainder(m->data(s).psi_deg - psi0, 360.0), 40.0, 0.5);
  EXPECT_NEAR(m->data(s).alt_msl_ft, alt0, 1.0);
}

TEST(Trim, ImpossibleSpeedFailsWithAReason) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  const TrimResult t = trim(*m, request(200.0, 1000.0));
  EXPECT_FALSE(t.converged);
  EXPECT_FALSE(t.message.empty());
}

// At 70 fps over 39 N 105 W, heading north, banked phi and pitched theta (rad), not trimmed.
InitialState banked_and_pitched(double alt_msl_ft, double phi, double theta, Controls c) {
  InitialState ic;
  ic.lat_deg = 39.0;
  ic.lon_deg = -105.0;
  ic.alt_msl_ft = alt_msl_ft;
  ic.phi_rad = phi;
  ic.theta_rad = theta;
  ic.uvw_fps = {70.0, 0.0, 0.0};
  ic.prop_rpm = 4000.0;
  ic.controls = c;
  return ic;
}

// Potential energy per unit mass in the rotating frame: J2 gravitation plus the centrifugal
// potential.
// The attitude and flight-path angles are computed only for a model that reads them, and their
// slots are interned after all others: a step writes them to their own slots (and to nothing
// else: the pilot commands, the first slots, keep their values).
TEST(Aircraft, AttitudeAndFlightPathAnglesGoToTheirOwnSlotsWhenRead) {
  auto m = testing::rascal_reading(
      "<function name='aero/probe-angles'><sum><property>attitude/phi-rad</property>"
      "<property>flight-path/gamma-rad</property></sum></function>");
  ASSERT_NE(m, nullptr);
  AircraftState s = m->make_state();
  m->initialize(s, banked_and_pitched(5000.0, 0.3, 0.1, {0.125, -0.25, 0.0625, 0.5}));
  auto slot = [&](const char* name) { return m->property(s, *m->find_property(name)); };
  for (int i = 0; i < 3; ++i) {
    const FlightData d = m->data(s);
    EXPECT_NEAR(slot("attitude/phi-rad"), d.phi_deg * std::numbers::pi / 180.0, 1e-12);
    EXPECT_NEAR(slot("attitude/theta-deg"), d.theta_deg, 1e-9);
    const double gamma = std::atan2(-d.vned_fps.z, std::hypot(d.vned_fps.x, d.vned_fps.y));
    EXPECT_NEAR(slot("flight-path/gamma-rad"), gamma, 1e-12);
    EXPECT_GT(slot("flight-path/gamma-rad"), 0.05);  // climbing: pitched up, wings level in v
    EXPECT_EQ(slot("aero/probe-angles"), slot("attitude/phi-rad") + slot("flight-path/gamma-rad"));
    EXPECT_EQ(slot("fcs/aileron-cmd-norm"), 0.125);
    EXPECT_EQ(slot("fcs/elevator-cmd-norm"), -0.25);
    EXPECT_EQ(slot("fcs/rudder-cmd-norm"), 0.0625);
    m->step(s, kDt);
  }
}

// The Rascal's constants that no step reads or writes (most of metrics/* and inertia/*, the
// attitude angles nothing computes) are kept once per model, not in each aircraft: readable by
// name, refused with a message when set per aircraft. What a step reads (metrics/Sw-sqft, in
// the aerodynamic products), writes or takes from outside (wind) stays per aircraft.
TEST(Aircraft, ModelConstantsAreSharedNotCopiedIntoEachAircraft) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  EXPECT_GT(m->shared_slots(), 20U);
  EXPECT_EQ(m->per_aircraft_slots() + m->shared_slots(), m->catalog().size());
  EXPECT_EQ(m->state_bytes(), sizeof(AircraftState) + m->per_aircraft_slots() * sizeof(double));
  EXPECT_EQ(m->shared_bytes(), m->shared_slots() * sizeof(double));
  AircraftState s = m->make_state();
  EXPECT_EQ(s.props.size(), m->per_aircraft_slots());
  auto id = [&](const char* name) {
    const auto found = m->find_property(name);
    EXPECT_TRUE(found.has_value()) << name;
    return found.value_or(0);
  };
  for (const char* shared : {"metrics/lh-ft", "inertia/mass-slugs", "attitude/phi-rad"})
    EXPECT_GE(id(shared), m->per_aircraft_slots()) << shared;
  for (const char* own : {"metrics/Sw-sqft", "aero/qbar-psf", "atmosphere/wind-north-fps",
                          "fcs/elevator-cmd-norm", "propulsion/engine/propeller-rpm"})
    EXPECT_LT(id(own), m->per_aircraft_slots()) << own;
  EXPECT_EQ(m->property(s, id("metrics/lh-ft")), 3.28);
  EXPECT_EQ(m->property(s, id("metrics/Sw-sqft")), 10.57);
  EXPECT_EQ(m->property(s, id("inertia/mass-slugs")), m->mass_slug());
  EXPECT_EQ(m->property(s, id("attitude/phi-rad")), 0.0);
  try {
    m->set_property(s, id("inertia/mass-slugs"), 1.0);
    ADD_FAILURE() << "a shared constant was set per aircraft";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inertia/mass-slugs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rascal110"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m->property(s, id("inertia/mass-slugs")), m->mass_slug());
  EXPECT_THROW(m->set_property(s, static_cast<PropertyId>(m->catalog().size()), 1.0),
               std::invalid_argument);

  // A wind set by name moves the aircraft off the calm one's path.
  const TrimResult t = trim(*m, request(45.0, 14000.0));
  AircraftState calm = m->make_state(), windy = m->make_state();
  m->initialize(calm, t.state);
  m->initialize(windy, t.state);
  m->set_property(windy, id("atmosphere/wind-north-fps"), 20.0);
  EXPECT_EQ(m->property(windy, id("atmosphere/wind-north-fps")), 20.0);
  for (int i = 0; i < 120; ++i) {
    m->step(calm, kDt);
    m->step(windy, kDt);
  }
  EXPECT_GT(std::fabs(m->data(windy).vtrue_kts - m->data(calm).vtrue_kts), 0.1);
}

// A model function that reads a metrics constant, and an FCS <property> declaration nothing
// reads, keep those slots in each aircraft: the first because a step reads it, the second
// because it is how a JSBSim model declares a property set from outside.
TEST(Aircraft, ReadConstantsAndDeclaredPropertiesStayPerAircraft) {
  std::string xml = rascal_xml();
  const std::string fcs = "<flight_control name=\"rascal110 direct controls\">";
  ASSERT_NE(xml.find(fcs), std::string::npos);
  xml.replace(xml.find(fcs), fcs.size(), fcs + "<property value=\"2.5\">ap/setpoint</property>");
  const std::string aero = "<aerodynamics>";
  xml.replace(xml.find(aero), aero.size(),
              aero +
                  "<function name=\"aero/probe-lh\"><product><property>metrics/lh-ft"
                  "</property><property>aero/qbar-psf</property></product></function>");
  LoadReport report;
  auto m = AircraftModel::load_string(xml, testing::rascal_dir(), report);
  ASSERT_NE(m, nullptr) << report.format();
  const auto lh = m->find_property("metrics/lh-ft");
  const auto setpoint = m->find_property("ap/setpoint");
  const auto probe = m->find_property("aero/probe-lh");
  ASSERT_TRUE(lh && setpoint && probe);
  EXPECT_LT(*lh, m->per_aircraft_slots());
  EXPECT_LT(*setpoint, m->per_aircraft_slots());
  EXPECT_EQ(m->shared_slots(), rascal()->shared_slots() - 1);  // lh-ft only
  AircraftState s = m->make_state();
  m->initialize(s, trim(*m, request(45.0, 14000.0)).state);
  EXPECT_EQ(m->property(s, *setpoint), 2.5);
  m->set_property(s, *setpoint, -1.0);
  EXPECT_EQ(m->property(s, *setpoint), -1.0);
  EXPECT_EQ(m->property(s, *probe), 3.28 * m->property(s, *m->find_property("aero/qbar-psf")));
}

// The position slots JSBSim's FGAuxiliary gives (ground-effect tables read aero/h_b-mac-ft):
// the geocentric latitude and the longitude, and the heights of the CG and of the aerodynamic
// reference point over the wingspan. Checked against the same quantities worked out here from
// data() and the Rascal's metrics (its AERORP at x 37.4 in, y 0, z 0, against the CG of its mass
// balance), near the ground, pitched and banked, where the two heights differ.
TEST(Aircraft, PositionSlotsAreTheGeocentricPositionAndTheHeightsOverTheWingspan) {
  auto m = testing::rascal_reading(
      "<function name='aero/probe-position'><sum><property>aero/h_b-mac-ft</property>"
      "<property>aero/h_b-cg-ft</property><property>position/lat-gc-rad</property>"
      "<property>position/long-gc-rad</property></sum></function>");
  ASSERT_NE(m, nullptr);
  AircraftState s = m->make_state();
  m->initialize(s, banked_and_pitched(30.0, 0.4, 0.2, {0.0, -0.1, 0.0, 0.5}));
  auto slot = [&](const char* name) { return m->property(s, *m->find_property(name)); };
  const double span = slot("metrics/bw-ft");
  ASSERT_EQ(span, 9.17);
  // The reference point from the CG in ft, body axes (x forward, z down; structural x aft, z up).
  const Vec3 rp_body{(slot("inertia/cg-x-in") - 37.4) / 12.0,
                     (0.0 - slot("inertia/cg-y-in")) / 12.0,
                     (slot("inertia/cg-z-in") - 0.0) / 12.0};
  for (int i = 0; i < 12; ++i) {
    m->step(s, kDt);
    const FlightData d = m->data(s);
    const double h = slot("position/h-agl-ft");
    const double lat_gc = std::atan2(d.ecef_ft.z, std::hypot(d.ecef_ft.x, d.ecef_ft.y));
    EXPECT_NEAR(slot("position/lat-gc-rad"), lat_gc, 1e-15);
    EXPECT_NEAR(slot("position/long-gc-rad"), d.lon_deg * std::numbers::pi / 180.0, 1e-15);
    EXPECT_NEAR(slot("aero/h_b-cg-ft"), h / span, 1e-15);
    // The down row of the body-to-local rotation, from the Euler angles.
    const double phi = d.phi_deg * std::numbers::pi / 180.0;
    const double theta = d.theta_deg * std::numbers::pi / 180.0;
    const double rp_down = -std::sin(theta) * rp_body.x +
                           std::sin(phi) * std::cos(theta) * rp_body.y +
                           std::cos(phi) * std::cos(theta) * rp_body.z;
    EXPECT_NEAR(slot("aero/h_b-mac-ft"), (h - rp_down) / span, 1e-12);
    EXPECT_GT(slot("aero/h_b-cg-ft") - slot("aero/h_b-mac-ft"), 0.02)
        << "the reference point is below the CG";
    EXPECT_EQ(slot("aero/probe-position"), slot("aero/h_b-mac-ft") + slot("aero/h_b-cg-ft") +
                                               slot("position/lat-gc-rad") +
                                               slot("position/long-gc-rad"));
  }
}

// A model whose functions read a height over the wingspan needs a wingspan.
TEST(Aircraft, AHeightOverTheWingspanNeedsAWingspan) {
  std::string xml = rascal_xml();
  const std::string span = "<wingspan unit=\"FT\"> 9.17 </wingspan>";
  ASSERT_NE(xml.find(span), std::string::npos);
  xml.erase(xml.find(span), span.size());
  const std::string aero = "<aerodynamics>";
  xml.insert(xml.find(aero) + aero.size(),
             "<function name='aero/probe-ge'><property>aero/h_b-mac-ft</property></function>");
  LoadReport report;
  EXPECT_EQ(AircraftModel::load_string(xml, testing::rascal_dir(), report), nullptr);
  EXPECT_NE(report.format().find("aero/h_b-mac-ft is read (the height over the wingspan): "
                                 "metrics needs <wingspan>"),
            std::string::npos)
      << report.format();
}

// The derived slots (alpha in degrees, knots, total forces, accelerations, ...: model_slots.hpp)
// that the Rascal does not read are not stored by its steps; read by name they are computed
// from the state. A Rascal that reads one slot of each group stores them all: over a flight
// with moving controls and wind both give the same bits for every derived slot.
TEST(Aircraft, DerivedSlotsComputedOnReadEqualTheStoredOnes) {
  std::string xml = rascal_xml();
  std::string probe = "<function name=\"aero/probe-derived\"><sum>";
  for (const char* name : {"velocities/u-fps", "atmosphere/sigma", "velocities/vtrue-kts",
                           "aero/qbar-area", "accelerations/Nz", "aero/h_b-mac-ft"})
    probe += std::string("<property>") + name + "</property>";
  probe += "</sum></function>";
  const std::string aero = "<aerodynamics>";
  xml.replace(xml.find(aero), aero.size(), aero + probe);
  LoadReport report;
  auto stored = AircraftModel::load_string(xml, testing::rascal_dir(), report);
  ASSERT_NE(stored, nullptr) << report.format();
  auto computed = rascal();
  EXPECT_EQ(stored->per_aircraft_slots(),  // and the probe's output
            computed->per_aircraft_slots() + std::size(kDerivedSlotSpecs) + 1);
  const TrimResult t = trim(*computed, request(45.0, 14000.0));
  AircraftState a = computed->make_state(), b = stored->make_state();
  computed->initialize(a, t.state);
  stored->initialize(b, t.state);
  for (int i = 0; i < 240; ++i) {
    const Controls c{0.2 * std::sin(0.05 * i), -0.1 + 0.05 * std::cos(0.03 * i), 0.05, 0.6};
    computed->set_controls(a, c);
    stored->set_controls(b, c);
    if (i == 60) {
      computed->set_property(a, *computed->find_property("atmosphere/wind-east-fps"), 15.0);
      stored->set_property(b, *stored->find_property("atmosphere/wind-east-fps"), 15.0);
    }
    computed->step(a, kDt);
    stored->step(b, kDt);
    for (const DerivedSlotSpec& d : kDerivedSlotSpecs) {
      const PropertyId in_a = *computed->find_property(d.name);
      const PropertyId in_b = *stored->find_property(d.name);
      ASSERT_GE(in_a, computed->per_aircraft_slots()) << d.name;
      ASSERT_LT(in_b, stored->per_aircraft_slots()) << d.name;
      const double va = computed->property(a, in_a), vb = stored->property(b, in_b);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(va), std::bit_cast<std::uint64_t>(vb))
          << d.name << " at step " << i << ": " << va << " computed, " << vb << " stored";
    }
  }
  EXPECT_NE(computed->property(a, *computed->find_property("forces/fbz-total-lbs")), 0.0);
  try {
    computed->set_property(a, *computed->find_property("velocities/vtrue-kts"), 1.0);
    ADD_FAILURE() << "a derived slot was set";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("velocities/vtrue-kts is computed"), std::string::npos)
        << e.what();
  }
}

double potential(const Vec3& p) {
  const double r = norm(p);
  const double s = p.z / r;
  const double ar = earth::kSemiMajor_ft / r;
  const double w = earth::kRotationRate_rad_s;
  return -earth::kGM_ft3_s2 / r * (1.0 - 0.5 * earth::kJ2 * ar * ar * (3.0 * s * s - 1.0)) -
         0.5 * w * w * (p.x * p.x + p.y * p.y);
}

TEST(Physics, EnergyIsConservedWithoutPropulsionAndDrag) {
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(rascal_xml().c_str()));
  pugi::xml_node root = doc.child("fdm_config");
  root.remove_child("propulsion");
  pugi::xml_node aero = root.child("aerodynamics");
  for (pugi::xml_node axis = aero.child("axis"); axis;) {
    pugi::xml_node next = axis.next_sibling("axis");
    if (std::string_view(axis.attribute("name").as_string()) == "DRAG") aero.remove_child(axis);
    axis = next;
  }
  std::ostringstream out;
  doc.save(out);
  LoadReport report;
  auto m = AircraftModel::load_string(out.str(), testing::rascal_dir(), report);
  ASSERT_NE(m, nullptr) << report.format();
  // Start from the reference cruise state (no thrust now: a glide with phugoid swings).
  const auto ref = testing::read_csv(testing::data_dir() + "a_cruise.csv");
  InitialState ic = testing::initial_state_from_row0(ref);
  AircraftState s = m->make_state();
  m->initialize(s, ic);
  auto energy = [&](const AircraftState& st) {
    const FlightData d = m->data(st);
    return 0.5 * norm_squared(d.vned_fps) + potential(d.ecef_ft);
  };
  const double e0 = energy(s);
  const FlightData d0 = m->data(s);
  const double scale = 0.5 * norm_squared(d0.vned_fps) + 32.174 * d0.alt_msl_ft;
  double worst = 0.0, min_alt = d0.alt_msl_ft, max_kinetic = 0.0;
  for (int i = 0; i < 7200; ++i) {
    m->step(s, kDt);
    worst = std::max(worst, std::fabs(energy(s) - e0));
    const FlightData d = m->data(s);
    min_alt = std::min(min_alt, d.alt_msl_ft);
    max_kinetic = std::max(max_kinetic, 0.5 * norm_squared(d.vned_fps));
  }
  EXPECT_LT(min_alt, d0.alt_msl_ft - 100.0);  // it did trade height for speed
  EXPECT_LT(worst / scale, 1e-3);
  // Stricter: within 0.1 % of the largest kinetic energy of the flight.
  EXPECT_LT(worst / max_kinetic, 1e-3);
}

double lift_table_max(const std::string& xml) {
  pugi::xml_document doc;
  doc.load_string(xml.c_str());
  double best = 0.0;
  for (pugi::xml_node axis : doc.child("fdm_config").child("aerodynamics").children("axis")) {
    if (std::string_view(axis.attribute("name").as_string()) != "LIFT") continue;
    for (pugi::xml_node f : axis.children("function")) {
      pugi::xml_node table = f.child("product").child("table");
      if (!table) continue;
      std::istringstream data(table.child("tableData").text().get());
      double a = 0.0, cl = 0.0;
      while (data >> a >> cl) best = std::max(best, cl);
    }
  }
  return best;
}

TEST(Physics, StallSpeedFromTheLiftTable) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  const double cl_max = lift_table_max(rascal_xml());
  ASSERT_NEAR(cl_max, 1.4, 1e-12);
  const TrimResult t = trim(*m, request(40.0, 6000.0));
  ASSERT_TRUE(t.converged) << t.message;
  AircraftState s = m->make_state();
  m->initialize(s, t.state);
  const auto alpha = m->find_property("aero/alpha-rad");
  ASSERT_TRUE(alpha.has_value());
  // Power off, wings held level, and the elevator eased back slowly: the aircraft slows until
  // the wing stalls (alpha passes the lift peak at 0.23 rad).
  Controls c = t.state.controls;
  c.throttle = 0.0;
  double stall_fps = -1.0, stall_alt = 0.0;
  for (int i = 0; i < 120 * 120 && stall_fps < 0.0; ++i) {
    c.elevator = std::max(-1.0, t.state.controls.elevator - 0.01 * i * kDt);
    const FlightData now = m->data(s);
    c.aileron = std::clamp(
        t.state.controls.aileron - 2.0 * now.phi_deg * kD2R - 0.5 * now.pqr_rad_s.x, -1.0, 1.0);
    m->set_controls(s, c);
    m->step(s, kDt);
    if (s.props[*alpha] > 0.23) {
      const FlightData d = m->data(s);
      stall_fps = d.vtrue_kts * kKtsToFps;
      stall_alt = d.alt_msl_ft;
    }
  }
  ASSERT_GT(stall_fps, 0.0) << "never stalled";
  const double rho = m->atmosphere().at(stall_alt).density_slug_ft3;
  const double v_stall = std::sqrt(2.0 * m->weight_lbf() / (rho * m->wing_area_ft2() * cl_max));
  EXPECT_NEAR(stall_fps / v_stall, 1.0, 0.10)
      << "stall at " << stall_fps << " ft/s, predicted " << v_stall;
}

TEST(Physics, SitsStillOnItsGear) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  // On the equator h-sl equals the geodetic height; three-point attitude of the tail-dragger.
  InitialState ic;
  ic.lat_deg = 0.0;
  ic.lon_deg = 10.0;
  ic.alt_msl_ft = 1.30;
  ic.theta_rad = 15.8 * kD2R;
  ic.prop_rpm = 0.0;
  AircraftState s = m->make_state();
  m->initialize(s, ic);
  for (int i = 0; i < 5 * 120; ++i) m->step(s, kDt);  // settle on the struts
  const FlightData a = m->data(s);
  for (int i = 0; i < 10 * 120; ++i) m->step(s, kDt);
  const FlightData b = m->data(s);
  const auto wow = m->find_property("gear/wow");
  ASSERT_TRUE(wow.has_value());
  EXPECT_EQ(s.props[*wow], 1.0);
  EXPECT_LT(norm(b.ecef_ft - a.ecef_ft), 0.05);
  EXPECT_LT(norm(b.uvw_fps), 0.01);
  EXPECT_NEAR(b.theta_deg, a.theta_deg, 0.1);
  EXPECT_GT(b.alt_geod_ft, 0.5);  // resting on the wheels, not on the fuselage
}

TEST(Physics, TakesOffFromTheRunway) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  // Resting on its wheels with the propeller spinning (JSBSim's electric model is singular at
  // 0 RPM: its reaction torque is P / max(omega, 0.01)), then 60 % power, wings held level.
  InitialState ic;
  ic.lat_deg = 0.0;
  ic.lon_deg = 10.0;
  ic.alt_msl_ft = 1.19;
  ic.theta_rad = 17.1 * kD2R;
  ic.prop_rpm = 6000.0;
  AircraftState s = m->make_state();
  m->initialize(s, ic);
  const auto wow = m->find_property("gear/wow");
  ASSERT_TRUE(wow.has_value());
  EXPECT_EQ(s.props[*wow], 1.0);
  Controls c;
  c.throttle = 0.6;
  double liftoff_s = -1.0;
  for (int i = 0; i < 15 * 120; ++i) {
    const FlightData d = m->data(s);
    c.aileron = std::clamp(-2.0 * d.phi_deg * kD2R - 0.5 * d.pqr_rad_s.x, -1.0, 1.0);
    m->set_controls(s, c);
    m->step(s, kDt);
    if (liftoff_s < 0.0 && s.props[*wow] == 0.0 && m->data(s).alt_geod_ft > 5.0)
      liftoff_s = s.eom.time_s;
    ASSERT_FALSE(s.failed);
  }
  EXPECT_GT(liftoff_s, 0.5);  // it rolled first
  EXPECT_LT(liftoff_s, 10.0);
  const FlightData end = m->data(s);
  EXPECT_GT(end.alt_geod_ft, 20.0);  // and climbing away
  EXPECT_LT(std::fabs(end.phi_deg), 20.0);
}

// n Rascals trimmed at 45 kt and 14,000 ft (empty if the model or the trim fails).
std::vector<AircraftState> trimmed_fleet(std::size_t n, InitialState* trimmed = nullptr) {
  auto m = rascal();
  if (!m) return {};
  const TrimResult t = trim(*m, request(45.0, 14000.0));
  if (!t.converged) return {};
  if (trimmed != nullptr) *trimmed = t.state;
  std::vector<AircraftState> fleet(n, m->make_state());
  for (auto& s : fleet) m->initialize(s, t.state);
  return fleet;
}

TEST(Physics, NonFiniteStateFailsOnlyThatAircraft) {
  auto m = rascal();
  std::vector<AircraftState> fleet = trimmed_fleet(3);
  ASSERT_EQ(fleet.size(), 3U);
  fleet[1].eom.vel_eci_fps.x = std::nan("");
  for (int i = 0; i < 10; ++i) m->step_all(fleet, kDt);
  EXPECT_FALSE(fleet[0].failed);
  EXPECT_TRUE(fleet[1].failed);
  EXPECT_EQ(fleet[1].failure, Failure::kNonFinite);
  EXPECT_FALSE(fleet[2].failed);
  EXPECT_NEAR(fleet[2].eom.time_s, 10 * kDt, 1e-12);
}

// Ground contact for any attitude, and the envelope. With constant controls the Rascal used to
// sink below the ground wherever no contact point was below it (inverted, nose down) and then
// diverge to absurd values that were written out. Now a CG that reaches the terrain, or a
// contact point striking it faster than 30 mph, is a crash (JSBSim's FGLGear::CrashDetect
// freezes the simulation there): the aircraft is failed in that step and keeps that state.

// Flies with constant controls until the aircraft fails or `seconds` pass. Every state before
// the failure has its CG above the terrain; the failed state is at most one step's fall below
// it, and nothing in it is absurd.
Failure fly_into_the_ground(const AircraftModel& m, AircraftState& s, const Controls& c,
                            double seconds) {
  m.set_controls(s, c);
  for (int i = 0; i < static_cast<int>(seconds / kDt) && !s.failed; ++i) {
    m.step(s, kDt);
    const FlightData d = m.data(s);
    const double sink_fps = std::max(0.0, d.vned_fps.z);
    if (!s.failed) {
      EXPECT_GE(d.alt_geod_ft, -kCrashDepth_ft) << "below the terrain at t = " << d.time_s;
    } else {
      EXPECT_GE(d.alt_geod_ft, -kCrashDepth_ft - 1.5 * sink_fps * kDt) << describe(s.failure);
    }
    EXPECT_TRUE(std::isfinite(d.alt_geod_ft) && std::isfinite(d.lat_deg) &&
                std::isfinite(d.phi_deg) && std::isfinite(d.theta_deg));
    EXPECT_LT(norm(d.uvw_fps), 500.0) << "at t = " << d.time_s;
    EXPECT_LT(norm(d.pqr_rad_s), 50.0) << "at t = " << d.time_s;
  }
  return s.failure;
}

// On the equator h-sl is the geodetic height above the terrain.
InitialState on_the_equator(double alt_ft) {
  InitialState ic;
  ic.lat_deg = 0.0;
  ic.lon_deg = 10.0;
  ic.alt_msl_ft = alt_ft;
  return ic;
}

TEST(Ground, AnInvertedAircraftCrashesOnTheGroundNotThroughIt) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  InitialState ic = on_the_equator(20.0);
  ic.phi_rad = std::numbers::pi;  // wheels up: no contact point faces the ground
  AircraftState s = m->make_state();
  m->initialize(s, ic);
  EXPECT_EQ(fly_into_the_ground(*m, s, {}, 10.0), Failure::kBelowTerrain);
  EXPECT_LT(s.eom.time_s, 2.0);  // a 20 ft fall
}

TEST(Ground, FullDownElevatorDivesIntoTheGroundAndCrashes) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  TrimRequest r = request(45.0, 300.0);
  r.lat_deg = 0.0;
  r.lon_deg = 10.0;
  const TrimResult t = trim(*m, r);
  ASSERT_TRUE(t.converged) << t.message;
  AircraftState s = m->make_state();
  m->initialize(s, t.state);
  Controls c = t.state.controls;
  c.elevator = 1.0;  // full nose down
  const Failure f = fly_into_the_ground(*m, s, c, 60.0);
  EXPECT_TRUE(f == Failure::kBelowTerrain || f == Failure::kHardImpact) << describe(f);
}

TEST(Ground, ConstantControlsFromTheRunwayEndInACrashNotADivergence) {
  // The case: 60 % power from the runway with the controls held: the torque rolls the
  // aircraft over and it went through the ground (to -288 ft, then non-finite at 11 s).
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  InitialState ic = on_the_equator(1.19);
  ic.theta_rad = 17.1 * kD2R;
  ic.prop_rpm = 6000.0;
  ic.controls.throttle = 0.6;
  AircraftState s = m->make_state();
  m->initialize(s, ic);
  EXPECT_EQ(fly_into_the_ground(*m, s, ic.controls, 15.0), Failure::kBelowTerrain);
  std::string error;
  std::vector<ControlRow> rows(1800);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].frame = static_cast<long>(i) + 1;
    rows[i].controls = ic.controls;
  }
  long last = -1;
  EXPECT_FALSE(fly(
      *m, ic, rows, kDt,
      [&](long frame, const AircraftState& st, const Controls&) {
        last = frame;
        EXPECT_FALSE(st.failed);  // the failed frame is not written
      },
      error));
  EXPECT_NE(error.find("crashed: the CG went below the terrain"), std::string::npos) << error;
  EXPECT_NE(error.find("at frame " + std::to_string(last + 1)), std::string::npos) << error;
}

TEST(Ground, AHardLandingOnTheGearIsACrash) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  InitialState ic = on_the_equator(5.0);
  ic.uvw_fps = {0.0, 0.0, 60.0};  // level, falling at 60 ft/s (41 mph)
  AircraftState s = m->make_state();
  m->initialize(s, ic);
  EXPECT_EQ(fly_into_the_ground(*m, s, {}, 2.0), Failure::kHardImpact);
  EXPECT_GT(m->data(s).alt_geod_ft, 0.5);  // on its wheels, the CG still above the ground
}

TEST(Envelope, AStateBeyondItFailsInThatStep) {
  auto m = rascal();
  InitialState high;
  std::vector<AircraftState> fleet = trimmed_fleet(4, &high);
  ASSERT_EQ(fleet.size(), 4U);
  const Mat3 tb2i = fleet[0].eom.q_eci_to_body.to_matrix().transposed();
  fleet[1].eom.vel_eci_fps += tb2i * Vec3{40000.0, 0.0, 0.0};
  fleet[2].eom.pqr_eci_rad_s.x += 200.0;
  high.alt_msl_ft = 350000.0;
  m->initialize(fleet[3], high);
  m->step_all(fleet, kDt);
  EXPECT_FALSE(fleet[0].failed);
  EXPECT_EQ(fleet[1].failure, Failure::kTooFast);
  EXPECT_EQ(fleet[2].failure, Failure::kTumbling);
  EXPECT_EQ(fleet[3].failure, Failure::kTooHigh);
  for (const auto& s : fleet) EXPECT_EQ(s.failed, s.failure != Failure::kNone);
  m->step_all(fleet, kDt);  // failed aircraft are no longer stepped
  EXPECT_NEAR(fleet[0].eom.time_s, 2 * kDt, 1e-12);
  EXPECT_NEAR(fleet[1].eom.time_s, kDt, 1e-12);
  EXPECT_EQ(describe(Failure::kTooFast), "left the envelope: faster than 30,000 ft/s");
}

TEST(Flight, ControlsCsvErrorsNameTheLine) {
  std::string error;
  EXPECT_FALSE(parse_controls_csv("frame,elevator_cmd\n1,0.1\n3,0.2\n", kDt, {}, error));
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  EXPECT_FALSE(parse_controls_csv("frame,elevator_cmd\n1,abc\n", kDt, {}, error));
  EXPECT_NE(error.find("column 2"), std::string::npos) << error;
  auto rows = parse_controls_csv("time_s,throttle_cmd\n0.0083333333,1\n0.0166666667,0.5\n", kDt,
                                 {0.1, 0.2, 0.3, 0.4}, error);
  ASSERT_TRUE(rows.has_value()) << error;
  EXPECT_EQ((*rows)[1].frame, 2);
  EXPECT_DOUBLE_EQ((*rows)[1].controls.throttle, 0.5);
  EXPECT_DOUBLE_EQ((*rows)[1].controls.elevator, 0.2);  // missing column keeps the initial value
}

TEST(Flight, InitJsonErrors) {
  std::string error;
  EXPECT_FALSE(parse_init_json("{\"lat_deg\": 1}", error));
  EXPECT_NE(error.find("missing"), std::string::npos);
  EXPECT_FALSE(parse_init_json("{\"trim\": {\"vtrue_kts\": 45, \"altitude\": 3}}", error));
  EXPECT_NE(error.find("altitude"), std::string::npos);
  auto t = parse_init_json("{\"trim\": {\"vtrue_kts\": 45, \"alt_msl_ft\": 14000}}", error);
  ASSERT_TRUE(t.has_value()) << error;
  EXPECT_TRUE(t->is_trim);
  // What `aerie trim` prints reads back as the same state.
  InitialState s;
  s.lat_deg = 12.5;
  s.theta_rad = 0.1;
  s.controls.throttle = 0.3;
  auto back = parse_init_json(init_json(s), error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_DOUBLE_EQ(back->state.lat_deg, 12.5);
  EXPECT_DOUBLE_EQ(back->state.theta_rad, 0.1);
  EXPECT_DOUBLE_EQ(back->state.controls.throttle, 0.3);
}

// INIT.json is read by nlohmann_json; every refusal says where, as line:column.
TEST(Flight, InitJsonErrorsNameLineAndColumn) {
  const std::pair<const char*, const char*> cases[] = {
      {"{\"lat_deg\": 1,", "1:15: syntax error while parsing object key"},
      {"{\n  \"lat_deg\": x}", "2:14: syntax error while parsing value - invalid literal"},
      {"", "1:1: syntax error while parsing value - unexpected end of input"},
      {"  [1]", "1:3: INIT.json holds one JSON object"},
      {"{\"lat_deg\": 1e999}", "1:13: number overflow parsing '1e999'"},
      {"{\"lat_deg\": nan}", "1:14: syntax error while parsing value - invalid literal"},
      {"{\"lat_deg\": 1,\n \"lat_deg\": 2}", "2:2: duplicate key \"lat_deg\""},
      {"{\"lat_deg\": \"a\"}", "1:2: \"lat_deg\" must be a finite number"},
      {"{\"lat_deg\": 1, \"speed\": 2}", "1:16: unknown key \"speed\""},
      {"{\"lat_deg\": 1}", "1:1: missing \"lon_deg\""},
      {"{\"trim\": 5}", "1:2: \"trim\" must be an object"},
      {"{\"trim\": {\"vtrue_kts\": true}}", "1:11: \"trim.vtrue_kts\" must be a finite number"},
      {"{\"trim\": {\"vtrue_kts\": 45}}", "1:10: \"trim\" needs vtrue_kts and alt_msl_ft"},
      {"{\"trim\": {\"vtrue_kts\": 45, \"alt_msl_ft\": 9}, \"u_fps\": 1}",
       "1:46: unknown key \"u_fps\" (a trim request holds only \"trim\")"}};
  for (const auto& [text, message] : cases) {
    std::string error;
    EXPECT_FALSE(parse_init_json(text, error).has_value()) << text;
    EXPECT_EQ(error.rfind(message, 0), 0U) << text << "\n  gave: " << error;
  }
  // What a message quotes of the input is capped.
  std::string error;
  EXPECT_FALSE(parse_init_json("{\"a\": \"" + std::string(100000, 'x') + "\\q\"}", error));
  EXPECT_LT(error.size(), 200U) << error.size();
  // A state file's latitude is checked where it is.
  InitialState s;
  s.lat_deg = 95.0;
  EXPECT_FALSE(parse_init_json(init_json(s), error));
  EXPECT_EQ(error, "2:3: lat_deg must be within [-90, 90]");
}

}  // namespace
}  // namespace aerie::fdm
