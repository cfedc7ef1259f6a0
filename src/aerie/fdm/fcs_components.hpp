#pragma once
// The flight control components behind FlightControlSystem (fcs.hpp), shared by the runtime
// (fcs.cpp: each component's run() and reset()) and the loader (fcs_load.cpp: XML to
// components). Internal to the fdm library: code outside it uses fcs.hpp.
//
// Each class is one JSBSim component family; its comment names the XML elements it reads
// (docs/fdm-format.md has the full table). The loader fills the public members once; run() is
// const and keeps all per-aircraft memory in hidden slots of the property array.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "aerie/base/units.hpp"
#include "aerie/fdm/fcs.hpp"
#include "aerie/fdm/function.hpp"
#include "aerie/fdm/property.hpp"
#include "aerie/fdm/table.hpp"

namespace aerie::fdm::fcs {

// FGJSBBase's radtodeg and degtorad are the same doubles as base's 180 / pi and pi / 180.
using units::kDegToRad;
using units::kRadToDeg;

inline double constrain(double lo, double x, double hi) {
  if (x < lo) return lo;
  if (x > hi) return hi;
  return x;
}

// FGParameterValue: a number, or a property (a leading '-' negates).
struct Param {
  bool is_property = false;
  PropertyId id = 0;
  double value = 0.0;  // the number, or the sign of the property
  [[nodiscard]] double get(const double* p) const { return is_property ? value * p[id] : value; }
};

// A component output slot. FGFCS ties the control surface positions so that writing the
// radians also sets the degrees and the magnitude (and the other way round).
struct OutputSlot {
  PropertyId slot = 0;
  enum class Link : std::uint8_t { kNone, kRad, kDeg } link = Link::kNone;
  PropertyId other = 0;  // deg for kRad, rad for kDeg
  PropertyId mag = 0;
  bool has_mag = false;
};

// Sets one output slot and the ones FGFCS ties to it.
[[gnu::always_inline]] inline void write_output(const OutputSlot& o, double* p, double out) {
  p[o.slot] = out;
  if (o.link == OutputSlot::Link::kRad) {
    p[o.other] = out * kRadToDeg;
    if (o.has_mag) p[o.mag] = std::fabs(out);
  } else if (o.link == OutputSlot::Link::kDeg) {
    p[o.other] = out * kDegToRad;
    if (o.has_mag) p[o.mag] = std::fabs(p[o.other]);
  }
}

// The parts every JSBSim component has (FGFCSComponent): inputs, outputs, clipping.
class BasicComponent : public FcsComponent {
 public:
  explicit BasicComponent(Family f) : FcsComponent(f) {}
  std::vector<Param> inputs;
  std::vector<OutputSlot> outputs;
  bool clip = false;
  bool cyclic = false;
  Param clip_min, clip_max;

  [[nodiscard]] double input(const double* p, std::size_t i = 0) const { return inputs[i].get(p); }

  // FGFCSComponent::Clip then SetOutput.
  [[gnu::always_inline]] void finish(double* p, double out) const {
    if (clip) {
      const double vmin = clip_min.get(p);
      const double vmax = clip_max.get(p);
      const double range = vmax - vmin;
      // JSBSim aborts when max < min; a shared model must not, so it clamps as if min == max.
      if (cyclic && range > 0.0) {
        out = std::fmod(out - vmin, range) + vmin;
        if (out < vmin) out += range;
      } else {
        out = range < 0.0 ? vmin : constrain(vmin, out, vmax);
      }
    }
    write(p, out);
  }

  [[gnu::always_inline]] void write(double* p, double out) const {
    for (const OutputSlot& o : outputs) write_output(o, p, out);
  }

  void reset(double* /*props*/) const override {}  // stateless by default
};

// <summer>: the sum of its <input>s plus <bias> (FGSummer).
class Summer final : public BasicComponent {
 public:
  Summer() : BasicComponent(Family::kSummer) {}
  double bias = 0.0;
  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;
};

// <pure_gain>, <scheduled_gain> (gain x <table> x input) and <aerosurface_scale> (<domain> to
// <range>, zero centred unless <zero_centered> is 0) (FGGain).
class Gain final : public BasicComponent {
 public:
  Gain() : BasicComponent(Family::kGain) {}
  enum class Kind : std::uint8_t { kPure, kScheduled, kAeroScale } kind = Kind::kPure;
  Param gain{false, 0, 1.0};
  std::optional<Table> table;
  double in_min = -1.0, in_max = 1.0, out_min = 0.0, out_max = 0.0;
  bool zero_centered = true;

  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;
};

// <lag_filter>, <lead_lag_filter>, <washout_filter>, <second_order_filter> with <c1>..<c6>
// (FGFilter): Tustin (bilinear) discretisations of lag, lead-lag, washout and second order.
class Filter final : public BasicComponent {
 public:
  Filter() : BasicComponent(Family::kFilter) {}
  enum class Kind : std::uint8_t { kLag, kLeadLag, kWashout, kOrder2 } kind = Kind::kLag;
  Param c[7];  // c[1]..c[6]
  // Hidden state: the remembered input, the first-pass flag and the history.
  PropertyId s_input = 0, s_init = 0, s_in1 = 0, s_in2 = 0, s_out1 = 0, s_out2 = 0;

  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;

  void reset(double* p) const override;
};

// <pid> with <kp>, <ki type=...>, <kd>, <pvdot>, <trigger> (FGPID; also <integrator>, which JSBSim
// turns into a trapezoidal PID with ki = c1).
class Pid final : public BasicComponent {
 public:
  Pid() : BasicComponent(Family::kPid) {}
  enum class Integration : std::uint8_t {
    kNone,
    kRect,
    kTrap,
    kAb2,
    kAb3
  } integ = Integration::kNone;
  bool standard = false;
  Param kp, ki, kd;
  bool has_pvdot = false, has_trigger = false;
  Param pvdot, trigger;
  PropertyId s_total = 0, s_prev = 0, s_prev2 = 0;

  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;

  void reset(double* p) const override { p[s_total] = p[s_prev] = p[s_prev2] = 0.0; }
};

// <deadband> with <width> and <gain> (FGDeadBand).
class DeadBand final : public BasicComponent {
 public:
  DeadBand() : BasicComponent(Family::kDeadBand) {}
  Param width;
  double gain = 1.0;
  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;
};

// FGCondition: a comparison "property op value", or a group of conditions under AND / OR.
struct Condition {
  enum class Cmp : std::uint8_t { kEq, kNe, kGt, kGe, kLt, kLe };
  bool group = false;
  bool logic_and = true;
  std::vector<Condition> children;
  Param left;  // a property
  Param right;
  Cmp cmp = Cmp::kEq;

  [[nodiscard]] bool eval(const double* p) const;
};

// <switch>: <default value=...> and <test logic="AND|OR" value=...> (FGSwitch); the value of
// the first test that passes, else the default.
class Switch final : public BasicComponent {
 public:
  Switch() : BasicComponent(Family::kSwitch) {}
  struct Test {
    bool is_default = false;
    Condition condition;
    Param value;
  };
  std::vector<Test> tests;

  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;
};

// <kinematic> with <traverse> of <setting><position><time> and <noscale/> (FGKinemat): moves its
// output towards the (scaled, clamped) input at the rates given by the detent settings; the state
// is the first output property itself.
class Kinematic final : public BasicComponent {
 public:
  Kinematic() : BasicComponent(Family::kKinematic) {}
  std::vector<double> detents, times;
  bool scale = true;

  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;
};

// <actuator> with <lag>, <rate_limit>, <deadband_width>, <hysteresis_width>, <bias> and the
// malfunction properties (FGActuator): lag, rate limit, deadband, hysteresis, bias in that order,
// then clip.
class Actuator final : public BasicComponent {
 public:
  Actuator() : BasicComponent(Family::kActuator) {}
  bool has_lag = false;
  Param lag;
  bool has_incr = false, has_decr = false;
  Param rate_incr, rate_decr;
  double deadband_width = 0.0, hysteresis_width = 0.0, bias = 0.0;
  PropertyId fail_zero = 0, fail_hardover = 0, fail_stuck = 0, saturated = 0;
  PropertyId s_prev_out = 0, s_prev_hyst = 0, s_prev_rate = 0, s_lag_in = 0, s_lag_out = 0;
  PropertyId s_initialized = 0;

  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;

  void reset(double* p) const override;
};

// <fcs_function>: a <function>, times the optional <input> (FGFCSFunction).
class FcsFunction final : public BasicComponent {
 public:
  FcsFunction() : BasicComponent(Family::kFunction) {}
  Function function;
  // FcsComponent::run of this family (defined in fcs.cpp and only used there, inlined).
  [[gnu::always_inline]] inline void pass(double* p, double dt, bool trimming) const;
};

// A component as FlightControlSystem::run executes it: plain data in one array, one switch per
// component. The simple families most aircraft are made of (summers, pure gains and aerosurface
// scales reading properties, with constant gain and clip limits and at most two outputs) are
// evaluated from the step itself with the same operations in the same order as their pass();
// any other component is called through `generic`.
struct Step {
  enum class Op : std::uint8_t { kGeneric, kSummer, kPureGain, kAeroScaleCentered, kAeroScale };
  static constexpr std::size_t kMaxInputs = 4;
  static constexpr std::size_t kMaxOutputs = 2;

  Op op = Op::kGeneric;
  std::uint8_t input_count = 0;
  std::uint8_t output_count = 0;
  bool clip = false;         // constant limits, not cyclic
  bool clip_to_min = false;  // max < min: the output is always the min (see finish())
  std::array<PropertyId, kMaxInputs> input{};
  std::array<double, kMaxInputs> input_sign{};
  double bias = 0.0;  // summer
  double gain = 1.0;  // gains
  double in_min = 0.0, in_max = 0.0, out_min = 0.0, out_max = 0.0;
  double clip_min = 0.0, clip_max = 0.0;
  std::array<OutputSlot, kMaxOutputs> outputs{};
  const FcsComponent* generic = nullptr;
  // The pass of a flattened step, compiled for its op, input and output counts and clip (no
  // loops or tests on them at run time), or one that calls `generic`; each ends by running the
  // step after it (a channel's steps lie in order, followed by end_of_channel_step()).
  using Pass = void (*)(const Step* step, double* p, double dt, bool trimming);
  Pass pass = nullptr;
};

// The step of a loaded component (defined in fcs.cpp).
Step flatten(const FcsComponent& c);
// The step after a channel's last one: its pass returns.
Step end_of_channel_step();

}  // namespace aerie::fdm::fcs
