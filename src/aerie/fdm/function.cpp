#include "aerie/fdm/function.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <unordered_map>

namespace aerie::fdm {

enum class Function::Op : std::uint8_t {
  kConst,  // push value
  kProp,   // push value * props[arg]
  kTable,  // push tables_[arg].eval(props)
  kStore,  // props[arg] = top (when storing), keep top
  kAdd,    // binary, left to right
  kSub,
  kMul,
  kMin,  // JSBSim min/max: only a strictly smaller/larger value replaces the running one
  kMax,
  kDivConst,  // top /= value (avg)
  kQuotient,  // y != 0 ? x / y : HUGE_VAL
  kPow,
  kAtan2,
  kFmod,  // y != 0 ? fmod(x, y) : HUGE_VAL
  kMod,   // int(x) % int(y)
  kLt,
  kLe,
  kGt,
  kGe,
  kEq,
  kNq,
  kAbs,
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kExp,
  kLn,
  kLog10,
  kLog2,
  kSqrt,
  kSign,
  kFloor,
  kCeil,
  kFraction,
  kInteger,
  kToRad,
  kToDeg,
  kNot,
  kJump,         // pc = arg
  kJumpIfFalse,  // pop; if !binary(v) pc = arg
  kJumpIfTrue,   // pop; if binary(v) pc = arg
  kSwitch,       // pop index; pc += 1 + clamp(round(index), 0, arg - 1) (onto a kJump table)
  kInterp1d,     // pop arg values (x, x1, y1, ..., xn, yn); push JSBSim's interpolate1d
  // Fused forms of "push operand; binary op" (same arithmetic, one dispatch).
  kAddProp,  // top += value * props[arg]
  kSubProp,
  kMulProp,
  kAddConst,  // top += value
  kSubConst,
  kMulConst,
  kAddTable,  // top += tables_[arg].eval(props)
  kMulTable,  // top *= tables_[arg].eval(props)
  // Runs of unsigned property factors (the qbar * S * b * ... of aerodynamic coefficients),
  // fused at the end of compilation: one dispatch for the whole run, same products in the same
  // order. arg indexes runs_: the count, then the slots.
  kPushProduct,  // push props[s1] * props[s2] * ... (left to right)
  kMulProduct,   // top = ((top * props[s1]) * props[s2]) ...
  // The same with the constant factor that usually ends a coefficient: (... * props[sn]) * value.
  kPushProductConst,
  kMulProductConst,
  // concatenate(): a function's value is stored to its output (props[arg]) and added to the sum
  // below it, in one dispatch.
  kStoreAdd,
  // concatenate(): a function that is one kPushProductConst (most aerodynamic coefficients):
  // v = run * value, props[output] = v, top += v. arg indexes runs_ as for kPushProduct; the
  // output slot is kept just before the run (runs_[arg - 1]).
  kAddStoredProductConst,
  // concatenate(): a function that is kPushProduct then kMulTable (a coefficient looked up in a
  // table): v = run * table, props[output] = v, top += v. The output slot is runs_[arg - 1] and
  // the table index runs_[arg - 2].
  kAddStoredProductTable,
};

namespace {

using Op = Function::Op;

// JSBSim's GetBinary(): |v| < 1e-9 is false, anything else true (JSBSim aborts on values above
// 1; a shared flight model must not, so those count as true).
bool binary(double v) {
  return std::fabs(v) >= 1e-9;
}

double int_mod(double x, double y) {
  // JSBSim casts both to int; out-of-range or zero divisors would be undefined behaviour in C++.
  constexpr double kLo = std::numeric_limits<int>::min();
  constexpr double kHi = std::numeric_limits<int>::max();
  if (!(x >= kLo && x <= kHi && y >= kLo && y <= kHi)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const int a = static_cast<int>(x);
  const int b = static_cast<int>(y);
  if (b == 0 || (b == -1 && a == std::numeric_limits<int>::min())) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return static_cast<double>(a % b);
}

double interpolate1d(const double* p, std::size_t n) {
  // FGFunction's interpolate1d: bisection over (x_i, y_i) pairs after the index p[0].
  const double x = p[0];
  double xmin = p[1];
  double ymin = p[2];
  if (x <= xmin) return ymin;
  double xmax = p[n - 2];
  double ymax = p[n - 1];
  if (x >= xmax) return ymax;
  std::size_t nmin = 0;
  std::size_t nmax = (n - 3) / 2;
  while (nmax - nmin > 1) {
    const std::size_t m = (nmax - nmin) / 2 + nmin;
    const double xm = p[2 * m + 1];
    const double ym = p[2 * m + 2];
    if (x < xm) {
      xmax = xm;
      ymax = ym;
      nmax = m;
    } else if (x > xm) {
      xmin = xm;
      ymin = ym;
      nmin = m;
    } else {
      return ym;
    }
  }
  return ymin + (x - xmin) * (ymax - ymin) / (xmax - xmin);
}

struct OpInfo {
  Op op;
  int min_args;
  int max_args;  // -1: any number
};

// Fixed-arity operations (n-ary folds, logic and control flow are handled apart).
const std::unordered_map<std::string_view, OpInfo>& fixed_ops() {
  static const std::unordered_map<std::string_view, OpInfo> ops = {
      {"quotient", {Op::kQuotient, 2, 2}},
      {"pow", {Op::kPow, 2, 2}},
      {"atan2", {Op::kAtan2, 2, 2}},
      {"fmod", {Op::kFmod, 2, 2}},
      {"mod", {Op::kMod, 2, 2}},
      {"lt", {Op::kLt, 2, 2}},
      {"le", {Op::kLe, 2, 2}},
      {"gt", {Op::kGt, 2, 2}},
      {"ge", {Op::kGe, 2, 2}},
      {"eq", {Op::kEq, 2, 2}},
      {"nq", {Op::kNq, 2, 2}},
      {"abs", {Op::kAbs, 1, 1}},
      {"sin", {Op::kSin, 1, 1}},
      {"cos", {Op::kCos, 1, 1}},
      {"tan", {Op::kTan, 1, 1}},
      {"asin", {Op::kAsin, 1, 1}},
      {"acos", {Op::kAcos, 1, 1}},
      {"atan", {Op::kAtan, 1, 1}},
      {"exp", {Op::kExp, 1, 1}},
      {"ln", {Op::kLn, 1, 1}},
      {"log10", {Op::kLog10, 1, 1}},
      {"log2", {Op::kLog2, 1, 1}},
      {"sqrt", {Op::kSqrt, 1, 1}},
      {"sign", {Op::kSign, 1, 1}},
      {"floor", {Op::kFloor, 1, 1}},
      {"ceil", {Op::kCeil, 1, 1}},
      {"fraction", {Op::kFraction, 1, 1}},
      {"integer", {Op::kInteger, 1, 1}},
      {"toradians", {Op::kToRad, 1, 1}},
      {"todegrees", {Op::kToDeg, 1, 1}},
      {"not", {Op::kNot, 1, 1}},
  };
  return ops;
}

bool is_product(Op op) {
  return op == Op::kPushProduct || op == Op::kMulProduct || op == Op::kPushProductConst ||
         op == Op::kMulProductConst || op == Op::kAddStoredProductConst ||
         op == Op::kAddStoredProductTable;
}

bool reads_state(Op op) {
  return op == Op::kProp || op == Op::kTable || op == Op::kStore || op == Op::kStoreAdd ||
         op == Op::kAddProp || op == Op::kSubProp || op == Op::kMulProp || op == Op::kAddTable ||
         op == Op::kMulTable || is_product(op);
}

// A product run (its count, then the slots): props[s1] * props[s2] * ..., left to right.
inline double run_product(const std::uint32_t* run, const double* props) {
  const std::uint32_t* const last = run + *run;
  double v = props[*++run];
  while (run != last) v *= props[*++run];
  return v;
}

// ((v * props[s1]) * props[s2]) ... over a product run.
inline double times_run(double v, const std::uint32_t* run, const double* props) {
  const std::uint32_t* const last = run + *run;
  while (run != last) v *= props[*++run];
  return v;
}

bool is_table(Op op) {
  return op == Op::kTable || op == Op::kAddTable || op == Op::kMulTable;
}

bool is_jump(Op op) {
  return op == Op::kJump || op == Op::kJumpIfFalse || op == Op::kJumpIfTrue;
}

}  // namespace

// Inlined into eval() and eval_and_store(): the call would cost as much as a small function.
[[gnu::always_inline]] inline double Function::run_range(std::size_t pc, const double* props,
                                                         double* store) const {
  // The top of the stack lives in `top` (a register) and only the values below it in memory:
  // most instructions are fused "top op= operand" forms, so this saves a load and a store per
  // instruction. The tape and table bases are locals so that the stores to `store` (which may
  // alias the property array) do not force them to be reloaded. Values below the top are
  // stack[1 .. depth-1]; stack[0] receives the meaningless top of the empty stack on the first
  // push, and one extra slot lets kInterp1d spill the top next to its arguments.
  double stack[kMaxConcatenatedStack + 1];
  double* sp = stack;  // depth = sp - stack
  double top = 0.0;
  const Instr* const begin = code_.data();
  const Instr* const end = begin + code_.size();
  const Table* const tables = tables_.data();
  const std::uint32_t* const runs = runs_.data();
  for (const Instr* ip = begin + pc; ip < end;) {
    const Instr& in = *ip;
    ++ip;
    switch (in.op) {
      case Op::kConst:
        *sp++ = top;
        top = in.value;
        break;
      case Op::kProp:
        *sp++ = top;
        top = in.value * props[in.arg];
        break;
      case Op::kTable:
        *sp++ = top;
        top = tables[in.arg].eval(props);
        break;
      case Op::kStore:
        if (store != nullptr) store[in.arg] = top;
        break;
      case Op::kAdd:
        top = *--sp + top;
        break;
      case Op::kStoreAdd:
        if (store != nullptr) store[in.arg] = top;
        top = *--sp + top;
        break;
      case Op::kSub:
        top = *--sp - top;
        break;
      case Op::kMul:
        top = *--sp * top;
        break;
      case Op::kMin: {
        // JSBSim: the right operand replaces the running value only if strictly smaller.
        const double left = *--sp;
        if (!(top < left || std::isnan(left))) top = left;
        break;
      }
      case Op::kMax: {
        const double left = *--sp;
        if (!(top > left || std::isnan(left))) top = left;
        break;
      }
      case Op::kAddProp:
        top += in.value * props[in.arg];
        break;
      case Op::kSubProp:
        top -= in.value * props[in.arg];
        break;
      case Op::kMulProp:
        top *= in.value * props[in.arg];
        break;
      case Op::kAddConst:
        top += in.value;
        break;
      case Op::kSubConst:
        top -= in.value;
        break;
      case Op::kMulConst:
        top *= in.value;
        break;
      case Op::kAddTable:
        top += tables[in.arg].eval(props);
        break;
      case Op::kMulTable:
        top *= tables[in.arg].eval(props);
        break;
      case Op::kPushProduct:
        *sp++ = top;
        top = run_product(runs + in.arg, props);
        break;
      case Op::kMulProduct:
        top = times_run(top, runs + in.arg, props);
        break;
      case Op::kPushProductConst:
        *sp++ = top;
        top = run_product(runs + in.arg, props) * in.value;
        break;
      case Op::kMulProductConst:
        top = times_run(top, runs + in.arg, props) * in.value;
        break;
      case Op::kAddStoredProductConst: {
        const double v = run_product(runs + in.arg, props) * in.value;
        if (store != nullptr) store[runs[in.arg - 1]] = v;
        top = top + v;
        break;
      }
      case Op::kAddStoredProductTable: {
        const double run = run_product(runs + in.arg, props);
        const double v = run * tables[runs[in.arg - 2]].eval(props);
        if (store != nullptr) store[runs[in.arg - 1]] = v;
        top = top + v;
        break;
      }
      case Op::kDivConst:
        top /= in.value;
        break;
      case Op::kQuotient: {
        const double x = *--sp;
        top = top != 0.0 ? x / top : HUGE_VAL;
        break;
      }
      case Op::kPow:
        top = std::pow(*--sp, top);
        break;
      case Op::kAtan2:
        top = std::atan2(*--sp, top);
        break;
      case Op::kFmod: {
        const double x = *--sp;
        top = top != 0.0 ? std::fmod(x, top) : HUGE_VAL;
        break;
      }
      case Op::kMod:
        top = int_mod(*--sp, top);
        break;
      case Op::kLt:
        top = *--sp < top ? 1.0 : 0.0;
        break;
      case Op::kLe:
        top = *--sp <= top ? 1.0 : 0.0;
        break;
      case Op::kGt:
        top = *--sp > top ? 1.0 : 0.0;
        break;
      case Op::kGe:
        top = *--sp >= top ? 1.0 : 0.0;
        break;
      case Op::kEq:
        top = *--sp == top ? 1.0 : 0.0;
        break;
      case Op::kNq:
        top = *--sp != top ? 1.0 : 0.0;
        break;
      case Op::kAbs:
        top = std::fabs(top);
        break;
      case Op::kSin:
        top = std::sin(top);
        break;
      case Op::kCos:
        top = std::cos(top);
        break;
      case Op::kTan:
        top = std::tan(top);
        break;
      case Op::kAsin:
        top = std::asin(top);
        break;
      case Op::kAcos:
        top = std::acos(top);
        break;
      case Op::kAtan:
        top = std::atan(top);
        break;
      case Op::kExp:
        top = std::exp(top);
        break;
      case Op::kLn:
        top = top > 0.0 ? std::log(top) : -HUGE_VAL;
        break;
      case Op::kLog10:
        top = top > 0.0 ? std::log10(top) : -HUGE_VAL;
        break;
      case Op::kLog2:
        // JSBSim: log10(x) * (1 / log10(2)).
        top = top > 0.0 ? std::log10(top) * (1.0 / std::log10(2.0)) : -HUGE_VAL;
        break;
      case Op::kSqrt:
        top = top >= 0.0 ? std::sqrt(top) : -HUGE_VAL;
        break;
      case Op::kSign:
        top = top < 0.0 ? -1.0 : 1.0;
        break;
      case Op::kFloor:
        top = std::floor(top);
        break;
      case Op::kCeil:
        top = std::ceil(top);
        break;
      case Op::kFraction: {
        double whole = 0.0;
        top = std::modf(top, &whole);
        break;
      }
      case Op::kInteger: {
        double whole = 0.0;
        std::modf(top, &whole);
        top = whole;
        break;
      }
      case Op::kToRad:  // FGFunction's x * M_PI / 180 (not x * degtorad: it rounds otherwise)
        top = top * std::numbers::pi / 180.;
        break;
      case Op::kToDeg:
        top = top * 180. / std::numbers::pi;
        break;
      case Op::kNot:
        top = binary(top) ? 0.0 : 1.0;
        break;
      case Op::kJump:
        ip = begin + in.arg;
        break;
      case Op::kJumpIfFalse: {
        const double v = top;
        top = *--sp;
        if (!binary(v)) ip = begin + in.arg;
        break;
      }
      case Op::kJumpIfTrue: {
        const double v = top;
        top = *--sp;
        if (binary(v)) ip = begin + in.arg;
        break;
      }
      case Op::kSwitch: {
        // JSBSim stops on an index below 0 or past the last value; we clamp instead.
        const double index = top + 0.5;
        top = *--sp;
        const double last = static_cast<double>(in.arg - 1);
        const double i = index >= 0.0 ? (index <= last ? std::floor(index) : last) : 0.0;
        ip += static_cast<std::size_t>(i);
        break;
      }
      case Op::kInterp1d: {
        // Spill the top next to the other arguments so that they are contiguous.
        *sp = top;
        const std::size_t n = in.arg;
        sp -= n - 1;
        top = interpolate1d(sp, n);
        break;
      }
    }
  }
  return sp > stack ? top : 0.0;
}

// Compiles one XML expression tree into a Function's tape.
class FunctionCompiler {
 public:
  static constexpr int kMaxNesting = 200;

  FunctionCompiler(Function& f, const XmlDocument& doc, PropertyCatalog& catalog,
                   LoadReport& report, std::string_view prefix)
      : f_(f), doc_(doc), catalog_(catalog), report_(report), prefix_(prefix) {}

  // Compiles `el` so that it leaves one value on the stack. False if it reported an error.
  bool expression(pugi::xml_node el, int nesting) {
    if (nesting > kMaxNesting) {
      report_.error(doc_.where(el),
                    "function nesting deeper than " + std::to_string(kMaxNesting) + " levels");
      return false;
    }
    const std::string_view name = el.name();
    const std::size_t start = f_.code_.size();
    const int depth_at_start = depth_;
    bool ok = true;
    if (name == "value" || name == "v") {
      emit(Op::kConst, 0, number(el, doc_, report_), +1);
      return true;
    }
    if (name == "pi") {
      emit(Op::kConst, 0, std::numbers::pi, +1);
      return true;
    }
    if (name == "property" || name == "p") {
      if (el.attribute("apply")) {
        report_.error(doc_.where(el), "<property apply=...> (template functions) not supported");
        emit(Op::kConst, 0, 0.0, +1);
        return false;
      }
      const PropertyRef ref =
          parse_property_ref(trimmed_text(el), prefix_, catalog_, doc_.where(el), report_);
      emit(Op::kProp, ref.id, ref.sign, +1);
      return true;
    }
    if (name == "table" || name == "t") {
      std::optional<Table> t = Table::compile(el, doc_, catalog_, report_, prefix_);
      if (!t) {
        emit(Op::kConst, 0, 0.0, +1);
        return false;
      }
      if (t->internal()) {
        report_.error(doc_.where(el), "an internal table cannot be used inside a function");
        emit(Op::kConst, 0, 0.0, +1);
        return false;
      }
      const std::optional<PropertyId> out = t->output();
      f_.tables_.push_back(std::move(*t));
      emit(Op::kTable, static_cast<std::uint32_t>(f_.tables_.size() - 1), 0.0, +1);
      if (out) emit(Op::kStore, *out, 0.0, 0);
      return true;
    }

    const std::vector<pugi::xml_node> args = arguments(el);
    const int n = static_cast<int>(args.size());

    if (name == "sum" || name == "product" || name == "difference" || name == "min" ||
        name == "max" || name == "avg") {
      if (n == 0) return arity_error(el, "at least 1");
      if (n == 1) {
        report_.warning(doc_.where(el),
                        str_cat({"<", name, "> has only one argument, which makes it a no-op"}));
        return expression(args[0], nesting + 1);
      }
      Op op = Op::kAdd;
      if (name == "product") op = Op::kMul;
      if (name == "difference") op = Op::kSub;
      if (name == "min") op = Op::kMin;
      if (name == "max") op = Op::kMax;
      ok = expression(args[0], nesting + 1);
      for (int i = 1; i < n; ++i) {
        const std::size_t arg_start = f_.code_.size();
        ok = expression(args[static_cast<std::size_t>(i)], nesting + 1) && ok;
        if (!fuse(arg_start, op)) emit(op, 0, 0.0, -1);
      }
      if (name == "avg") emit(Op::kDivConst, 0, static_cast<double>(n), 0);
    } else if (name == "and" || name == "or") {
      if (n < 2) return arity_error(el, "at least 2");
      const bool is_and = name == "and";
      std::vector<std::size_t> exits;
      for (const pugi::xml_node a : args) {
        ok = expression(a, nesting + 1) && ok;
        exits.push_back(emit(is_and ? Op::kJumpIfFalse : Op::kJumpIfTrue, 0, 0.0, -1));
      }
      emit(Op::kConst, 0, is_and ? 1.0 : 0.0, +1);
      const std::size_t skip = emit(Op::kJump, 0, 0.0, 0);
      depth_ -= 1;  // the other path pushes its own constant
      for (std::size_t e : exits) patch(e);
      emit(Op::kConst, 0, is_and ? 0.0 : 1.0, +1);
      patch(skip);
    } else if (name == "ifthen") {
      if (n != 3) return arity_error(el, "exactly 3");
      ok = expression(args[0], nesting + 1);
      const std::size_t to_else = emit(Op::kJumpIfFalse, 0, 0.0, -1);
      ok = expression(args[1], nesting + 1) && ok;
      const std::size_t to_end = emit(Op::kJump, 0, 0.0, 0);
      depth_ -= 1;
      patch(to_else);
      ok = expression(args[2], nesting + 1) && ok;
      patch(to_end);
    } else if (name == "switch") {
      if (n < 2) return arity_error(el, "at least 2");
      ok = expression(args[0], nesting + 1);
      emit(Op::kSwitch, static_cast<std::uint32_t>(n - 1), 0.0, -1);
      std::vector<std::size_t> table;
      for (int i = 1; i < n; ++i) table.push_back(emit(Op::kJump, 0, 0.0, 0));
      std::vector<std::size_t> exits;
      for (int i = 1; i < n; ++i) {
        patch(table[static_cast<std::size_t>(i - 1)]);
        ok = expression(args[static_cast<std::size_t>(i)], nesting + 1) && ok;
        exits.push_back(emit(Op::kJump, 0, 0.0, 0));
        if (i + 1 < n) depth_ -= 1;
      }
      for (std::size_t e : exits) patch(e);
    } else if (name == "interpolate1d") {
      if (n < 5 || n % 2 == 0) return arity_error(el, "an odd number, at least 5,");
      for (const pugi::xml_node a : args) ok = expression(a, nesting + 1) && ok;
      emit(Op::kInterp1d, static_cast<std::uint32_t>(n), 0.0, 1 - n);
    } else if (name == "random" || name == "urandom") {
      if (n != 0) return arity_error(el, "no");
      const bool normal = name == "random";
      const double a = attribute_number(el, normal ? "mean" : "lower", normal ? 0.0 : -1.0);
      const double b = attribute_number(el, normal ? "stddev" : "upper", 1.0);
      const double mean = normal ? a : 0.5 * (a + b);
      report_.warning(doc_.where(el),
                      str_cat({"<", name, "> is not random in aerie: it is replaced by its mean ",
                               std::to_string(mean)}));
      emit(Op::kConst, 0, mean, +1);
      return true;
    } else if (const auto it = fixed_ops().find(name); it != fixed_ops().end()) {
      const OpInfo info = it->second;
      if (n < info.min_args || (info.max_args >= 0 && n > info.max_args)) {
        return arity_error(el, info.min_args == 1 ? "exactly 1" : "exactly 2");
      }
      for (const pugi::xml_node a : args) ok = expression(a, nesting + 1) && ok;
      emit(info.op, 0, 0.0, 1 - n);
    } else {
      report_.error(doc_.where(el), str_cat({"unknown function element <", name, ">"}));
      emit(Op::kConst, 0, 0.0, +1);
      return false;
    }
    if (!ok) {
      // Keep a well-formed program even after an error: the whole sub-tree becomes 0.
      f_.code_.resize(start);
      depth_ = depth_at_start;
      emit(Op::kConst, 0, 0.0, +1);
      return false;
    }
    fold_constants(start, depth_at_start);
    return true;
  }

  // The operand elements of an operation (<description> and comments skipped).
  static std::vector<pugi::xml_node> arguments(pugi::xml_node el) {
    std::vector<pugi::xml_node> out;
    for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling()) {
      if (c.type() == pugi::node_element && std::string_view(c.name()) != "description") {
        out.push_back(c);
      }
    }
    return out;
  }

  // A numeric attribute (random's mean=, lower=, ...): `fallback` when absent; a value that is not
  // a finite number is an error at the element and gives the fallback.
  double attribute_number(pugi::xml_node el, const char* name, double fallback) {
    const pugi::xml_attribute a = el.attribute(name);
    if (!a) return fallback;
    double v = 0.0;
    if (parse_number_text(trim_blanks(a.value()), v) == NumberText::kFinite) return v;
    report_.error(doc_.where(el), str_cat({name, "=\"", a.value(), "\" is not a finite number"}));
    return fallback;
  }

  bool arity_error(pugi::xml_node el, const char* expected) {
    report_.error(doc_.where(el),
                  str_cat({"<", el.name(), "> takes ", expected, " argument(s), found ",
                           std::to_string(arguments(el).size())}));
    emit(Op::kConst, 0, 0.0, +1);
    return false;
  }

  std::size_t emit(Op op, std::uint32_t arg, double value, int stack_effect) {
    f_.code_.push_back({op, arg, value});
    depth_ += stack_effect;
    f_.max_depth_ = std::max(f_.max_depth_, depth_);
    return f_.code_.size() - 1;
  }

  // When the operand just compiled is one push of a property or constant, turns it and the
  // binary op into one fused instruction. Jumps already patched point at or before arg_start,
  // where the fused instruction now does the push and the op together.
  bool fuse(std::size_t arg_start, Op op) {
    if (f_.code_.size() != arg_start + 1) return false;
    Function::Instr& in = f_.code_[arg_start];
    if (in.op == Op::kTable && (op == Op::kMul || op == Op::kAdd)) {
      in.op = op == Op::kMul ? Op::kMulTable : Op::kAddTable;
      depth_ -= 1;
      return true;
    }
    const bool prop = in.op == Op::kProp;
    if (!prop && in.op != Op::kConst) return false;
    switch (op) {
      case Op::kAdd:
        in.op = prop ? Op::kAddProp : Op::kAddConst;
        break;
      case Op::kSub:
        in.op = prop ? Op::kSubProp : Op::kSubConst;
        break;
      case Op::kMul:
        in.op = prop ? Op::kMulProp : Op::kMulConst;
        break;
      default:
        return false;
    }
    depth_ -= 1;
    return true;
  }

  void patch(std::size_t jump) { f_.code_[jump].arg = static_cast<std::uint32_t>(f_.code_.size()); }

  // A sub-tree that reads nothing is replaced by its value, as JSBSim does.
  void fold_constants(std::size_t start, int depth_at_start) {
    if (f_.code_.size() - start <= 1) return;
    for (std::size_t i = start; i < f_.code_.size(); ++i) {
      if (reads_state(f_.code_[i].op)) return;
    }
    const double v = f_.run_range(start, nullptr, nullptr);
    f_.code_.resize(start);
    depth_ = depth_at_start;
    emit(Op::kConst, 0, v, +1);
  }

  int depth_ = 0;

 private:
  Function& f_;
  const XmlDocument& doc_;
  PropertyCatalog& catalog_;
  LoadReport& report_;
  std::string_view prefix_;
};

namespace {

// Name of the property a <function name=...> defines (FGFunction::CreateOutputNode).
std::string output_name(std::string_view name, std::string_view prefix) {
  std::string n(name);
  if (!prefix.empty()) {
    if (is_index_prefix(prefix)) {
      for (auto pos = n.find('#'); pos != std::string::npos; pos = n.find('#', pos)) {
        n.replace(pos, 1, prefix);
        pos += prefix.size();
      }
    } else {
      n = std::string(prefix) + "/" + n;
    }
  }
  return PropertyCatalog::make_property_name(n, false);
}

}  // namespace

Function Function::compile(pugi::xml_node function_element, const XmlDocument& doc,
                           PropertyCatalog& catalog, LoadReport& report, std::string_view prefix) {
  Function f;
  FunctionCompiler c(f, doc, catalog, report, prefix);
  const std::vector<pugi::xml_node> args = FunctionCompiler::arguments(function_element);
  if (args.size() != 1) {
    report.error(
        doc.where(function_element),
        str_cat({"<", function_element.name(), "> must hold exactly one expression element, found ",
                 std::to_string(args.size())}));
    c.emit(Op::kConst, 0, 0.0, +1);
  } else {
    c.expression(args[0], 0);
  }
  if (f.max_depth_ > kMaxStack) {
    report.error(doc.where(function_element),
                 "function needs an evaluation stack deeper than " + std::to_string(kMaxStack));
    f.code_.assign(1, {Op::kConst, 0, 0.0});
    f.tables_.clear();
    f.max_depth_ = 1;
  }
  f.fuse_products();
  if (function_element.attribute("copyto")) {
    report.error(doc.where(function_element), "copyto= is not supported");
  }
  if (const char* name = function_element.attribute("name").value(); *name != '\0') {
    f.output_ = catalog.intern(output_name(name, prefix));
    catalog.note_written(*f.output_, doc.where(function_element));
  }
  return f;
}

Function Function::compile_expression(pugi::xml_node expression_element, const XmlDocument& doc,
                                      PropertyCatalog& catalog, LoadReport& report,
                                      std::string_view prefix) {
  Function f;
  FunctionCompiler c(f, doc, catalog, report, prefix);
  c.expression(expression_element, 0);
  if (f.max_depth_ > kMaxStack) {
    report.error(doc.where(expression_element),
                 "expression needs an evaluation stack deeper than " + std::to_string(kMaxStack));
    f.code_.assign(1, {Op::kConst, 0, 0.0});
    f.tables_.clear();
    f.max_depth_ = 1;
  }
  f.fuse_products();
  return f;
}

Function Function::compile_table(pugi::xml_node table_element, const XmlDocument& doc,
                                 PropertyCatalog& catalog, LoadReport& report,
                                 std::string_view prefix) {
  Function f = compile_expression(table_element, doc, catalog, report, prefix);
  // A named table defines its property: move the store into output() so eval_and_store writes it.
  if (f.code_.size() == 2 && f.code_[1].op == Op::kStore) {
    f.output_ = f.code_[1].arg;
    f.code_.pop_back();
  }
  return f;
}

Function Function::constant(double value) {
  Function f;
  f.code_.push_back({Op::kConst, 0, value});
  f.max_depth_ = 1;
  return f;
}

Function Function::property(PropertyId id, bool negate) {
  Function f;
  f.code_.push_back({Op::kProp, id, negate ? -1.0 : 1.0});
  f.max_depth_ = 1;
  return f;
}

bool Function::is_constant() const {
  return std::none_of(code_.begin(), code_.end(), [](const Instr& i) { return reads_state(i.op); });
}

std::vector<PropertyId> Function::inputs() const {
  std::vector<PropertyId> out;
  for (const Instr& i : code_) {
    if (i.op == Op::kProp || i.op == Op::kAddProp || i.op == Op::kSubProp || i.op == Op::kMulProp) {
      out.push_back(i.arg);
    }
    if (i.op == Op::kTable || i.op == Op::kAddTable || i.op == Op::kMulTable) {
      tables_[i.arg].append_inputs(out);
    }
    if (i.op == Op::kAddStoredProductTable) tables_[runs_[i.arg - 2]].append_inputs(out);
    if (is_product(i.op)) {
      const auto first = runs_.begin() + i.arg + 1;
      out.insert(out.end(), first, first + runs_[i.arg]);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Function Function::concatenate(std::span<const Function> functions) {
  Function list;
  if (functions.empty()) return list;          // evaluates to 0 at once
  list.code_.push_back({Op::kConst, 0, 0.0});  // the sum
  list.max_depth_ = 1;
  for (const Function& f : functions) {
    if (f.code_.empty()) {
      list.code_.push_back({Op::kAddConst, 0, 0.0});  // eval_and_store's 0
      continue;
    }
    if (f.output_ && f.code_.size() == 1 && f.code_[0].op == Op::kPushProductConst) {
      const std::uint32_t* run = f.runs_.data() + f.code_[0].arg;
      list.runs_.push_back(*f.output_);
      const auto at = static_cast<std::uint32_t>(list.runs_.size());
      list.runs_.insert(list.runs_.end(), run, run + 1 + *run);
      list.code_.push_back({Op::kAddStoredProductConst, at, f.code_[0].value});
      list.max_depth_ = std::max(list.max_depth_, 2);
      continue;
    }
    if (f.output_ && f.code_.size() == 2 && f.code_[0].op == Op::kPushProduct &&
        f.code_[1].op == Op::kMulTable) {
      const std::uint32_t* run = f.runs_.data() + f.code_[0].arg;
      list.runs_.push_back(static_cast<std::uint32_t>(list.tables_.size()));
      list.tables_.push_back(f.tables_[f.code_[1].arg]);
      list.runs_.push_back(*f.output_);
      const auto at = static_cast<std::uint32_t>(list.runs_.size());
      list.runs_.insert(list.runs_.end(), run, run + 1 + *run);
      list.code_.push_back({Op::kAddStoredProductTable, at, 0.0});
      list.max_depth_ = std::max(list.max_depth_, 2);
      continue;
    }
    // Relocate the function's jumps, tables and product runs into the list's arrays.
    const auto code_base = static_cast<std::uint32_t>(list.code_.size());
    const auto table_base = static_cast<std::uint32_t>(list.tables_.size());
    const auto run_base = static_cast<std::uint32_t>(list.runs_.size());
    list.runs_.insert(list.runs_.end(), f.runs_.begin(), f.runs_.end());
    for (Instr in : f.code_) {
      if (is_jump(in.op)) in.arg += code_base;
      if (is_table(in.op)) in.arg += table_base;
      if (is_product(in.op)) in.arg += run_base;
      if (in.op == Op::kAddStoredProductTable) list.runs_[in.arg - 2] += table_base;
      list.code_.push_back(in);
    }
    list.tables_.insert(list.tables_.end(), f.tables_.begin(), f.tables_.end());
    if (f.output_) {
      list.code_.push_back({Op::kStoreAdd, *f.output_, 0.0});
    } else {
      list.code_.push_back({Op::kAdd, 0, 0.0});
    }
    list.max_depth_ = std::max(list.max_depth_, 1 + f.max_depth_);
  }
  return list;
}

void Function::fuse_products() {
  // An instruction may join the run before it only if no jump lands on it.
  std::vector<bool> target(code_.size() + 1, false);
  for (const Instr& in : code_) {
    if (is_jump(in.op)) target[in.arg] = true;
  }
  const auto unsigned_prop = [](const Instr& in, Op op) { return in.op == op && in.value == 1.0; };
  std::vector<Instr> out;
  std::vector<std::uint32_t> new_index(code_.size() + 1);
  for (std::size_t i = 0; i < code_.size();) {
    new_index[i] = static_cast<std::uint32_t>(out.size());
    const bool push = unsigned_prop(code_[i], Op::kProp);
    std::size_t j = i;
    if (push || unsigned_prop(code_[i], Op::kMulProp)) {
      ++j;
      while (j < code_.size() && !target[j] && unsigned_prop(code_[j], Op::kMulProp)) ++j;
    }
    // Worth it from two factors on (a lone kMulProp is already one dispatch).
    if (j - i >= 2) {
      const auto run = static_cast<std::uint32_t>(runs_.size());
      runs_.push_back(static_cast<std::uint32_t>(j - i));
      for (std::size_t k = i; k < j; ++k) {
        runs_.push_back(code_[k].arg);
        new_index[k] = static_cast<std::uint32_t>(out.size());
      }
      if (j < code_.size() && !target[j] && code_[j].op == Op::kMulConst) {
        out.push_back({push ? Op::kPushProductConst : Op::kMulProductConst, run, code_[j].value});
        new_index[j] = static_cast<std::uint32_t>(out.size() - 1);
        ++j;
      } else {
        out.push_back({push ? Op::kPushProduct : Op::kMulProduct, run, 0.0});
      }
      i = j;
    } else {
      out.push_back(code_[i]);
      ++i;
    }
  }
  new_index[code_.size()] = static_cast<std::uint32_t>(out.size());
  for (Instr& in : out) {
    if (is_jump(in.op)) in.arg = new_index[in.arg];
  }
  code_ = std::move(out);
}

std::optional<CoefficientSums> CoefficientSums::build(std::span<const Function* const> lists) {
  CoefficientSums sums;
  sums.lists_ = lists.size();
  std::map<std::pair<std::uint32_t, PropertyId>, std::uint32_t> children;
  std::vector<PropertyId> outputs;
  for (std::size_t l = 0; l < lists.size(); ++l) {
    const Function& f = *lists[l];
    if (f.code_.empty()) continue;  // no functions: the sum is 0
    // concatenate() begins with the sum's 0, then one instruction per function.
    if (f.code_[0].op != Op::kConst || f.code_[0].value != 0.0) return std::nullopt;
    for (std::size_t i = 1; i < f.code_.size(); ++i) {
      const Function::Instr& in = f.code_[i];
      Term t;
      if (in.op == Op::kAddStoredProductConst) {
        t.value = in.value;
      } else if (in.op == Op::kAddStoredProductTable) {
        t.table = static_cast<std::int32_t>(sums.tables_.size());
        sums.tables_.push_back(f.tables_[f.runs_[in.arg - 2]]);
      } else {
        return std::nullopt;
      }
      t.output = f.runs_[in.arg - 1];
      outputs.push_back(t.output);
      const std::uint32_t* run = f.runs_.data() + in.arg;
      std::uint32_t node = kRoot;
      for (std::uint32_t k = 1; k <= run[0]; ++k) {
        const auto [it, added] =
            children.try_emplace({node, run[k]}, static_cast<std::uint32_t>(sums.nodes_.size()));
        if (added) sums.nodes_.push_back({node, run[k]});
        node = it->second;
      }
      t.node = node;
      sums.terms_.push_back(t);
    }
    if (f.code_.size() > 1) sums.terms_.back().ends_list = static_cast<std::uint32_t>(l + 1);
  }
  if (sums.nodes_.size() > kMaxProducts) return std::nullopt;
  // Roots first (they need no parent), the others after them in the order they were made (a
  // parent is always made before its children): eval() then needs no test per product.
  std::vector<std::uint32_t> order;
  for (std::uint32_t i = 0; i < sums.nodes_.size(); ++i) {
    if (sums.nodes_[i].parent == kRoot) order.push_back(i);
  }
  sums.roots_ = order.size();
  for (std::uint32_t i = 0; i < sums.nodes_.size(); ++i) {
    if (sums.nodes_[i].parent != kRoot) order.push_back(i);
  }
  std::vector<std::uint32_t> position(order.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) position[order[i]] = i;
  std::vector<Node> sorted;
  for (const std::uint32_t i : order) {
    Node n = sums.nodes_[i];
    if (n.parent != kRoot) n.parent = position[n.parent];
    sorted.push_back(n);
  }
  sums.nodes_ = std::move(sorted);
  for (Term& t : sums.terms_) t.node = position[t.node];
  // The products are computed before any term is stored: none may read a term's output.
  std::sort(outputs.begin(), outputs.end());
  for (const Node& n : sums.nodes_) {
    if (std::binary_search(outputs.begin(), outputs.end(), n.slot)) return std::nullopt;
  }
  return sums;
}

void CoefficientSums::eval(double* props, double* sums) const {
  double product[kMaxProducts];
  const Node* const nodes = nodes_.data();
  const std::size_t n = nodes_.size();
  for (std::size_t i = 0; i < roots_; ++i) product[i] = props[nodes[i].slot];
#pragma GCC unroll 4
  for (std::size_t i = roots_; i < n; ++i) {
    product[i] = product[nodes[i].parent] * props[nodes[i].slot];
  }
  const Table* const tables = tables_.data();
  // One pass over the terms of every list, each list's sum stored after its last term (a list
  // without terms sums to 0).
  for (std::size_t l = 0; l < lists_; ++l) sums[l] = 0.0;
  double sum = 0.0;  // concatenate()'s running sum: 0, plus each value in order
#pragma GCC unroll 4
  for (const Term& t : terms_) {
    const double run = product[t.node];
    const double v = t.table < 0 ? run * t.value : run * tables[t.table].eval(props);
    props[t.output] = v;
    sum = sum + v;
    if (t.ends_list != 0) {
      sums[t.ends_list - 1] = sum;
      sum = 0.0;
    }
  }
}

double Function::eval(const double* props) const {
  if (code_.empty()) return 0.0;
  return run_range(0, props, nullptr);
}

double Function::eval_and_store(double* props) const {
  if (code_.empty()) return 0.0;
  const double v = run_range(0, props, props);
  if (output_) props[*output_] = v;
  return v;
}

}  // namespace aerie::fdm
