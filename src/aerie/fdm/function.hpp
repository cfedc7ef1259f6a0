#pragma once
// Compiled JSBSim functions and tables. A <function> tree (or a bare <table>) is compiled at load
// time into a flat program: a tape of opcodes evaluated over a small fixed-size stack, with
// properties already resolved to slots of the per-aircraft array. Evaluation never allocates,
// never throws and does no string work, so one compiled Function is shared by every aircraft.
//
// Supported elements (JSBSim FGFunction semantics): product, sum, difference, quotient, pow, exp,
// log2, ln, log10, abs, sign, sin, cos, tan, asin, acos, atan, atan2, min, max, avg, fraction,
// mod, floor, ceil, integer, lt, le, gt, ge, eq, nq, and, or, not, ifthen, switch,
// interpolate1d, sqrt, toradians, todegrees, fmod, table/t (1, 2 or 3 independent variables),
// property/p (a leading '-' negates), value/v, pi, and <description> (ignored). random and
// urandom need per-aircraft random state, which a shared const program has not: they are
// replaced by their mean with a warning (docs/fdm-format.md). Anything else is a LoadReport
// error naming file:line and the element. Sub-trees of constants are folded at load time.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "aerie/fdm/property.hpp"
#include "aerie/fdm/table.hpp"
#include "aerie/fdm/xml.hpp"

namespace aerie::fdm {

class Function final {
 public:
  // The deepest evaluation stack a compiled function may need; deeper trees are a load error.
  static constexpr int kMaxStack = 128;
  // concatenate() keeps its running sum below the functions' values: one more slot.
  static constexpr int kMaxConcatenatedStack = kMaxStack + 1;

  // An empty function: evaluates to 0 and has no output.
  Function() = default;

  // Compiles a <function> element (its single child is the expression; <description> ignored).
  // With a name= attribute the function also defines that property: output() is its slot. On
  // error the report says why and the result evaluates to 0.
  // `prefix` is JSBSim's: a number replaces '#' in names (engine index); other text is put in
  // front of the function's name ("prefix/name").
  static Function compile(pugi::xml_node function_element, const XmlDocument& doc,
                          PropertyCatalog& catalog, LoadReport& report,
                          std::string_view prefix = {});
  // Compiles a bare <table> element (e.g. a propeller's C_THRUST table, or an FCS scheduled_gain
  // table). A name= attribute defines an output property as for functions.
  static Function compile_table(pugi::xml_node table_element, const XmlDocument& doc,
                                PropertyCatalog& catalog, LoadReport& report,
                                std::string_view prefix = {});
  // Compiles any single expression element (<product>, <table>, <property>, <value>, ...), with
  // no output property: the building block the FCS uses for component inputs.
  static Function compile_expression(pugi::xml_node expression_element, const XmlDocument& doc,
                                     PropertyCatalog& catalog, LoadReport& report,
                                     std::string_view prefix = {});

  // One program that does what a loop of eval_and_store over `functions` does: each function
  // evaluated in order, its output stored, and the values summed (0 plus each value, in order).
  // eval_and_store() of the result returns the sum; it has no output() of its own. A step evaluates
  // its aerodynamic axes this way: one run of the interpreter instead of one per (small) function.
  static Function concatenate(std::span<const Function> functions);

  // Small programs built directly, without XML.
  static Function constant(double value);
  static Function property(PropertyId id, bool negate = false);

  // The value for the given per-aircraft property array.
  [[nodiscard]] double eval(const double* props) const;
  // eval(), and the value written to output() if there is one. Returns the value.
  double eval_and_store(double* props) const;

  [[nodiscard]] std::optional<PropertyId> output() const { return output_; }
  [[nodiscard]] bool empty() const { return code_.empty(); }
  // True if the program reads no property (it is a constant).
  [[nodiscard]] bool is_constant() const;
  // Size of the compiled program (for tests and benchmarks).
  [[nodiscard]] std::size_t program_size() const { return code_.size(); }
  [[nodiscard]] int stack_depth() const { return max_depth_; }

  // The property slots the program reads (load-time; lets the loader order functions so that
  // each one is evaluated after the functions whose outputs it reads).
  [[nodiscard]] std::vector<PropertyId> inputs() const;

  // Opcodes of the tape; public only so the compiler in function.cpp can name them.
  enum class Op : std::uint8_t;
  struct Instr {
    Op op;
    std::uint32_t arg;  // slot, jump target, table index or argument count
    double value;       // constant operand (value, sign of a property, ...)
  };

 private:
  friend class FunctionCompiler;
  friend class CoefficientSums;
  // Runs the tape from instruction `pc`; named tables inside store to `store` when not null.
  double run_range(std::size_t pc, const double* props, double* store) const;
  // Load-time peephole: runs of unsigned property factors become one instruction.
  void fuse_products();

  std::vector<Instr> code_;
  std::vector<Table> tables_;
  std::vector<std::uint32_t> runs_;  // product runs: count, then that many property slots
  std::optional<PropertyId> output_;
  int max_depth_ = 0;
};

// Several lists made by Function::concatenate, evaluated together in one pass that gives the
// same bits as eval_and_store() of each in turn: a step's aerodynamic axes, when every function
// is a product of properties times a constant or a table (an aerodynamic coefficient). Those
// products mostly begin alike (qbar * S, qbar * S * b, ...); the pass computes each distinct
// leading product once, with the same multiplications in the same order, and the terms and sums
// in their original order, so nothing but repeated work changes.
class CoefficientSums final {
 public:
  // The most distinct leading products a pass keeps (on its stack).
  static constexpr std::size_t kMaxProducts = 256;

  // nullopt when a list holds anything else, or a product reads a property that one of the
  // functions writes (then its value would depend on the order): evaluate the lists one by one.
  static std::optional<CoefficientSums> build(std::span<const Function* const> lists);

  // sums[i] = lists[i].eval_and_store(props), for every list in order (the outputs stored).
  void eval(double* props, double* sums) const;
  [[nodiscard]] std::size_t lists() const { return lists_; }
  [[nodiscard]] std::size_t products() const { return nodes_.size(); }
  [[nodiscard]] std::size_t terms() const { return terms_.size(); }

 private:
  static constexpr std::uint32_t kRoot = 0xffffffffU;
  struct Node {
    std::uint32_t parent = kRoot;  // the leading product this one extends, or none
    PropertyId slot = 0;           // value = parent's value * props[slot] (props[slot] at the root)
  };
  struct Term {
    std::uint32_t node = 0;  // the product of the term's properties
    PropertyId output = 0;
    std::int32_t table = -1;  // times tables_[table], or (when -1) times value
    // 1 + the list whose last term this is (its sum is then complete), else 0.
    std::uint32_t ends_list = 0;
    double value = 0.0;
  };
  std::vector<Node> nodes_;  // the leading products at the root first, then the rest in order
  std::size_t roots_ = 0;
  std::vector<Term> terms_;
  // The terms of every list, in list order; a list's sum is 0 plus its terms' values in order.
  std::vector<Table> tables_;
  std::size_t lists_ = 0;
};

}  // namespace aerie::fdm
