#pragma once
// Compiled JSBSim lookup tables (FGTable): 1, 2 or 3 independent variables, linear interpolation
// between breakpoints, clamped at the ends (never extrapolated). A table either reads its lookup
// keys from property slots (<independentVar lookup="row|column|table">, a leading '-' negates)
// or, with type="internal", is looked up with explicit keys by its owner (a propeller's
// C_THRUST(J), for instance). Lookups never allocate and never throw.

#include <array>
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
  [[nodiscard]] double eval(const double* props) const;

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
  double lookup_rows(double key) const;  // 1-D over the rows (one value per row)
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
