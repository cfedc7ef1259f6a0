#include "aerie/fdm/fcs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <unistd.h>

#include "test_data.hpp"

namespace aerie::fdm {
namespace {

// One loaded FCS and its property array.
struct Rig {
  LoadReport report;
  PropertyCatalog catalog;
  XmlDocument doc;
  FlightControlSystem fcs;
  std::vector<double> props;

  explicit Rig(const std::string& xml, const std::filesystem::path& dir = ".") {
    doc = XmlDocument::load_string(xml, "fcs.xml", report);
    std::vector<pugi::xml_node> elements;
    for (pugi::xml_node n = doc.root(); n; n = n.next_sibling()) elements.push_back(n);
    if (std::string_view(doc.root().name()) == "fdm_config") {
      elements.clear();
      for (pugi::xml_node n : doc.root().children()) {
        const std::string_view name = n.name();
        if (name == "system" || name == "autopilot" || name == "flight_control") {
          elements.push_back(n);
        }
      }
    }
    fcs = FlightControlSystem::load(elements, doc, dir, catalog, report);
    props = catalog.initial_values();
    fcs.initialize(props.data());
  }
  // A name first seen after loading gets a new slot: grow the array with it.
  double& p(const char* name) {
    const PropertyId id = catalog.intern(name);
    if (id >= props.size()) props.resize(id + 1, 0.0);
    return props[id];
  }
  void run(double dt, int times = 1) {
    for (int i = 0; i < times; ++i) fcs.run(props.data(), dt);
  }
};

std::string channel(const std::string& components) {
  return "<flight_control name=\"t\"><channel name=\"c\">\n" + components +
         "\n</channel></flight_control>";
}

TEST(FcsSummer, SumsSignedInputsBiasAndClips) {
  Rig r(channel(R"(<summer name="Pitch Trim Sum">
      <input>fcs/a</input><input>-fcs/b</input><bias>0.5</bias>
      <clipto><min>-1</min><max>fcs/limit</max></clipto>
      <output>fcs/sum-out</output></summer>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  ASSERT_EQ(r.fcs.component_count(), 1U);
  EXPECT_EQ(r.catalog.name(r.fcs.component(0).output), "fcs/pitch-trim-sum");
  r.p("fcs/limit") = 1.0;
  r.p("fcs/a") = 0.3;
  r.p("fcs/b") = 0.1;
  r.run(0.01);
  EXPECT_DOUBLE_EQ(r.p("fcs/pitch-trim-sum"), 0.7);
  EXPECT_DOUBLE_EQ(r.p("fcs/sum-out"), 0.7);
  r.p("fcs/a") = 2.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/pitch-trim-sum"), 1.0);  // clipped by the property max
  r.p("fcs/limit") = 0.25;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/pitch-trim-sum"), 0.25);
  r.p("fcs/a") = -9.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/pitch-trim-sum"), -1.0);
}

TEST(FcsSummer, ConstantInputsAndCyclicClip) {
  Rig r(channel(R"(<summer name="heading"><input>fcs/psi</input><input>0.25</input>
      <clipto type="cyclic"><min>0</min><max>360</max></clipto></summer>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  r.p("fcs/psi") = 359.75 + 10.0;
  r.run(0.01);
  EXPECT_DOUBLE_EQ(r.p("fcs/heading"), 10.0);  // 370 wraps to 10
  r.p("fcs/psi") = -20.25;
  r.run(0.01);
  EXPECT_DOUBLE_EQ(r.p("fcs/heading"), 340.0);
}

TEST(FcsGain, PureScheduledAndAerosurfaceScale) {
  Rig r(channel(R"(
      <pure_gain name="g1"><input>fcs/in</input><gain>fcs/k</gain></pure_gain>
      <scheduled_gain name="g2"><input>fcs/in</input><gain>0.5</gain>
        <table><independentVar>aero/qbar-psf</independentVar>
          <tableData>0 1
                     10 3</tableData></table></scheduled_gain>
      <aerosurface_scale name="g3"><input>fcs/in</input>
        <range><min>-0.35</min><max>0.3</max></range></aerosurface_scale>
      <aerosurface_scale name="g4"><input>fcs/in</input><zero_centered>false</zero_centered>
        <domain><min>-1</min><max>1</max></domain>
        <range><min>0</min><max>10</max></range><gain>2</gain></aerosurface_scale>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  r.p("fcs/k") = 3.0;
  r.p("aero/qbar-psf") = 5.0;  // table value 2
  r.p("fcs/in") = 0.5;
  r.run(0.01);
  EXPECT_DOUBLE_EQ(r.p("fcs/g1"), 1.5);
  EXPECT_DOUBLE_EQ(r.p("fcs/g2"), 0.5 * 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(r.p("fcs/g3"), 0.5 * 0.3);  // positive side: (in / 1) * 0.3
  EXPECT_DOUBLE_EQ(r.p("fcs/g4"), 2 * 7.5);    // 0 + (1.5 / 2) * 10, times the gain
  r.p("fcs/in") = -0.5;
  r.run(0.01);
  EXPECT_DOUBLE_EQ(r.p("fcs/g3"), (-0.5 / -1.0) * -0.35);  // negative side uses the mins
  EXPECT_DOUBLE_EQ(r.p("fcs/g4"), 2 * 2.5);
  r.p("fcs/in") = 0.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/g3"), 0.0);
}

TEST(FcsLagFilter, StepResponseFollowsTustinRecurrence) {
  Rig r(channel(R"(<lag_filter name="lag"><input>fcs/in</input><c1>10</c1></lag_filter>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  const double dt = 0.01;
  const double ca = dt * 10 / (2 + dt * 10);        // 0.1 / 2.1
  const double cb = (2 - dt * 10) / (2 + dt * 10);  // 1.9 / 2.1
  r.p("fcs/in") = 1.0;
  r.run(dt);
  // JSBSim's first pass after a reset outputs the remembered input, 0, and starts there.
  EXPECT_EQ(r.p("fcs/lag"), 0.0);
  r.run(dt);
  EXPECT_DOUBLE_EQ(r.p("fcs/lag"), ca);  // (1 + 0) ca + 0 cb
  // y_n = 2 ca + cb y_{n-1}, whose fixed point is 1: y_n = 1 + (ca - 1) cb^(n-2).
  r.run(dt, 18);
  EXPECT_NEAR(r.p("fcs/lag"), 1.0 + (ca - 1.0) * std::pow(cb, 18), 1e-14);
  // Close to the continuous lag 10/(s+10) after 19 updates; the trapezoid averages the step
  // with the previous input, so the step counts from half a step later.
  EXPECT_NEAR(r.p("fcs/lag"), 1.0 - std::exp(-10 * (0.19 - 0.005)), 1e-3);
}

TEST(FcsWashoutAndLeadLag, FirstStepsByHand) {
  Rig r(channel(R"(
      <washout_filter name="wo"><input>fcs/in</input><c1>1</c1></washout_filter>
      <lead_lag_filter name="ll"><input>fcs/in</input>
        <c1>1</c1><c2>2</c2><c3>3</c3><c4>4</c4></lead_lag_filter>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  const double dt = 0.1;
  r.p("fcs/in") = 1.0;
  r.run(dt);
  EXPECT_EQ(r.p("fcs/wo"), 0.0);
  EXPECT_EQ(r.p("fcs/ll"), 0.0);
  r.run(dt);
  const double wa = 2 / (2 + dt), wb = (2 - dt) / (2 + dt);
  EXPECT_DOUBLE_EQ(r.p("fcs/wo"), wa);
  const double den = 2 * 3 + dt * 4;
  const double la = (2 * 1 + dt * 2) / den, lb = (dt * 2 - 2 * 1) / den,
               lc = (2 * 3 - dt * 4) / den;
  EXPECT_DOUBLE_EQ(r.p("fcs/ll"), la);
  r.run(dt);
  EXPECT_DOUBLE_EQ(r.p("fcs/wo"), wa - wa + wb * wa);
  EXPECT_DOUBLE_EQ(r.p("fcs/ll"), la + lb + lc * la);
}

TEST(FcsSecondOrderFilter, FirstStepsByHand) {
  Rig r(channel(R"(<second_order_filter name="so"><input>fcs/in</input>
      <c1>0</c1><c2>0</c2><c3>100</c3><c4>1</c4><c5>14</c5><c6>100</c6>
      </second_order_filter>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  const double dt = 0.01;
  const double den = 4 * 1 + 2 * 14 * dt + 100 * dt * dt;
  const double ca = (100 * dt * dt) / den, cb = (2 * 100 * dt * dt) / den,
               cc = (100 * dt * dt) / den, cd = (2 * 100 * dt * dt - 8) / den,
               ce = (4 - 2 * 14 * dt + 100 * dt * dt) / den;
  r.p("fcs/in") = 1.0;
  r.run(dt);
  EXPECT_EQ(r.p("fcs/so"), 0.0);
  r.run(dt);
  const double y2 = ca;
  EXPECT_DOUBLE_EQ(r.p("fcs/so"), y2);
  r.run(dt);
  const double y3 = ca + cb - cd * y2;
  EXPECT_DOUBLE_EQ(r.p("fcs/so"), y3);
  r.run(dt);
  EXPECT_DOUBLE_EQ(r.p("fcs/so"), ca + cb + cc - cd * y3 - ce * y2);
  r.run(dt, 2000);
  EXPECT_NEAR(r.p("fcs/so"), 1.0, 1e-9);  // unit DC gain
}

TEST(FcsIntegrator, TrapezoidalByDefault) {
  Rig r(channel(R"(<integrator name="int"><input>fcs/in</input><c1>2</c1>
      <clipto><min>-10</min><max>0.6</max></clipto></integrator>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  r.p("fcs/in") = 1.0;
  r.run(0.1);
  EXPECT_DOUBLE_EQ(r.p("fcs/int"), 2 * 0.1 * 0.5 * (1 + 0));
  r.run(0.1);
  EXPECT_DOUBLE_EQ(r.p("fcs/int"), 0.1 + 2 * 0.1 * 1.0);
  r.run(0.1, 3);
  EXPECT_DOUBLE_EQ(r.p("fcs/int"), 0.6);  // 0.9 clipped; the sum itself is not limited
  r.p("fcs/in") = -1.0;
  r.run(0.1);
  EXPECT_NEAR(r.p("fcs/int"), 0.6, 1e-12);  // 0.9 + 0.2 * 0.5 * (-1 + 1) = 0.9 -> clipped
  r.fcs.initialize(r.props.data());
  r.run(0.1);
  EXPECT_DOUBLE_EQ(r.p("fcs/int"), -0.1);
}

TEST(FcsPid, ProportionalIntegralDerivativeAndTrigger) {
  Rig r(channel(R"(<pid name="pid"><input>fcs/err</input>
      <kp>2</kp><ki type="rect">1</ki><kd>0.5</kd><trigger>fcs/hold</trigger></pid>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  r.p("fcs/err") = 1.0;
  r.run(0.5);
  // D = (1 - 0) / 0.5 = 2; I = 1 * 0.5 * 1 = 0.5; out = 2 * 1 + 0.5 + 0.5 * 2.
  EXPECT_DOUBLE_EQ(r.p("fcs/pid"), 3.5);
  r.p("fcs/err") = 3.0;
  r.run(0.5);
  // D = 4; I = 0.5 + 1.5 = 2; out = 6 + 2 + 2.
  EXPECT_DOUBLE_EQ(r.p("fcs/pid"), 10.0);
  r.p("fcs/hold") = 1.0;  // wind-up guard: no integration
  r.run(0.5);
  EXPECT_DOUBLE_EQ(r.p("fcs/pid"), 6 + 2 + 0);
  r.p("fcs/hold") = -1.0;  // negative trigger resets the integrator
  r.run(0.5);
  EXPECT_DOUBLE_EQ(r.p("fcs/pid"), 6.0);
}

TEST(FcsDeadband, ZeroInsideTheBandScaledOutside) {
  Rig r(channel(R"(<deadband name="db"><input>fcs/in</input><width>1</width><gain>2</gain>
      </deadband>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  const std::pair<double, double> cases[] = {{0.3, 0.0}, {0.5, 0.0}, {1.5, 2.0}, {-2.0, -3.0}};
  for (auto [in, out] : cases) {
    r.p("fcs/in") = in;
    r.run(0.01);
    EXPECT_DOUBLE_EQ(r.p("fcs/db"), out) << "in=" << in;
  }
}

TEST(FcsSwitch, FirstPassingTestElseDefault) {
  Rig r(channel(R"(<switch name="sw">
      <default value="-1"/>
      <test logic="AND" value="10">
        fcs/a ge 1
        fcs/b LT fcs/c
      </test>
      <test logic="OR" value="-fcs/v">
        fcs/a == 5
        <test logic="AND">
          fcs/b > 100
          fcs/c != 0
        </test>
      </test>
      <output>fcs/sw-out</output></switch>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  r.p("fcs/v") = 7.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/sw"), -1.0);  // default
  r.p("fcs/a") = 1.0;
  r.p("fcs/b") = 1.0;
  r.p("fcs/c") = 2.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/sw"), 10.0);  // both AND terms hold
  r.p("fcs/b") = 200.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/sw"), -7.0);  // nested group of the OR test
  r.p("fcs/c") = 0.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/sw"), -1.0);
  r.p("fcs/a") = 5.0;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/sw"), -7.0);
  EXPECT_EQ(r.p("fcs/sw-out"), -7.0);
}

TEST(FcsKinematic, TraverseTimesPerDetent) {
  Rig r(channel(R"(<kinematic name="flaps"><input>fcs/flap-cmd-norm</input>
      <traverse>
        <setting><position>0</position><time>0</time></setting>
        <setting><position>10</position><time>2</time></setting>
        <setting><position>20</position><time>1</time></setting>
      </traverse><output>fcs/flap-pos-deg</output></kinematic>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  r.p("fcs/flap-cmd-norm") = 1.0;  // scaled by the last detent: 20
  r.run(0.75);
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-deg"), 3.75);  // 5 deg/s in the first interval
  r.run(0.75);
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-deg"), 7.5);
  r.run(0.75);
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-deg"), 12.5);  // 0.5 s to 10, then 0.25 s at 10 deg/s
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-rad"), 12.5 * std::numbers::pi / 180);  // FGFCS link
  r.run(0.75);
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-deg"), 20.0);  // 3 s in all
  r.p("fcs/flap-cmd-norm") = 0.25;                  // 5 deg
  r.run(1.0);
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-deg"), 10.0);  // 1 s at 10 deg/s
  r.run(1.0);
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-deg"), 5.0);
  r.p("fcs/flap-cmd-norm") = 1.0;
  r.fcs.run(r.props.data(), 0.01, true);  // trimming: reached at once
  EXPECT_DOUBLE_EQ(r.p("fcs/flap-pos-deg"), 20.0);
}

TEST(FcsActuator, RateLimitLagHysteresisBiasAndFailures) {
  Rig r(channel(R"(
      <actuator name="rl"><input>fcs/in</input><rate_limit>1</rate_limit></actuator>
      <actuator name="lag"><input>fcs/in</input><lag>10</lag></actuator>
      <actuator name="hy"><input>fcs/in</input><hysteresis_width>0.2</hysteresis_width>
        <bias>0.05</bias></actuator>
      <actuator name="both"><input>fcs/in</input><lag>10</lag>
        <rate_limit sense="incr">2</rate_limit><rate_limit sense="decr">fcs/down</rate_limit>
        <clipto><min>-0.5</min><max>0.5</max></clipto></actuator>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  const double dt = 0.1;
  r.p("fcs/down") = 0.5;
  r.run(dt);  // the first pass passes the input (0) through
  EXPECT_EQ(r.p("fcs/rl"), 0.0);
  r.p("fcs/in") = 1.0;
  r.run(dt);
  EXPECT_DOUBLE_EQ(r.p("fcs/rl"), 0.1);  // 1 unit/s
  r.run(dt);
  EXPECT_DOUBLE_EQ(r.p("fcs/rl"), 0.2);
  const double ca = dt * 10 / (2 + dt * 10), cb = (2 - dt * 10) / (2 + dt * 10);
  // Lag: pass 2 = ca (1 + 0) + cb 0; pass 3 = ca (1 + 1) + cb pass 2.
  EXPECT_DOUBLE_EQ(r.p("fcs/lag"), 2 * ca + cb * ca);
  // Lag then rate limit: lag pass 2 = 0.5 > 0.2 allowed -> 0.2; pass 3: lag 0.75 -> 0.4.
  EXPECT_DOUBLE_EQ(r.p("fcs/both"), 0.4);
  r.run(dt);
  EXPECT_DOUBLE_EQ(r.p("fcs/both"), 0.5);  // 0.6 clipped
  EXPECT_EQ(r.p("fcs/both/saturated"), 1.0);
  r.p("fcs/in") = -1.0;
  r.run(dt);
  // Decreasing limit 0.5/s from the unclipped 0.6.
  EXPECT_DOUBLE_EQ(r.p("fcs/both"), 0.5);
  EXPECT_NEAR(r.p("fcs/rl"), 0.2, 1e-12);  // 0.3 - 0.1
  // Hysteresis then bias: first pass passes 0 through (+ bias).
  Rig h(channel(R"(<actuator name="hy"><input>fcs/in</input>
      <hysteresis_width>0.2</hysteresis_width><bias>0.05</bias></actuator>)"));
  const std::pair<double, double> cases[] = {
      {0.0, 0.05}, {0.05, 0.05}, {0.3, 0.25}, {0.25, 0.25}, {0.0, 0.15}};
  for (auto [in, out] : cases) {
    h.p("fcs/in") = in;
    h.run(dt);
    EXPECT_DOUBLE_EQ(h.p("fcs/hy"), out) << "in=" << in;
  }
  h.p("fcs/hy/malfunction/fail_stuck") = 1.0;
  h.p("fcs/in") = 0.9;
  h.run(dt);
  EXPECT_DOUBLE_EQ(h.p("fcs/hy"), 0.15);
  h.p("fcs/hy/malfunction/fail_stuck") = 0.0;
  h.p("fcs/hy/malfunction/fail_zero") = 1.0;
  h.run(dt);
  EXPECT_DOUBLE_EQ(h.p("fcs/hy"), 0.1 + 0.05);  // input 0: min(0.1, 0 + 0.1) + bias
}

TEST(FcsFunctionComponent, FunctionTimesOptionalInput) {
  Rig r(channel(R"(<fcs_function name="ff"><input>fcs/in</input>
      <function name="fcs/ff-raw"><product><p>fcs/x</p><v>3</v></product></function>
      </fcs_function>)"));
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  r.p("fcs/x") = 2.0;
  r.p("fcs/in") = 0.5;
  r.run(0.01);
  EXPECT_DOUBLE_EQ(r.p("fcs/ff"), 3.0);
  EXPECT_DOUBLE_EQ(r.p("fcs/ff-raw"), 6.0);  // the named function defines its property
}

TEST(FcsChannels, ExecRateExecuteSwitchAndHold) {
  Rig r(R"(<system name="s">
      <property value="2.5">fcs/declared</property>
      <channel name="slow" execrate="2">
        <integrator name="i"><input>fcs/declared</input><c1>1</c1></integrator>
      </channel>
      <channel name="gated" execute="fcs/enable">
        <pure_gain name="g"><input>fcs/i</input><gain>2</gain></pure_gain>
      </channel></system>)");
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  EXPECT_EQ(r.p("fcs/declared"), 2.5);
  r.run(0.1);  // FGFCSChannel: after a reset a rate-2 channel first runs on the 2nd pass
  EXPECT_EQ(r.p("fcs/i"), 0.0);
  r.run(0.1);  // runs with dt 0.2: trapezoid 0.5 * (2.5 + 0) * 0.2
  EXPECT_DOUBLE_EQ(r.p("fcs/i"), 0.25);
  EXPECT_EQ(r.p("fcs/g"), 0.0);  // gated off
  r.p("fcs/enable") = 1.0;
  r.run(0.1);  // slow channel skipped, gated one runs
  EXPECT_DOUBLE_EQ(r.p("fcs/i"), 0.25);
  EXPECT_DOUBLE_EQ(r.p("fcs/g"), 0.5);
  r.p("fcs/declared") = 5.0;
  r.run(0.0);  // suspended: counters hold; the rate-1 channel still runs, the slow one is not due
  EXPECT_DOUBLE_EQ(r.p("fcs/i"), 0.25);
  r.run(0.1);
  EXPECT_DOUBLE_EQ(r.p("fcs/i"), 0.25 + 0.5 * (5.0 + 2.5) * 0.2);
  r.fcs.initialize(r.props.data());
  r.run(0.0);  // right after a reset every channel is due, and runs with the last dt (0.1)
  EXPECT_DOUBLE_EQ(r.p("fcs/i"), 0.5 * 5.0 * 0.2);
}

TEST(FcsChannels, SuspendedPassUsesTheLastStep) {
  Rig r(channel(R"(<lag_filter name="lag"><input>fcs/in</input><c1>10</c1></lag_filter>)"));
  r.p("fcs/in") = 1.0;
  r.run(0.0);  // first pass (initialisation) with JSBSim's default step
  r.run(0.0);
  const double dt = 1.0 / 120;
  EXPECT_DOUBLE_EQ(r.p("fcs/lag"), dt * 10 / (2 + dt * 10));
}

TEST(FcsSurfaces, RadiansAlsoSetDegreesAndMagnitude) {
  Rig r(channel(R"(<pure_gain name="e"><input>fcs/in</input>
      <output>fcs/elevator-pos-rad</output></pure_gain>)"));
  r.p("fcs/in") = -0.2;
  r.run(0.01);
  EXPECT_DOUBLE_EQ(r.p("fcs/elevator-pos-rad"), -0.2);
  EXPECT_DOUBLE_EQ(r.p("fcs/elevator-pos-deg"), -0.2 * 180 / std::numbers::pi);
  EXPECT_DOUBLE_EQ(r.p("fcs/mag-elevator-pos-rad"), 0.2);
}

TEST(FcsPassthrough, CopiesBeforeTheChannels) {
  Rig r(channel(R"(<pure_gain name="t"><input>fcs/throttle-pos-norm</input></pure_gain>)"));
  r.fcs.add_passthrough(r.catalog.intern("fcs/throttle-cmd-norm"),
                        r.catalog.intern("fcs/throttle-pos-norm"));
  r.props.resize(r.catalog.size(), 0.0);
  r.p("fcs/throttle-cmd-norm") = 0.7;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/throttle-pos-norm"), 0.7);
  EXPECT_EQ(r.p("fcs/t"), 0.7);
}

TEST(FcsErrors, ReportedWithFileLineAndElement) {
  Rig a(
      channel("<gizmo name=\"x\"/>\n<lag_filter name=\"l\"><input>a</input></lag_filter>\n"
              "<switch name=\"s\"><test value=\"1\">fcs/a ~ 2</test></switch>\n"
              "<summer name=\"m\"/>\n<kinematic name=\"k\"><input>a</input></kinematic>"));
  EXPECT_TRUE(a.report.mentions("fcs.xml:2: <gizmo>")) << a.report.format();
  EXPECT_TRUE(a.report.mentions("unknown flight control component <gizmo>"));
  EXPECT_TRUE(a.report.mentions("fcs.xml:3: <lag_filter>"));
  EXPECT_TRUE(a.report.mentions("needs <c1>"));
  EXPECT_TRUE(a.report.mentions("unknown comparison operator \"~\""));
  EXPECT_TRUE(a.report.mentions("takes at least 1 <input>, found 0"));
  EXPECT_TRUE(a.report.mentions("must have more than 1 <setting>"));
  EXPECT_EQ(a.fcs.component_count(), 0U);
  a.run(0.01);  // still safe to run
  Rig n(
      "<system name=\"s\"><property value=\"inf\">fcs/k</property>\n<channel name=\"c\">\n"
      "<pure_gain name=\"g\"><input>fcs/a</input><gain>nan</gain></pure_gain></channel></system>");
  EXPECT_TRUE(n.report.mentions("fcs.xml:3: <gain>")) << n.report.format();
  EXPECT_TRUE(n.report.mentions("\"nan\" is not a finite number"));
  EXPECT_TRUE(n.report.mentions("property value \"inf\" is not a finite number"));
  Rig b("<system file=\"no_such_system\"/>", "/nonexistent");
  EXPECT_TRUE(b.report.mentions("system file \"no_such_system\" not found"));
}

// A channel as long as the limit loads and runs (a chain of gains, each doubling the last); one
// component more is refused at that component, and nothing of the channel beyond it is kept.
TEST(FcsChannel, AtMostTheLimitOfComponents) {
  auto chain = [](std::size_t n) {
    std::string xml = "<pure_gain name=\"g0\"><input>fcs/in</input><gain>1</gain></pure_gain>\n";
    for (std::size_t i = 1; i < n; ++i) {
      xml += "<pure_gain name=\"g" + std::to_string(i) + "\"><input>fcs/g" + std::to_string(i - 1) +
             "</input><gain>1</gain></pure_gain>\n";
    }
    return channel(xml);
  };
  Rig ok(chain(kMaxChannelComponents));
  ASSERT_FALSE(ok.report.has_errors()) << ok.report.format();
  EXPECT_EQ(ok.fcs.component_count(), kMaxChannelComponents);
  ok.p("fcs/in") = 0.25;
  ok.run(0.01);
  EXPECT_EQ(ok.p(("fcs/g" + std::to_string(kMaxChannelComponents - 1)).c_str()), 0.25);
  Rig over(chain(kMaxChannelComponents + 1));
  // The channel opens on line 1 and each component takes a line: the extra one is on line
  // kMaxChannelComponents + 2.
  const std::string where = "fcs.xml:" + std::to_string(kMaxChannelComponents + 2) + ":";
  EXPECT_TRUE(over.report.mentions(where + " <pure_gain>")) << over.report.format();
  EXPECT_TRUE(over.report.mentions("channel 'c' has more than 10000 components"))
      << over.report.format();
}

TEST(FcsSystemFiles, FoundInTheSystemsFolder) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("aerie_fcs_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "Systems");
  {
    std::ofstream f(dir / "Systems" / "trim.xml");
    f << "<system name=\"trim\">\n<property value=\"1\">fcs/k</property>\n"
         "<channel name=\"c\"><pure_gain name=\"out\"><input>fcs/in</input><gain>fcs/k</gain>"
         "</pure_gain></channel></system>\n";
  }
  Rig r("<system file=\"trim\"><property value=\"4\">fcs/k</property></system>", dir);
  ASSERT_FALSE(r.report.has_errors()) << r.report.format();
  EXPECT_EQ(r.p("fcs/k"), 4.0);  // the aircraft's value overrides the file's
  r.p("fcs/in") = 0.5;
  r.run(0.01);
  EXPECT_EQ(r.p("fcs/out"), 2.0);
  std::filesystem::remove_all(dir);
}

TEST(FcsRascal, ReferenceFlightControlLoadsAndRuns) {
  LoadReport report;
  XmlDocument doc = XmlDocument::load_file(testing::reference_model_path(), report);
  ASSERT_TRUE(doc.ok()) << report.format();
  PropertyCatalog catalog;
  FlightControlSystem fcs = FlightControlSystem::load({doc.root().child("flight_control")}, doc,
                                                      doc.path().parent_path(), catalog, report);
  ASSERT_FALSE(report.has_errors()) << report.format();
  EXPECT_EQ(fcs.component_count(), 11U);
  std::vector<double> p = catalog.initial_values();
  fcs.initialize(p.data());
  auto at = [&](const char* n) -> double& { return p[catalog.intern(n)]; };
  at("fcs/elevator-cmd-norm") = 0.5;
  at("fcs/pitch-trim-cmd-norm") = 0.2;
  at("fcs/aileron-cmd-norm") = -0.4;
  at("fcs/rudder-cmd-norm") = 0.9;
  at("fcs/yaw-trim-cmd-norm") = 0.3;
  fcs.run(p.data(), 1.0 / 120);
  EXPECT_DOUBLE_EQ(at("fcs/pitch-trim-sum"), 0.7);
  EXPECT_DOUBLE_EQ(at("fcs/elevator-pos-rad"), 0.7 * 0.3);
  EXPECT_DOUBLE_EQ(at("fcs/elevator-pos-norm"), 0.7 * 0.3 / 0.3);
  EXPECT_DOUBLE_EQ(at("fcs/left-aileron-pos-rad"), (-0.4 / -1) * -0.35);
  EXPECT_DOUBLE_EQ(at("fcs/right-aileron-pos-rad"), 0.4 * 0.35);
  EXPECT_DOUBLE_EQ(at("fcs/left-aileron-pos-norm"), -0.4);
  EXPECT_DOUBLE_EQ(at("fcs/rudder-command-sum"), 1.0);  // 1.2 clipped
  EXPECT_DOUBLE_EQ(at("fcs/rudder-pos-rad"), 0.35);
  EXPECT_DOUBLE_EQ(at("fcs/rudder-pos-norm"), 1.0);
}

}  // namespace
}  // namespace aerie::fdm
