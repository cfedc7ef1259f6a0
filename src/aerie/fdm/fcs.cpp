// The flight control system at run time: each component's pass (JSBSim's FGFCSComponent::Run
// of every family) and FlightControlSystem::run/initialize. Loading is in fcs_load.cpp.
#include "aerie/fdm/fcs.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "aerie/fdm/fcs_components.hpp"

namespace aerie::fdm {

namespace fcs {

namespace {

// FGJSBBase::EqualToRoundoff.
bool equal_to_roundoff(double a, double b) {
  const double eps = 2.0 * DBL_EPSILON;
  return std::fabs(a - b) <= eps * std::max(std::fabs(a), std::fabs(b));
}

}  // namespace

void Summer::pass(double* p, double /*dt*/, bool /*trimming*/) const {
  double out = 0.0;
  for (const Param& in : inputs) out += in.get(p);
  out += bias;
  finish(p, out);
}

void Gain::pass(double* p, double /*dt*/, bool /*trimming*/) const {
  const double in = input(p);
  double out = 0.0;
  switch (kind) {
    case Kind::kPure:
      out = gain.get(p) * in;
      break;
    case Kind::kScheduled:
      out = gain.get(p) * table->eval(p) * in;
      break;
    case Kind::kAeroScale:
      if (zero_centered) {
        if (in == 0.0) {
          out = 0.0;
        } else if (in > 0) {
          out = (in / in_max) * out_max;
        } else {
          out = (in / in_min) * out_min;
        }
      } else {
        out = out_min + ((in - in_min) / (in_max - in_min)) * (out_max - out_min);
      }
      out *= gain.get(p);
      break;
  }
  finish(p, out);
}

void Filter::pass(double* p, double dt, bool /*trimming*/) const {
  double out = 0.0;
  if (p[s_init] != 0.0) {
    // FGFilter's first pass outputs its remembered Input (0 after a reset), not the live input.
    out = p[s_input];
    p[s_out2] = p[s_in2] = p[s_out1] = p[s_in1] = out;
    p[s_init] = 0.0;
  } else {
    const double in = input(p);
    p[s_input] = in;
    const double c1 = c[1].get(p);
    switch (kind) {
      case Kind::kLag: {
        const double denom = 2.0 + dt * c1;
        const double ca = dt * c1 / denom;
        const double cb = (2.0 - dt * c1) / denom;
        out = (in + p[s_in1]) * ca + p[s_out1] * cb;
        break;
      }
      case Kind::kLeadLag: {
        const double c2 = c[2].get(p), c3 = c[3].get(p), c4 = c[4].get(p);
        const double denom = 2.0 * c3 + dt * c4;
        const double ca = (2.0 * c1 + dt * c2) / denom;
        const double cb = (dt * c2 - 2.0 * c1) / denom;
        const double cc = (2.0 * c3 - dt * c4) / denom;
        out = in * ca + p[s_in1] * cb + p[s_out1] * cc;
        break;
      }
      case Kind::kOrder2: {
        const double c2 = c[2].get(p), c3 = c[3].get(p), c4 = c[4].get(p);
        const double c5 = c[5].get(p), c6 = c[6].get(p);
        const double denom = 4.0 * c4 + 2.0 * c5 * dt + c6 * dt * dt;
        const double ca = (4.0 * c1 + 2.0 * c2 * dt + c3 * dt * dt) / denom;
        const double cb = (2.0 * c3 * dt * dt - 8.0 * c1) / denom;
        const double cc = (4.0 * c1 - 2.0 * c2 * dt + c3 * dt * dt) / denom;
        const double cd = (2.0 * c6 * dt * dt - 8.0 * c4) / denom;
        const double ce = (4.0 * c4 - 2.0 * c5 * dt + c6 * dt * dt) / denom;
        out = in * ca + p[s_in1] * cb + p[s_in2] * cc - p[s_out1] * cd - p[s_out2] * ce;
        break;
      }
      case Kind::kWashout: {
        const double denom = 2.0 + dt * c1;
        const double ca = 2.0 / denom;
        const double cb = (2.0 - dt * c1) / denom;
        out = in * ca - p[s_in1] * ca + p[s_out1] * cb;
        break;
      }
    }
  }
  p[s_out2] = p[s_out1];
  p[s_out1] = out;
  p[s_in2] = p[s_in1];
  p[s_in1] = p[s_input];
  finish(p, out);
}

void Filter::reset(double* p) const {
  p[s_input] = 0.0;
  p[s_init] = 1.0;
}

void Pid::pass(double* p, double dt, bool /*trimming*/) const {
  const double in = input(p);
  const double prev = p[s_prev];
  const double d = has_pvdot ? pvdot.get(p) : (in - prev) / dt;
  const double test = has_trigger ? trigger.get(p) : 0.0;
  double delta = 0.0;
  if (std::fabs(test) < 0.000001) {
    switch (integ) {
      case Integration::kRect:
        delta = in;
        break;
      case Integration::kTrap:
        delta = 0.5 * (in + prev);
        break;
      case Integration::kAb2:
        delta = 1.5 * in - 0.5 * prev;
        break;
      case Integration::kAb3:
        delta = (23.0 * in - 16.0 * prev + 5.0 * p[s_prev2]) / 12.0;
        break;
      case Integration::kNone:
        break;
    }
  }
  if (test < 0.0) p[s_total] = 0.0;
  p[s_total] += ki.get(p) * dt * delta;
  const double total = p[s_total];
  const double out =
      standard ? kp.get(p) * (in + total + kd.get(p) * d) : kp.get(p) * in + total + kd.get(p) * d;
  p[s_prev2] = test < 0.0 ? 0.0 : prev;
  p[s_prev] = in;
  finish(p, out);
}

void DeadBand::pass(double* p, double /*dt*/, bool /*trimming*/) const {
  const double in = input(p);
  const double w = width.get(p);
  double out = 0.0;
  if (in < -w / 2.0) {
    out = (in + w / 2.0) * gain;
  } else if (in > w / 2.0) {
    out = (in - w / 2.0) * gain;
  }
  finish(p, out);
}

bool Condition::eval(const double* p) const {
  if (group) {
    // JSBSim evaluates every member (no short cut); the members have no side effects.
    if (logic_and) {
      return std::all_of(children.begin(), children.end(),
                         [p](const Condition& c) { return c.eval(p); });
    }
    return std::any_of(children.begin(), children.end(),
                       [p](const Condition& c) { return c.eval(p); });
  }
  const double a = left.get(p);
  const double b = right.get(p);
  switch (cmp) {
    case Cmp::kEq:
      return a == b;
    case Cmp::kNe:
      return a != b;
    case Cmp::kGt:
      return a > b;
    case Cmp::kGe:
      return a >= b;
    case Cmp::kLt:
      return a < b;
    case Cmp::kLe:
      return a <= b;
  }
  return false;
}

void Switch::pass(double* p, double /*dt*/, bool /*trimming*/) const {
  double default_output = 0.0;
  for (const Test& t : tests) {
    if (t.is_default) {
      default_output = t.value.get(p);
    } else if (t.condition.eval(p)) {
      finish(p, t.value.get(p));
      return;
    }
  }
  finish(p, default_output);
}

void Kinematic::pass(double* p, double dt, bool trimming) const {
  double in = input(p);
  if (scale) in *= detents.back();
  double out = p[outputs.front().slot];
  in = constrain(detents.front(), in, detents.back());
  if (trimming) {
    out = in;
  } else {
    double dt0 = dt;
    const std::size_t n = detents.size();
    while (dt0 > 0.0 && !equal_to_roundoff(in, out)) {
      std::size_t ind = 1;
      while (ind < n - 1 && ((in < out) ? detents[ind] < out : detents[ind] <= out)) ++ind;
      if (times[ind] <= 0.0) {
        out = in;
        break;
      }
      const double before = out;
      const double rate = (detents[ind] - detents[ind - 1]) / times[ind];
      const double this_in = constrain(detents[ind - 1], in, detents[ind]);
      double this_dt = std::fabs((this_in - out) / rate);
      if (dt0 < this_dt) {
        this_dt = dt0;
        if (out < in) {
          out += this_dt * rate;
        } else {
          out -= this_dt * rate;
        }
      } else {
        out = this_in;
      }
      dt0 -= this_dt;
      if (!(this_dt > 0.0) && out == before) break;  // no progress possible: never spin
    }
  }
  finish(p, out);
}

void Actuator::pass(double* p, double dt, bool trimming) const {
  double in = input(p);
  if (trimming) p[s_initialized] = 0.0;
  const bool initialized = p[s_initialized] != 0.0;
  if (p[fail_zero] != 0.0) in = 0;
  if (p[fail_hardover] != 0.0) in = in < 0.0 ? clip_min.get(p) : clip_max.get(p);
  double out = in;
  if (p[fail_stuck] != 0.0) {
    out = p[s_prev_out];
  } else {
    if (has_lag) {
      const double x = out;
      if (initialized) {
        const double l = lag.get(p);
        const double denom = 2.00 + dt * l;
        const double ca = dt * l / denom;
        const double cb = (2.00 - dt * l) / denom;
        out = ca * (x + p[s_lag_in]) + p[s_lag_out] * cb;
      }
      p[s_lag_in] = x;
      p[s_lag_out] = out;
    }
    if (has_incr || has_decr) {
      const double x = out;
      if (initialized) {
        const double delta = x - p[s_prev_rate];
        if (has_incr) {
          const double r = rate_incr.get(p);
          if (delta > dt * r) out = p[s_prev_rate] + r * dt;
        }
        if (has_decr) {
          const double r = -rate_decr.get(p);
          if (delta < dt * r) out = p[s_prev_rate] + r * dt;
        }
      }
      p[s_prev_rate] = out;
    }
    if (deadband_width != 0.0) {
      const double x = out;
      if (x < -deadband_width / 2.0) {
        out = x + deadband_width / 2.0;
      } else if (x > deadband_width / 2.0) {
        out = x - deadband_width / 2.0;
      } else {
        out = 0.0;
      }
    }
    if (hysteresis_width != 0.0) {
      const double x = out;
      const double prev = p[s_prev_hyst];
      if (initialized) {
        if (x > prev) {
          out = std::max(prev, x - 0.5 * hysteresis_width);
        } else if (x < prev) {
          out = std::min(prev, x + 0.5 * hysteresis_width);
        }
      }
      p[s_prev_hyst] = out;
    }
    if (bias != 0.0) out += bias;
  }
  p[s_prev_out] = out;
  p[s_initialized] = 1.0;
  // Clip, then the saturation flag as FGActuator sets it.
  double clipped = out;
  if (clip) {
    const double vmin = clip_min.get(p), vmax = clip_max.get(p);
    clipped = vmax - vmin < 0.0 ? vmin : constrain(vmin, out, vmax);
    p[saturated] = ((clipped >= vmax && vmax != 0) || (clipped <= vmin && vmin != 0)) ? 1.0 : 0.0;
  }
  write(p, clipped);
}

void Actuator::reset(double* p) const {
  p[s_prev_out] = p[s_prev_hyst] = p[s_prev_rate] = p[s_lag_in] = p[s_lag_out] = 0.0;
  p[s_initialized] = 0.0;
}

void FcsFunction::pass(double* p, double /*dt*/, bool /*trimming*/) const {
  double out = function.eval_and_store(p);
  if (!inputs.empty()) out *= input(p);
  finish(p, out);
}

namespace {

// One component's pass, called directly for the known families: pass() is not virtual, so each
// one (defined above in this file) is inlined here.
[[gnu::always_inline]] inline void run_component(const FcsComponent& c, double* p, double dt,
                                                 bool trimming) {
  using Family = FcsComponent::Family;
  switch (c.family) {
    case Family::kSummer:
      static_cast<const fcs::Summer&>(c).pass(p, dt, trimming);
      return;
    case Family::kGain:
      static_cast<const fcs::Gain&>(c).pass(p, dt, trimming);
      return;
    case Family::kFilter:
      static_cast<const fcs::Filter&>(c).pass(p, dt, trimming);
      return;
    case Family::kPid:
      static_cast<const fcs::Pid&>(c).pass(p, dt, trimming);
      return;
    case Family::kDeadBand:
      static_cast<const fcs::DeadBand&>(c).pass(p, dt, trimming);
      return;
    case Family::kSwitch:
      static_cast<const fcs::Switch&>(c).pass(p, dt, trimming);
      return;
    case Family::kKinematic:
      static_cast<const fcs::Kinematic&>(c).pass(p, dt, trimming);
      return;
    case Family::kActuator:
      static_cast<const fcs::Actuator&>(c).pass(p, dt, trimming);
      return;
    case Family::kFunction:
      static_cast<const fcs::FcsFunction&>(c).pass(p, dt, trimming);
      return;
  }
}

// The steps of a channel are threaded: each pass ends by calling the next step's pass as its
// tail call (a jump: no loop, no return per step, no registers saved around each call), and a
// channel's steps end with one whose pass returns.
[[gnu::always_inline]] inline void run_next(const Step* s, double* p, double dt, bool trimming) {
  s[1].pass(s + 1, p, dt, trimming);
}

void end_of_channel(const Step* /*s*/, double* /*p*/, double /*dt*/, bool /*trimming*/) {}

// Any other component: its own pass().
void generic_pass(const Step* s, double* p, double dt, bool trimming) {
  run_component(*s->generic, p, dt, trimming);
  run_next(s, p, dt, trimming);
}

// How a flattened step writes one output: the two kinds most components have compiled in, any
// other by write_output()'s tests.
enum class OutputKind : std::uint8_t { kPlain, kRadWithMagnitude, kAny };

OutputKind kind_of(const OutputSlot& o) {
  if (o.link == OutputSlot::Link::kNone) return OutputKind::kPlain;
  if (o.link == OutputSlot::Link::kRad && o.has_mag) return OutputKind::kRadWithMagnitude;
  return OutputKind::kAny;
}

// write_output() for an output of kind kKind: the same stores in the same order.
template <OutputKind kKind>
[[gnu::always_inline]] inline void write_as(const OutputSlot& o, double* p, double out) {
  if constexpr (kKind == OutputKind::kPlain) {
    p[o.slot] = out;
  } else if constexpr (kKind == OutputKind::kRadWithMagnitude) {
    p[o.slot] = out;
    p[o.other] = out * kRadToDeg;
    p[o.mag] = std::fabs(out);
  } else {
    write_output(o, p, out);
  }
}

// A flattened step's pass with the operations of its component's pass() (inputs as
// Param::get, the gain and clip limits as the constants they are), for one shape of step
// (kOutputs: the kind of each output, in order).
template <Step::Op kOp, std::size_t kInputs, bool kClip, OutputKind... kOutputs>
void flat_pass(const Step* step, double* p, double dt, bool trimming) {
  using Op = Step::Op;
  const Step& s = *step;
  double out = 0.0;
  if constexpr (kOp == Op::kSummer) {
    for (std::size_t i = 0; i < kInputs; ++i) out += s.input_sign[i] * p[s.input[i]];
    out += s.bias;
  } else if constexpr (kOp == Op::kPureGain) {
    out = s.gain * (s.input_sign[0] * p[s.input[0]]);
  } else if constexpr (kOp == Op::kAeroScaleCentered) {
    const double in = s.input_sign[0] * p[s.input[0]];
    if (in == 0.0) {
      out = 0.0;
    } else if (in > 0) {
      out = (in / s.in_max) * s.out_max;
    } else {
      out = (in / s.in_min) * s.out_min;
    }
    out *= s.gain;
  } else {
    static_assert(kOp == Op::kAeroScale);
    const double in = s.input_sign[0] * p[s.input[0]];
    out = s.out_min + ((in - s.in_min) / (s.in_max - s.in_min)) * (s.out_max - s.out_min);
    out *= s.gain;
  }
  if constexpr (kClip) out = s.clip_to_min ? s.clip_min : constrain(s.clip_min, out, s.clip_max);
  [[maybe_unused]] std::size_t i = 0;  // unused by a step without outputs
  (write_as<kOutputs>(s.outputs[i++], p, out), ...);
  run_next(step, p, dt, trimming);
}

// The pass for the kinds of s's outputs, those from the first one after kKnown.
template <Step::Op kOp, std::size_t kInputs, bool kClip, OutputKind... kKnown>
Step::Pass pass_for_outputs(const Step& s) {
  constexpr std::size_t kCount = sizeof...(kKnown);
  if constexpr (kCount == Step::kMaxOutputs) {
    return &flat_pass<kOp, kInputs, kClip, kKnown...>;
  } else {
    if (s.output_count == kCount) return &flat_pass<kOp, kInputs, kClip, kKnown...>;
    switch (kind_of(s.outputs[kCount])) {
      case OutputKind::kPlain:
        return pass_for_outputs<kOp, kInputs, kClip, kKnown..., OutputKind::kPlain>(s);
      case OutputKind::kRadWithMagnitude:
        return pass_for_outputs<kOp, kInputs, kClip, kKnown..., OutputKind::kRadWithMagnitude>(s);
      case OutputKind::kAny:
        break;
    }
    return pass_for_outputs<kOp, kInputs, kClip, kKnown..., OutputKind::kAny>(s);
  }
}

template <Step::Op kOp, std::size_t kInputs>
Step::Pass pass_for_clip(const Step& s) {
  return s.clip ? pass_for_outputs<kOp, kInputs, true>(s)
                : pass_for_outputs<kOp, kInputs, false>(s);
}

template <Step::Op kOp>
Step::Pass pass_for_inputs(const Step& s) {
  static_assert(Step::kMaxInputs == 4);
  if constexpr (kOp != Step::Op::kSummer) return pass_for_clip<kOp, 1>(s);
  switch (s.input_count) {
    case 0:
      return pass_for_clip<kOp, 0>(s);
    case 1:
      return pass_for_clip<kOp, 1>(s);
    case 2:
      return pass_for_clip<kOp, 2>(s);
    case 3:
      return pass_for_clip<kOp, 3>(s);
    default:
      return pass_for_clip<kOp, 4>(s);
  }
}

Step::Pass flat_pass_of(const Step& s) {
  using Op = Step::Op;
  switch (s.op) {
    case Op::kGeneric:
      return &generic_pass;
    case Op::kSummer:
      return pass_for_inputs<Op::kSummer>(s);
    case Op::kPureGain:
      return pass_for_inputs<Op::kPureGain>(s);
    case Op::kAeroScaleCentered:
      return pass_for_inputs<Op::kAeroScaleCentered>(s);
    case Op::kAeroScale:
      return pass_for_inputs<Op::kAeroScale>(s);
  }
  return &generic_pass;
}

}  // namespace

Step end_of_channel_step() {
  Step s;
  s.pass = &end_of_channel;
  return s;
}

Step flatten(const FcsComponent& c) {
  Step s;
  s.generic = &c;
  s.pass = &generic_pass;
  const auto* const basic = dynamic_cast<const BasicComponent*>(&c);
  if (basic == nullptr || basic->inputs.size() > Step::kMaxInputs ||
      basic->outputs.size() > Step::kMaxOutputs) {
    return s;
  }
  for (const Param& in : basic->inputs) {
    if (!in.is_property) return s;
  }
  if (basic->clip &&
      (basic->cyclic || basic->clip_min.is_property || basic->clip_max.is_property)) {
    return s;
  }
  if (c.family == FcsComponent::Family::kSummer) {
    s.op = Step::Op::kSummer;
    s.bias = static_cast<const Summer&>(c).bias;
  } else if (c.family == FcsComponent::Family::kGain) {
    const auto& g = static_cast<const Gain&>(c);
    if (g.gain.is_property || g.inputs.size() != 1) return s;
    s.gain = g.gain.value;
    s.in_min = g.in_min;
    s.in_max = g.in_max;
    s.out_min = g.out_min;
    s.out_max = g.out_max;
    switch (g.kind) {
      case Gain::Kind::kPure:
        s.op = Step::Op::kPureGain;
        break;
      case Gain::Kind::kAeroScale:
        s.op = g.zero_centered ? Step::Op::kAeroScaleCentered : Step::Op::kAeroScale;
        break;
      case Gain::Kind::kScheduled:
        return s;
    }
  } else {
    return s;
  }
  s.input_count = static_cast<std::uint8_t>(basic->inputs.size());
  for (std::size_t i = 0; i < basic->inputs.size(); ++i) {
    s.input[i] = basic->inputs[i].id;
    s.input_sign[i] = basic->inputs[i].value;
  }
  s.output_count = static_cast<std::uint8_t>(basic->outputs.size());
  std::copy(basic->outputs.begin(), basic->outputs.end(), s.outputs.begin());
  s.clip = basic->clip;
  if (s.clip) {
    s.clip_min = basic->clip_min.value;
    s.clip_max = basic->clip_max.value;
    s.clip_to_min = s.clip_max - s.clip_min < 0.0;
  }
  s.pass = flat_pass_of(s);
  return s;
}

}  // namespace fcs

void FcsComponent::run(double* props, double dt, bool trimming) const {
  fcs::run_component(*this, props, dt, trimming);
}

// ---- FlightControlSystem -----------------------------------------------------------------------

FlightControlSystem::FlightControlSystem() = default;
FlightControlSystem::~FlightControlSystem() = default;
FlightControlSystem::FlightControlSystem(FlightControlSystem&&) noexcept = default;
FlightControlSystem& FlightControlSystem::operator=(FlightControlSystem&&) noexcept = default;

void FlightControlSystem::add_passthrough(PropertyId from, PropertyId to) {
  passthrough_.emplace_back(from, to);
}

void FlightControlSystem::run(double* props, double dt, bool trimming) const {
  for (const Function& f : pre_functions_) f.eval_and_store(props);
  for (const auto& [from, to] : passthrough_) props[to] = props[from];
  if (channels_.empty()) {
    for (const Function& f : post_functions_) f.eval_and_store(props);
    return;
  }
  // JSBSim's components keep the step they were built with; a pass with dt == 0 (integration
  // suspended, as in RunIC and trim) still runs them with that step.
  if (dt != 0.0) props[dt_slot_] = dt;
  const double step = props[dt_slot_];
  for (const Channel& ch : channels_) {
    // FGFCSChannel::Execute.
    if (ch.has_switch && props[ch.on_off] == 0.0) continue;
    double& count = props[ch.counter];
    if (dt != 0.0) {
      if (count >= ch.exec_rate) count = 0.0;
      count += 1.0;
    }
    if (trimming || count >= ch.exec_rate) {
      const double channel_dt = step * ch.exec_rate;
      const fcs::Step* const first = steps_.data() + ch.first_step;
      first->pass(first, props, channel_dt, trimming);
    }
  }
  for (const Function& f : post_functions_) f.eval_and_store(props);
}

void FlightControlSystem::initialize(double* props) const {
  for (const auto& c : components_) c->reset(props);
  for (const Channel& ch : channels_) props[ch.counter] = ch.exec_rate;
}

}  // namespace aerie::fdm
