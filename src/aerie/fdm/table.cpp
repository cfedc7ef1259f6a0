#include "aerie/fdm/table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace aerie::fdm {

namespace {

double constrain(double lo, double x, double hi) {
  // JSBSim's Constrain(): NaN passes through unchanged.
  if (x < lo) return lo;
  if (x > hi) return hi;
  return x;
}

struct DataLine {
  int line = 0;  // 1-based line in the file
  std::vector<double> numbers;
};

}  // namespace

// Reads <tableData> text and builds tables; all diagnostics name the table's file and line.
class TableParser {
 public:
  TableParser(const XmlDocument& doc, PropertyCatalog& catalog, LoadReport& report,
              std::string_view prefix)
      : doc_(doc), catalog_(catalog), report_(report), prefix_(prefix) {}

  std::optional<Table> parse(pugi::xml_node el) {
    Table t;
    bool ok = true;
    const std::string type = el.attribute("type").value();
    if (type == "internal") {
      t.internal_ = true;
    } else if (!type.empty()) {
      report_.error(doc_.where(el), "unknown table type \"" + type + "\"");
      ok = false;
    }
    int declared = 0;
    for (pugi::xml_node iv = el.child("independentVar"); iv;
         iv = iv.next_sibling("independentVar")) {
      if (t.internal_) {
        report_.warning(doc_.where(iv),
                        "table is type=\"internal\" but has independentVar: internal ignored");
        t.internal_ = false;
      }
      const std::string lookup = iv.attribute("lookup").value();
      int axis = 0;
      if (lookup.empty() || lookup == "row") {
        axis = 0;
      } else if (lookup == "column") {
        axis = 1;
      } else if (lookup == "table") {
        axis = 2;
      } else {
        report_.error(doc_.where(iv), "lookup axis \"" + lookup + "\" not understood");
        ok = false;
        continue;
      }
      const auto a = static_cast<std::size_t>(axis);
      if (t.has_var_[a]) {
        report_.error(doc_.where(iv), "duplicate lookup axis \"" + lookup + "\"");
        ok = false;
        continue;
      }
      const PropertyRef ref =
          parse_property_ref(trimmed_text(iv), prefix_, catalog_, doc_.where(iv), report_);
      t.vars_[a] = ref.id;
      t.signs_[a] = ref.sign;
      t.has_var_[a] = true;
      declared = std::max(declared, axis + 1);
    }
    if (declared == 0 && !t.internal_) {
      report_.error(doc_.where(el), "table has no independentVar and is not type=\"internal\"");
      ok = false;
    }

    std::vector<pugi::xml_node> data;
    for (pugi::xml_node d = el.child("tableData"); d; d = d.next_sibling("tableData")) {
      data.push_back(d);
    }
    for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      const std::string_view n = c.name();
      if (n != "tableData" && n != "independentVar" && n != "description") {
        report_.error(doc_.where(c), str_cat({"unexpected element <", n, "> in <table>"}));
        ok = false;
      }
    }
    if (data.empty()) {
      report_.error(doc_.where(el), "table has no <tableData>");
      return std::nullopt;
    }
    if (data.size() == 1) {
      ok = parse_leaf(data[0], t) && ok;
    } else {
      t.dims_ = 3;
      for (pugi::xml_node d : data) {
        const pugi::xml_attribute bp = d.attribute("breakPoint");
        std::optional<double> key;
        if (bp) key = parse(bp.value());
        if (!key) {
          report_.error(doc_.where(d), "<tableData> of a 3-D table needs a numeric breakPoint");
          ok = false;
          continue;
        }
        Table slice;
        if (!parse_leaf(d, slice)) {
          ok = false;
          continue;
        }
        if (slice.dims_ != 2) {
          report_.error(doc_.where(d), "the slices of a 3-D table must be 2-D tables");
          ok = false;
          continue;
        }
        if (!t.row_bp_.empty() && !(*key > t.row_bp_.back())) {
          report_.error(doc_.where(d), "breakPoint lookup is not monotonically increasing");
          ok = false;
        }
        t.row_bp_.push_back(*key);
        t.slices_.push_back(std::move(slice));
      }
    }
    if (declared != 0 && declared != t.dims_) {
      report_.error(doc_.where(el), std::to_string(declared) +
                                        " lookup axes were declared, but the data is " +
                                        std::to_string(t.dims_) + "-D");
      ok = false;
    }
    if (!t.internal_) {
      for (int axis = 0; axis < t.dims_; ++axis) {
        if (!t.has_var_[static_cast<std::size_t>(axis)]) {
          report_.error(doc_.where(el), std::string("table is missing the lookup axis \"") +
                                            (axis == 0   ? "row"
                                             : axis == 1 ? "column"
                                                         : "table") +
                                            "\"");
          ok = false;
        }
      }
    }
    if (!ok) return std::nullopt;
    if (const char* name = el.attribute("name").value(); *name != '\0' && !t.internal_) {
      std::string n = PropertyCatalog::make_property_name(name, false);
      if (n.find('#') != std::string::npos && is_index_prefix(prefix_)) {
        for (auto pos = n.find('#'); pos != std::string::npos; pos = n.find('#', pos)) {
          n.replace(pos, 1, prefix_);
        }
      }
      t.output_ = catalog_.intern(n);
      catalog_.note_written(*t.output_, doc_.where(el));
    }
    return t;
  }

 private:
  static std::optional<double> parse(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) {
      s.remove_prefix(1);
    }
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) {
      s.remove_suffix(1);
    }
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) {
      return std::nullopt;
    }
    return v;
  }

  // Splits the data into non-blank lines of numbers. False (reported) on a bad number. The text
  // may be broken by comments (<!-- was -1.1 -->), so every text child is read.
  bool read_lines(pugi::xml_node d, std::vector<DataLine>& lines) {
    bool ok = true;
    for (pugi::xml_node t = d.first_child(); t; t = t.next_sibling()) {
      if (t.type() != pugi::node_pcdata && t.type() != pugi::node_cdata) continue;
      ok = read_text(d, t.value(), doc_.line_of(t), lines) && ok;
    }
    return ok;
  }

  bool read_text(pugi::xml_node d, std::string_view text, int line, std::vector<DataLine>& lines) {
    bool ok = true;
    std::size_t pos = 0;
    while (pos <= text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      const std::string_view row = text.substr(pos, end - pos);
      DataLine dl;
      dl.line = line;
      std::size_t i = 0;
      while (i < row.size()) {
        while (i < row.size() && std::isspace(static_cast<unsigned char>(row[i])) != 0) ++i;
        if (i >= row.size()) break;
        std::size_t j = i;
        while (j < row.size() && std::isspace(static_cast<unsigned char>(row[j])) == 0) ++j;
        const std::string_view tok = row.substr(i, j - i);
        if (const auto v = parse(tok)) {
          dl.numbers.push_back(*v);
        } else {
          report_.error(where_line(d, line), str_cat({"bad number \"", tok, "\" in <tableData>"}));
          ok = false;
        }
        i = j;
      }
      // A comment splits one line into two text nodes: join the pieces of the same line.
      if (!dl.numbers.empty()) {
        if (pos == 0 && !lines.empty() && lines.back().line == line) {
          lines.back().numbers.insert(lines.back().numbers.end(), dl.numbers.begin(),
                                      dl.numbers.end());
        } else {
          lines.push_back(std::move(dl));
        }
      }
      ++line;
      pos = end + 1;
    }
    return ok;
  }

  std::string where_line(pugi::xml_node d, int line) const {
    return doc_.file_name() + ":" + std::to_string(line) + ": <" + d.name() + ">";
  }

  // A single <tableData>: 1-D (every line "key value") or 2-D (a header line of n column keys,
  // then rows of a key and n values).
  bool parse_leaf(pugi::xml_node d, Table& t) {
    std::vector<DataLine> lines;
    if (!read_lines(d, lines)) return false;
    if (lines.empty()) {
      report_.error(doc_.where(d), "<tableData> is empty");
      return false;
    }
    const bool two_d = lines.size() >= 2 && lines[1].numbers.size() == lines[0].numbers.size() + 1;
    bool ok = true;
    if (!two_d) {
      t.dims_ = 1;
      for (const DataLine& l : lines) {
        if (l.numbers.size() != 2) {
          report_.error(where_line(d, l.line), "1-D table row needs 2 numbers (key value), found " +
                                                   std::to_string(l.numbers.size()));
          ok = false;
          continue;
        }
        push_row_key(d, l, t, ok);
        t.values_.push_back(l.numbers[1]);
      }
      return ok;
    }
    t.dims_ = 2;
    t.col_bp_ = lines[0].numbers;
    for (std::size_t c = 1; c < t.col_bp_.size(); ++c) {
      if (!(t.col_bp_[c] > t.col_bp_[c - 1])) {
        report_.error(
            where_line(d, lines[0].line),
            "column lookup is not monotonically increasing in column " + std::to_string(c + 1));
        ok = false;
      }
    }
    const std::size_t n = t.col_bp_.size();
    for (std::size_t r = 1; r < lines.size(); ++r) {
      const DataLine& l = lines[r];
      if (l.numbers.size() != n + 1) {
        report_.error(where_line(d, l.line), "2-D table row needs " + std::to_string(n + 1) +
                                                 " numbers (key and " + std::to_string(n) +
                                                 " values), found " +
                                                 std::to_string(l.numbers.size()));
        ok = false;
        continue;
      }
      push_row_key(d, l, t, ok);
      t.values_.insert(t.values_.end(), l.numbers.begin() + 1, l.numbers.end());
    }
    return ok;
  }

  void push_row_key(pugi::xml_node d, const DataLine& l, Table& t, bool& ok) {
    if (!t.row_bp_.empty() && !(l.numbers[0] > t.row_bp_.back())) {
      report_.error(where_line(d, l.line), "row lookup is not monotonically increasing");
      ok = false;
    }
    t.row_bp_.push_back(l.numbers[0]);
  }

  const XmlDocument& doc_;
  PropertyCatalog& catalog_;
  LoadReport& report_;
  std::string_view prefix_;
};

std::optional<Table> Table::compile(pugi::xml_node table_element, const XmlDocument& doc,
                                    PropertyCatalog& catalog, LoadReport& report,
                                    std::string_view prefix) {
  return TableParser(doc, catalog, report, prefix).parse(table_element);
}

double Table::lookup(double key) const {
  if (dims_ == 3) return lookup(key, 0.0, 0.0);
  if (dims_ == 2) return lookup2(key, 0.0);
  return lookup_rows(key);
}

double Table::lookup(double row, double column) const {
  if (dims_ == 1) return lookup(row);
  if (dims_ == 3) return lookup(row, column, 0.0);
  return lookup2(row, column);
}

double Table::lookup2(double row, double column) const {
  const std::size_t nc = col_bp_.size();
  const std::size_t nr = row_bp_.size();
  if (nc == 1) return lookup_rows(row);  // FGTable looks a one-column table up as 1-D
  std::size_t c = 1;
  while (col_bp_[c] < column && c < nc - 1) ++c;
  double x0 = col_bp_[c - 1];
  const double c_factor = constrain(0.0, (column - x0) / (col_bp_[c] - x0), 1.0);
  if (nr == 1) {
    const double y0 = values_[c - 1];
    return c_factor * (values_[c] - y0) + y0;
  }
  std::size_t r = 1;
  while (row_bp_[r] < row && r < nr - 1) ++r;
  x0 = row_bp_[r - 1];
  const double r_factor = constrain(0.0, (row - x0) / (row_bp_[r] - x0), 1.0);
  const double* lo = &values_[(r - 1) * nc];
  const double* hi = &values_[r * nc];
  const double col1 = r_factor * hi[c - 1] + (1.0 - r_factor) * lo[c - 1];
  const double col2 = r_factor * hi[c] + (1.0 - r_factor) * lo[c];
  return c_factor * (col2 - col1) + col1;
}

double Table::lookup(double row, double column, double table) const {
  if (dims_ == 1) return lookup(row);
  if (dims_ == 2) return lookup2(row, column);
  const std::size_t n = row_bp_.size();
  if (n == 1 || table <= row_bp_[0]) return slices_[0].lookup2(row, column);
  if (table >= row_bp_[n - 1]) return slices_[n - 1].lookup2(row, column);
  std::size_t r = 1;
  while (r < n - 1 && row_bp_[r] < table) ++r;
  const double x0 = row_bp_[r - 1];
  const double factor = (table - x0) / (row_bp_[r] - x0);
  const double y0 = slices_[r - 1].lookup2(row, column);
  return factor * (slices_[r].lookup2(row, column) - y0) + y0;
}

double Table::eval_keys(const double* props) const {
  double k[3] = {0.0, 0.0, 0.0};
  for (std::size_t a = 0; a < 3; ++a) {
    if (has_var_[a]) k[a] = signs_[a] * props[vars_[a]];
  }
  switch (dims_) {
    case 1:
      return lookup_rows(k[0]);
    case 2:
      return lookup2(k[0], k[1]);
    default:
      return lookup(k[0], k[1], k[2]);
  }
}

double Table::min_value() const {
  if (dims_ == 3) {
    double m = HUGE_VAL;
    for (const Table& s : slices_) m = std::min(m, s.min_value());
    return m;
  }
  return values_.empty() ? 0.0 : *std::min_element(values_.begin(), values_.end());
}

double Table::max_value() const {
  if (dims_ == 3) {
    double m = -HUGE_VAL;
    for (const Table& s : slices_) m = std::max(m, s.max_value());
    return m;
  }
  return values_.empty() ? 0.0 : *std::max_element(values_.begin(), values_.end());
}

void Table::append_inputs(std::vector<PropertyId>& out) const {
  for (std::size_t a = 0; a < 3; ++a) {
    if (has_var_[a]) out.push_back(vars_[a]);
  }
}

}  // namespace aerie::fdm
