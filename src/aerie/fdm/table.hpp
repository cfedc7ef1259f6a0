#pragma once
// Compiled JSBSim lookup tables (FGTable): 1, 2 or 3 independent variables, linear interpolation
// between breakpoints, clamped at the ends (never extrapolated). A table either reads its lookup
// keys from property slots (<independentVar lookup="row|column|table">, a leading '-' negates)
// or, with type="internal", is looked up with explicit keys by its owner (a propeller's
// C_THRUST(J), for instance). Lookups never allocate and never throw.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "aerie/fdm/property.hpp"
#include "aerie/fdm/xml.hpp"

namespace aerie::fdm {

class Table final {
 public:
  // Compiles a <table> element. Ragged rows, non-monotonic breakpoints, bad numbers, a missing
  // lookup axis or a dimension that does not match the data are errors at file:line; the result
  // is then nullopt. `prefix` replaces '#' in property names when it is a number (engine index),
  // as JSBSim does for engine and thruster files.
  static std::optional<Table> compile(pugi::xml_node table_element, const XmlDocument& doc,
                                      PropertyCatalog& catalog, LoadReport& report,
                                      std::string_view prefix = {});

  // 1, 2 or 3.
  [[nodiscard]] int dimensions() const { return dims_; }
  // True when the table has no lookup properties (type="internal"): use the explicit lookups.
  [[nodiscard]] bool internal() const { return internal_; }
  // The property a name= attribute defines (its value is the table's value), if any.
  [[nodiscard]] std::optional<PropertyId> output() const { return output_; }

  // Lookups with explicit keys (FGTable::GetValue(row[, column[, table]])). A 2-D table with one
  // column is looked up as 1-D; extra keys of a lower-dimension table are ignored.
  [[nodiscard]] double lookup(double row) const;
  [[nodiscard]] double lookup(double row, double column) const;
  [[nodiscard]] double lookup(double row, double column, double table) const;
  // Lookup with keys read from the lookup properties (0 for an internal table's missing keys).
  // Inline for the common 1-D case (most aerodynamic tables), the rest out of line.
  [[nodiscard]] double eval(const double* props) const {
    if (dims_ == 1 && has_var_[0]) return lookup_rows(signs_[0] * props[vars_[0]]);
    return eval_keys(props);
  }

  // Breakpoints and values, for tests and for owners that scan a table (e.g. its maximum).
  [[nodiscard]] std::size_t rows() const { return row_bp_.size(); }
  [[nodiscard]] std::size_t columns() const { return dims_ == 1 ? 1 : col_bp_.size(); }
  [[nodiscard]] double row_breakpoint(std::size_t r) const { return row_bp_[r]; }
  [[nodiscard]] double column_breakpoint(std::size_t c) const { return col_bp_[c]; }
  // 1-D and 2-D: the value at row r, column c.
  [[nodiscard]] double value(std::size_t r, std::size_t c = 0) const {
    return values_[r * columns() + c];
  }
  // The smallest / largest value in the table (all slices of a 3-D table).
  [[nodiscard]] double min_value() const;
  [[nodiscard]] double max_value() const;
  // The property slots the table reads (for dependency ordering by the loader).
  void append_inputs(std::vector<PropertyId>& out) const;

 private:
  friend class TableParser;
  // 1-D over the rows (one value per row). FGTable::GetValue(key): clamp at the ends, else the
  // first breakpoint at or above the key.
  double lookup_rows(double key) const {
    const std::size_t n = row_bp_.size();
    const double* const bp = row_bp_.data();
    const double* const v = values_.data();
    if (n == 1 || key <= bp[0]) return v[0];
    if (key >= bp[n - 1]) return v[n - 1];
    std::size_t r = 1;
    while (r < n - 1 && bp[r] < key) ++r;
    const double x0 = bp[r - 1];
    const double factor = (key - x0) / (bp[r] - x0);
    const double y0 = v[r - 1];
    return factor * (v[r] - y0) + y0;
  }
  [[nodiscard]] double eval_keys(const double* props) const;
  double lookup2(double row, double column) const;

  int dims_ = 1;
  bool internal_ = false;
  std::vector<double> row_bp_;  // rows (1-D, 2-D) or slice breakpoints (3-D)
  std::vector<double> col_bp_;  // 2-D columns
  std::vector<double> values_;  // row-major, rows x columns
  std::vector<Table> slices_;   // 3-D: one 2-D table per slice breakpoint
  std::array<PropertyId, 3> vars_{};
  std::array<double, 3> signs_{1.0, 1.0, 1.0};
  std::array<bool, 3> has_var_{};
  std::optional<PropertyId> output_;
};

}  // namespace aerie::fdm
