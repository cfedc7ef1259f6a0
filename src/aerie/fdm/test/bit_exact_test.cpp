// Bit-exact pins of the flight model: a hash of every bit of the state after many steps, in
// flights that together exercise trim, the four reference replays, step_all over a fleet with
// wind and moving controls, the ground (a takeoff roll with brakes, a hard landing), and a probe
// aircraft that adds every FCS component family and most function operations to the Rascal.
// The expected hashes were computed with the code of main before the flight model was optimised
// for speed (issue 10): a change that moves any floating-point result by one bit fails here.
// They hold for this platform's compiler and libm (x86-64, glibc); the failure message prints
// the new hash. Three hashes that include every named property changed once, on purpose
// (session 9): position/lat-gc-rad, position/long-gc-rad, aero/h_b-cg-ft and aero/h_b-mac-ft
// read 0 before and are now computed; with the four read as 0 the old hashes still held, so
// nothing else moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "aerie/fdm/aircraft.hpp"
#include "aerie/fdm/flight.hpp"
#include "aerie/fdm/trim.hpp"
#include "rascal_model.hpp"
#include "reference_flight.hpp"

namespace aerie::fdm {
namespace {

constexpr double kDt = 1.0 / 120.0;

// FNV-1a over the bit patterns of doubles and the bytes of names.
class StateHash {
 public:
  void add(double v) { add_u64(std::bit_cast<std::uint64_t>(v)); }
  void add(const Vec3& v) {
    add(v.x);
    add(v.y);
    add(v.z);
  }
  void add(const Quat& q) {
    add(q.w);
    add(q.x);
    add(q.y);
    add(q.z);
  }
  void add(std::string_view s) {
    for (const char c : s) byte(static_cast<std::uint8_t>(c));
    byte(0);
  }
  void add_u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) byte(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  // The whole state of an aircraft: the integrated state with its derivatives and history, and
  // every named property by name (so that the slot numbering may change, not the values).
  void add(const AircraftModel& m, const AircraftState& s) {
    const EomState& e = s.eom;
    add(e.pos_eci_ft);
    add(e.vel_eci_fps);
    add(e.q_eci_to_body);
    add(e.pqr_eci_rad_s);
    add(e.epa_rad);
    add(e.time_s);
    add(e.qdot);
    add(e.pqri_dot);
    add(e.uvwi_dot);
    add(e.uvw_dot);
    add(e.pqr_dot);
    add(e.vel_hist[0]);
    add(e.vel_hist[1]);
    add(e.acc_hist);
    add(s.lift_lbf);
    add_u64(s.failed ? 1 : 0);
    add_u64(static_cast<std::uint64_t>(s.failure));
    const PropertyCatalog& c = m.catalog();
    std::vector<PropertyId> named;
    for (PropertyId id = 0; id < c.size(); ++id) {
      if (!c.is_hidden(id)) named.push_back(id);
    }
    std::sort(named.begin(), named.end(),
              [&c](PropertyId a, PropertyId b) { return c.name(a) < c.name(b); });
    for (const PropertyId id : named) {
      add(c.name(id));
      add(m.property(s, id));
    }
  }
  void add(const InitialState& s) {
    add(s.lat_deg);
    add(s.lon_deg);
    add(s.alt_msl_ft);
    add(s.phi_rad);
    add(s.theta_rad);
    add(s.psi_rad);
    add(s.uvw_fps);
    add(s.pqr_rad_s);
    add(s.prop_rpm);
    add(s.controls.aileron);
    add(s.controls.elevator);
    add(s.controls.rudder);
    add(s.controls.throttle);
  }
  [[nodiscard]] std::uint64_t value() const { return h_; }

 private:
  void byte(std::uint8_t b) {
    h_ ^= b;
    h_ *= 0x100000001b3ULL;
  }
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::string hex(std::uint64_t v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, v);
  return buf;
}

#define EXPECT_HASH(hash, expected) \
  EXPECT_EQ((hash).value(), (expected)) << "the new hash is " << hex((hash).value())

using testing::rascal;
using testing::request;

// The Rascal with a system before its flight control that uses every FCS component family (its
// PID and actuator drive the pitch and yaw trim inputs of the Rascal's own channel) and an
// aerodynamic pre-function and roll coefficient with most function operations and 2-D and 3-D
// tables.
constexpr const char* kProbeSystem = R"(
  <system name="probe">
    <property value="0.5">probe/k</property>
    <channel name="filters">
      <lag_filter name="Probe Q Lag"><input>velocities/q-aero-rad_sec</input><c1>8</c1>
      </lag_filter>
      <washout_filter name="Probe R Washout"><input>velocities/r-aero-rad_sec</input><c1>1</c1>
      </washout_filter>
      <lead_lag_filter name="Probe Lead Lag"><input>aero/beta-rad</input>
        <c1>1</c1><c2>2</c2><c3>3</c3><c4>4</c4></lead_lag_filter>
      <second_order_filter name="Probe Second Order"><input>aero/alpha-rad</input>
        <c1>0</c1><c2>0</c2><c3>100</c3><c4>1</c4><c5>14</c5><c6>100</c6>
      </second_order_filter>
      <pid name="Probe Pitch Pid"><input>fcs/probe-q-lag</input>
        <kp>0.2</kp><ki type="trap">0.05</ki><kd>0.002</kd>
        <clipto><min>-0.2</min><max>0.2</max></clipto>
        <output>fcs/pitch-trim-cmd-norm</output></pid>
      <integrator name="Probe Integrator"><input>aero/beta-rad</input><c1>2</c1>
        <clipto><min>-1</min><max>1</max></clipto></integrator>
      <deadband name="Probe Deadband"><input>fcs/aileron-cmd-norm</input><width>0.1</width>
        <gain>2</gain></deadband>
      <summer name="Probe Summer"><input>fcs/probe-deadband</input><input>-probe/k</input>
        <bias>0.25</bias><clipto><min>-3.14159</min><max>3.14159</max></clipto></summer>
      <pure_gain name="Probe Gain"><input>fcs/probe-summer</input><gain>probe/k</gain>
      </pure_gain>
      <scheduled_gain name="Probe Scheduled"><input>fcs/rudder-cmd-norm</input><gain>0.5</gain>
        <table><independentVar>aero/qbar-psf</independentVar>
          <tableData>0 1
                     10 3</tableData></table></scheduled_gain>
      <switch name="Probe Switch">
        <default value="-1"/>
        <test logic="AND" value="fcs/probe-gain">
          aero/alpha-rad ge 0.0
          velocities/q-aero-rad_sec LT 0.05
        </test>
        <test logic="OR" value="-probe/k">
          fcs/aileron-cmd-norm == 5
          <test logic="AND">
            aero/qbar-psf > 1
            aero/beta-rad != 0
          </test>
        </test>
      </switch>
      <kinematic name="Probe Flaps"><input>fcs/probe-k-norm</input>
        <traverse>
          <setting><position>0</position><time>0</time></setting>
          <setting><position>10</position><time>2</time></setting>
          <setting><position>20</position><time>1</time></setting>
        </traverse></kinematic>
      <actuator name="Probe Yaw Actuator"><input>fcs/probe-r-washout</input><lag>10</lag>
        <rate_limit sense="incr">2</rate_limit><rate_limit sense="decr">probe/k</rate_limit>
        <hysteresis_width>0.001</hysteresis_width><deadband_width>0.0005</deadband_width>
        <bias>0.001</bias><clipto><min>-0.5</min><max>0.5</max></clipto>
        <output>fcs/yaw-trim-cmd-norm</output></actuator>
      <fcs_function name="Probe Function"><input>fcs/probe-lead-lag</input>
        <function name="fcs/probe-function-raw">
          <sum>
            <product><p>aero/alpha-rad</p><v>3</v></product>
            <quotient><p>velocities/vt-fps</p><p>atmosphere/a-fps</p></quotient>
            <pow><p>aero/alpha-rad</p><v>2</v></pow>
            <sqrt><abs><p>aero/beta-rad</p></abs></sqrt>
            <atan2><p>velocities/v-aero-fps</p><p>velocities/u-aero-fps</p></atan2>
            <min><p>aero/alpha-rad</p><v>0.1</v><p>aero/beta-rad</p></min>
            <max><p>aero/alpha-rad</p><v>-0.1</v></max>
            <avg><p>aero/alpha-rad</p><p>aero/beta-rad</p><v>0.5</v></avg>
            <ifthen><gt><p>aero/alpha-rad</p><v>0.01</v></gt><v>1</v><cos><p>aero/alpha-rad</p></cos></ifthen>
            <switch><p>probe/k</p><v>0.1</v><v>0.2</v><v>0.3</v></switch>
            <interpolate1d><p>aero/alpha-rad</p><v>-0.1</v><v>1</v><v>0</v><v>2</v><v>0.2</v><v>5</v></interpolate1d>
            <and><lt><p>aero/beta-rad</p><v>1</v></lt><not><eq><p>probe/k</p><v>0</v></eq></not></and>
            <or><le><p>aero/alpha-rad</p><v>-1</v></le><ge><p>aero/qbar-psf</p><v>1</v></ge><nq><p>probe/k</p><v>0.5</v></nq></or>
            <fmod><p>velocities/vt-fps</p><v>7</v></fmod>
            <mod><p>velocities/vt-fps</p><v>7</v></mod>
            <exp><p>aero/alpha-rad</p></exp>
            <ln><p>velocities/vt-fps</p></ln>
            <log10><p>velocities/vt-fps</p></log10>
            <log2><p>velocities/vt-fps</p></log2>
            <sign><p>aero/beta-rad</p></sign>
            <floor><p>velocities/vt-fps</p></floor>
            <ceil><p>velocities/vt-fps</p></ceil>
            <fraction><p>velocities/vt-fps</p></fraction>
            <integer><p>velocities/vt-fps</p></integer>
            <toradians><p>aero/alpha-deg</p></toradians>
            <todegrees><p>aero/alpha-rad</p></todegrees>
            <tan><p>aero/alpha-rad</p></tan>
            <asin><p>aero/alpha-rad</p></asin>
            <acos><p>aero/alpha-rad</p></acos>
            <atan><p>aero/alpha-rad</p></atan>
            <difference><p>aero/alpha-rad</p><p>-aero/beta-rad</p><v>0.1</v></difference>
          </sum>
        </function>
        <clipto><min>-10</min><max>10</max></clipto></fcs_function>
    </channel>
    <channel name="slow" execrate="2">
      <integrator name="Probe Slow"><input>fcs/probe-function</input><c1>0.1</c1></integrator>
      <pure_gain name="Probe K Norm"><input>probe/k</input><gain>1</gain></pure_gain>
    </channel>
    <channel name="gated" execute="fcs/probe-slow">
      <pure_gain name="Probe Gated"><input>fcs/probe-slow</input><gain>2</gain></pure_gain>
    </channel>
  </system>
)";

constexpr const char* kProbeAero = R"(
    <function name="aero/probe-pre">
      <product><p>aero/alpha-rad</p><p>velocities/mach</p><v>2</v></product>
    </function>
    <axis name="ROLL">
      <function name="aero/coefficient/probe-roll">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <value>0.0001</value>
          <sum>
            <sin><p>aero/alpha-rad</p></sin>
            <p>aero/probe-pre</p>
            <table>
              <independentVar lookup="row">aero/alpha-rad</independentVar>
              <independentVar lookup="column">velocities/mach</independentVar>
              <tableData>
                        0.0   0.2
                 -0.2  -0.1   0.1
                  0.0   0.0   0.2
                  0.3   0.1   0.4
              </tableData>
            </table>
            <table>
              <independentVar lookup="row">aero/beta-rad</independentVar>
              <independentVar lookup="column">aero/alpha-rad</independentVar>
              <independentVar lookup="table">fcs/elevator-pos-norm</independentVar>
              <tableData breakPoint="-1">
                       -0.1   0.1
                 -0.1   0.1   0.2
                  0.1   0.3   0.4
              </tableData>
              <tableData breakPoint="1">
                       -0.1   0.1
                 -0.1   0.5   0.6
                  0.1   0.7   0.8
              </tableData>
            </table>
          </sum>
        </product>
      </function>
    </axis>
)";

std::shared_ptr<const AircraftModel> probe() {
  static std::shared_ptr<const AircraftModel> m = []() -> std::shared_ptr<const AircraftModel> {
    std::string xml = testing::rascal_xml();
    const auto fc = xml.find("<flight_control");
    const auto aero = xml.find("<aerodynamics>");
    if (fc == std::string::npos || aero == std::string::npos) return nullptr;
    // Aerodynamics first (it comes after the flight control in the file).
    xml.insert(aero + std::string_view("<aerodynamics>").size(), kProbeAero);
    xml.insert(fc, kProbeSystem);
    LoadReport report;
    auto model = AircraftModel::load_string(xml, testing::rascal_dir(), report);
    EXPECT_FALSE(report.has_errors()) << report.format();
    return model;
  }();
  return m;
}

// Controls of aircraft i at step n: slow sinusoids around the trim, a different mix for each.
Controls moving_controls(const Controls& trim, std::size_t i, long n) {
  const double t = static_cast<double>(n) * kDt;
  const double f = 0.3 + 0.07 * static_cast<double>(i);
  Controls c = trim;
  c.aileron += 0.2 * std::sin(f * t);
  c.elevator += 0.05 * std::sin(1.3 * f * t + 0.5);
  c.rudder += 0.1 * std::sin(0.7 * f * t + 1.0);
  c.throttle = std::clamp(trim.throttle + 0.3 * std::sin(0.4 * f * t), 0.0, 1.0);
  return c;
}

// A fleet trimmed at 45 kt and 14,000 ft, stepped together for `seconds` with moving controls
// (and wind on every third aircraft): the hash of every aircraft each second.
std::uint64_t fleet_hash(const AircraftModel& m, std::size_t n, double seconds) {
  const TrimResult t = trim(m, request(45.0, 14000.0));
  EXPECT_TRUE(t.converged) << t.message;
  StateHash h;
  h.add(t.state);
  std::vector<AircraftState> fleet(n, m.make_state());
  const auto wind_north = m.find_property("atmosphere/wind-north-fps");
  const auto wind_down = m.find_property("atmosphere/wind-down-fps");
  EXPECT_TRUE(wind_north && wind_down);
  for (std::size_t i = 0; i < n; ++i) {
    InitialState ic = t.state;
    ic.lon_deg += 0.001 * static_cast<double>(i);
    m.initialize(fleet[i], ic);
    if (i % 3 == 1 && wind_north && wind_down) {
      fleet[i].props[*wind_north] = 12.0;
      fleet[i].props[*wind_down] = -1.5;
    }
  }
  const long steps = std::lround(seconds / kDt);
  for (long k = 1; k <= steps; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      m.set_controls(fleet[i], moving_controls(t.state.controls, i, k));
    }
    m.step_all(fleet, kDt);
    if (k % 120 == 0) {
      for (const AircraftState& s : fleet) h.add(m, s);
    }
  }
  for (const AircraftState& s : fleet) EXPECT_FALSE(s.failed) << describe(s.failure);
  return h.value();
}

TEST(BitExact, TrimsAsBefore) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  StateHash h;
  for (const TrimRequest& r : {request(45.0, 14000.0), request(35.0, 3000.0), request(60.0, 8000.0),
                               request(45.0, 14000.0, 8.0)}) {
    const TrimResult t = trim(*m, r);
    ASSERT_TRUE(t.converged) << t.message;
    h.add(t.state);
    h.add(t.uvw_dot);
    h.add(t.pqr_dot);
    h.add(t.excess_power);
    h.add_u64(static_cast<std::uint64_t>(t.iterations));
  }
  EXPECT_HASH(h, 0x207b741b6714f089ULL);
}

TEST(BitExact, ReferenceReplaysAsBefore) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  struct Flight {
    const char* flight;
    const char* controls;
    double window_s;
    std::uint64_t expected;
  };
  const Flight flights[] = {{"a_cruise", "a_controls", 60.0, 0xddb9c6d0c0ed5f5eULL},
                            {"b_elevator_step", "b_controls", 30.0, 0x1e3e78876a3e4fbcULL},
                            {"c_aileron_doublet", "c_controls", 60.0, 0x32cfa8191fcf6d19ULL},
                            {"e_full_throttle", "e_controls", 60.0, 0x77b30d27d1736acbULL}};
  for (const Flight& f : flights) {
    const testing::Table ref = testing::read_csv(testing::data_dir() + f.flight + ".csv");
    ASSERT_FALSE(ref.rows.empty()) << f.flight;
    const InitialState init = testing::initial_state_from_row0(ref);
    std::string error;
    auto rows =
        read_controls_csv(testing::data_dir() + f.controls + ".csv", kDt, init.controls, error);
    ASSERT_TRUE(rows) << error;
    rows->resize(static_cast<std::size_t>(std::lround(f.window_s / kDt)));
    StateHash h;
    long frames = 0;
    ASSERT_TRUE(fly(
        *m, init, *rows, kDt,
        [&](long frame, const AircraftState& s, const Controls& c) {
          for (const double v : output_row(*m, s, frame, c)) h.add(v);
          ++frames;
        },
        error))
        << error;
    EXPECT_EQ(frames, std::lround(f.window_s / kDt) + 1);
    EXPECT_HASH(h, f.expected) << " (" << f.flight << ")";
  }
}

TEST(BitExact, FleetSteppedTogetherAsBefore) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  const std::uint64_t h = fleet_hash(*m, 7, 40.0);
  EXPECT_EQ(h, 0xf89f2ca6ffe02ed9ULL) << "the new hash is " << hex(h);
}

TEST(BitExact, ProbeAircraftWithEveryFcsFamilyAsBefore) {
  auto m = probe();
  ASSERT_NE(m, nullptr);
  const std::uint64_t h = fleet_hash(*m, 4, 30.0);
  EXPECT_EQ(h, 0xdcf269787e40c483ULL) << "the new hash is " << hex(h);
  // The probe's components are really there and moving: each output is non-zero after 2 s.
  const TrimResult t = trim(*m, request(45.0, 14000.0));
  AircraftState s = m->make_state();
  m->initialize(s, t.state);
  for (long k = 1; k <= 240; ++k) {
    m->set_controls(s, moving_controls(t.state.controls, 1, k));
    m->step(s, kDt);
  }
  for (const char* name :
       {"fcs/probe-q-lag", "fcs/probe-r-washout", "fcs/probe-lead-lag", "fcs/probe-second-order",
        "fcs/pitch-trim-cmd-norm", "fcs/probe-integrator", "fcs/probe-summer", "fcs/probe-gain",
        "fcs/probe-scheduled", "fcs/probe-switch", "fcs/probe-flaps", "fcs/yaw-trim-cmd-norm",
        "fcs/probe-function", "fcs/probe-function-raw", "fcs/probe-slow", "fcs/probe-gated",
        "aero/probe-pre", "aero/coefficient/probe-roll"}) {
    const auto id = m->find_property(name);
    ASSERT_TRUE(id.has_value()) << name;
    EXPECT_NE(s.props[*id], 0.0) << name;
  }
}

TEST(BitExact, TakeoffRollWithBrakesAndAHardLandingAsBefore) {
  auto m = rascal();
  ASSERT_NE(m, nullptr);
  const auto left_brake = m->find_property("fcs/left-brake-cmd-norm");
  ASSERT_TRUE(left_brake.has_value());
  // Two aircraft on the runway (one braking its left wheel for 3 s), the propeller spinning,
  // 60 % power, wings held level; then a hard landing.
  InitialState ic;
  ic.lat_deg = 0.0;
  ic.lon_deg = 10.0;
  ic.alt_msl_ft = 1.19;
  ic.theta_rad = 17.1 * units::kDegToRad;
  ic.prop_rpm = 6000.0;
  std::vector<AircraftState> fleet(2, m->make_state());
  for (AircraftState& s : fleet) m->initialize(s, ic);
  StateHash h;
  for (long k = 1; k <= 12 * 120; ++k) {
    for (std::size_t i = 0; i < fleet.size(); ++i) {
      const FlightData d = m->data(fleet[i]);
      Controls c;
      c.throttle = 0.6;
      c.aileron = std::clamp(-2.0 * d.phi_deg * units::kDegToRad - 0.5 * d.pqr_rad_s.x, -1.0, 1.0);
      m->set_controls(fleet[i], c);
      fleet[i].props[*left_brake] = (i == 1 && k < 3 * 120) ? 1.0 : 0.0;
    }
    m->step_all(fleet, kDt);
    if (k % 60 == 0) {
      for (const AircraftState& s : fleet) h.add(*m, s);
    }
  }
  for (const AircraftState& s : fleet) EXPECT_FALSE(s.failed) << describe(s.failure);
  // A hard landing: level, 5 ft up, sinking at 60 ft/s.
  ic.alt_msl_ft = 5.0;
  ic.theta_rad = 0.0;
  ic.uvw_fps = {20.0, 0.0, 60.0};
  AircraftState s = m->make_state();
  m->initialize(s, ic);
  long k = 0;
  for (; k < 2 * 120 && !s.failed; ++k) m->step(s, kDt);
  EXPECT_EQ(s.failure, Failure::kHardImpact);
  h.add(*m, s);
  h.add_u64(static_cast<std::uint64_t>(k));
  EXPECT_HASH(h, 0x899373eb876d990aULL);
}

}  // namespace
}  // namespace aerie::fdm
