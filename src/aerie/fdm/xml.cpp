#include "aerie/fdm/xml.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <utility>

#include "aerie/base/units.hpp"
#include "aerie/fdm/text_file.hpp"

namespace aerie::fdm {

// ---- LoadReport --------------------------------------------------------------------------------

void LoadReport::error(std::string where, std::string message) {
  diagnostics_.push_back({Diagnostic::Severity::kError, std::move(where), std::move(message)});
  ++error_count_;
}

void LoadReport::warning(std::string where, std::string message) {
  diagnostics_.push_back({Diagnostic::Severity::kWarning, std::move(where), std::move(message)});
}

bool LoadReport::mentions(std::string_view text) const {
  return std::any_of(diagnostics_.begin(), diagnostics_.end(), [&](const Diagnostic& d) {
    return d.message.find(text) != std::string::npos || d.where.find(text) != std::string::npos;
  });
}

std::string LoadReport::format() const {
  std::string out;
  for (const Diagnostic& d : diagnostics_) {
    out += d.where;
    out += d.severity == Diagnostic::Severity::kError ? ": error: " : ": warning: ";
    out += d.message;
    out += '\n';
  }
  return out;
}

// ---- XmlDocument -------------------------------------------------------------------------------

struct XmlDocument::Impl {
  pugi::xml_document doc;
  std::vector<std::ptrdiff_t> line_starts;  // byte offset of the first character of each line
  bool ok = false;
};

XmlDocument::XmlDocument() : impl_(std::make_unique<Impl>()) {}
XmlDocument::~XmlDocument() = default;
XmlDocument::XmlDocument(XmlDocument&&) noexcept = default;
XmlDocument& XmlDocument::operator=(XmlDocument&&) noexcept = default;

XmlDocument XmlDocument::load_string(std::string_view text, std::string name, LoadReport& report) {
  XmlDocument d;
  d.file_name_ = std::move(name);
  d.path_ = d.file_name_;
  d.impl_->line_starts.push_back(0);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') d.impl_->line_starts.push_back(static_cast<std::ptrdiff_t>(i + 1));
  }
  pugi::xml_parse_result result =
      d.impl_->doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    auto offset = static_cast<std::size_t>(std::max<std::ptrdiff_t>(result.offset, 0));
    offset = std::min(offset, text.size());
    const auto it = std::upper_bound(d.impl_->line_starts.begin(), d.impl_->line_starts.end(),
                                     static_cast<std::ptrdiff_t>(offset));
    const auto line = static_cast<std::size_t>(it - d.impl_->line_starts.begin());
    const auto col = static_cast<std::ptrdiff_t>(offset) - *(it - 1) + 1;
    report.error(d.file_name_ + ":" + std::to_string(line) + ":" + std::to_string(col),
                 std::string("XML parse error: ") + result.description());
    return d;
  }
  if (!d.impl_->doc.document_element()) {
    report.error(d.file_name_, "XML document has no root element");
    return d;
  }
  d.impl_->ok = true;
  return d;
}

XmlDocument XmlDocument::load_file(const std::filesystem::path& path, LoadReport& report,
                                   std::size_t max_file_size_bytes) {
  std::string error;
  const std::optional<std::string> text = read_text_file(path, error, max_file_size_bytes);
  if (!text) {
    XmlDocument unread;
    unread.file_name_ = path.string();
    unread.path_ = path;
    report.error(path.string(), error);
    return unread;
  }
  XmlDocument d = load_string(*text, path.string(), report);
  d.path_ = path;
  return d;
}

bool XmlDocument::ok() const {
  return impl_ && impl_->ok;
}

pugi::xml_node XmlDocument::root() const {
  return ok() ? impl_->doc.document_element() : pugi::xml_node();
}

int XmlDocument::line_of(pugi::xml_node node) const {
  if (!impl_ || !node || node.root() != impl_->doc.root()) return 0;
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return 0;
  const auto it = std::upper_bound(impl_->line_starts.begin(), impl_->line_starts.end(), offset);
  return static_cast<int>(it - impl_->line_starts.begin());
}

std::string XmlDocument::where(pugi::xml_node node) const {
  std::string out = file_name_;
  if (const int line = line_of(node); line > 0) {
    out += ':';
    out += std::to_string(line);
  }
  if (node) {
    out += ": <";
    out += node.name();
    out += ">";
  }
  return out;
}

// ---- Numbers -----------------------------------------------------------------------------------

std::string str_cat(std::initializer_list<std::string_view> parts) {
  std::size_t n = 0;
  for (const std::string_view p : parts) n += p.size();
  std::string out;
  out.reserve(n);
  for (const std::string_view p : parts) out.append(p);
  return out;
}

std::string_view trim_blanks(std::string_view s) {
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string_view trimmed_text(pugi::xml_node element) {
  return trim_blanks(element.child_value());
}

NumberText parse_number_text(std::string_view s, double& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return NumberText::kNotANumber;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ptr != s.data() + s.size() || (ec != std::errc() && ec != std::errc::result_out_of_range))
    return NumberText::kNotANumber;
  // from_chars reads "nan" and "inf" as numbers and flags 1e999 as out of range.
  if (ec == std::errc::result_out_of_range || !std::isfinite(v)) return NumberText::kNotFinite;
  value = v;
  return NumberText::kFinite;
}

namespace {

// JSBSim's FGXMLElement conversion table: only the listed pairs convert (factor: from * f = to).
// Its factors are FGXMLElement's own (M to FT 3.2808399 rather than 1 / 0.3048): this table is
// their one definition. Where JSBSim's value is an exact one of base, base's is used.
class UnitTable {
 public:
  UnitTable() {
    auto& c = table_;
    c["M"]["FT"] = 3.2808399;
    c["FT"]["M"] = 1.0 / c["M"]["FT"];
    c["CM"]["FT"] = 0.032808399;
    c["FT"]["CM"] = 1.0 / c["CM"]["FT"];
    c["KM"]["FT"] = 3280.8399;
    c["FT"]["KM"] = 1.0 / c["KM"]["FT"];
    c["FT"]["IN"] = 12.0;
    c["IN"]["FT"] = 1.0 / c["FT"]["IN"];
    c["IN"]["M"] = c["IN"]["FT"] * c["FT"]["M"];
    c["M"]["IN"] = c["M"]["FT"] * c["FT"]["IN"];
    c["M2"]["FT2"] = c["M"]["FT"] * c["M"]["FT"];
    c["FT2"]["M2"] = 1.0 / c["M2"]["FT2"];
    c["CM2"]["FT2"] = c["CM"]["FT"] * c["CM"]["FT"];
    c["FT2"]["CM2"] = 1.0 / c["CM2"]["FT2"];
    c["M2"]["IN2"] = c["M"]["IN"] * c["M"]["IN"];
    c["IN2"]["M2"] = 1.0 / c["M2"]["IN2"];
    c["FT2"]["IN2"] = 144.0;
    c["IN2"]["FT2"] = 1.0 / c["FT2"]["IN2"];
    c["IN3"]["CC"] = 16.387064;
    c["CC"]["IN3"] = 1.0 / c["IN3"]["CC"];
    c["FT3"]["IN3"] = 1728.0;
    c["IN3"]["FT3"] = 1.0 / c["FT3"]["IN3"];
    c["M3"]["FT3"] = 35.3146667;
    c["FT3"]["M3"] = 1.0 / c["M3"]["FT3"];
    c["LTR"]["IN3"] = 61.0237441;
    c["IN3"]["LTR"] = 1.0 / c["LTR"]["IN3"];
    c["GAL"]["FT3"] = 0.133681;
    c["FT3"]["GAL"] = 1.0 / c["GAL"]["FT3"];
    c["IN3"]["GAL"] = c["IN3"]["FT3"] * c["FT3"]["GAL"];
    c["LTR"]["GAL"] = c["LTR"]["IN3"] * c["IN3"]["GAL"];
    c["M3"]["GAL"] = 1000. * c["LTR"]["GAL"];
    c["CC"]["GAL"] = c["CC"]["IN3"] * c["IN3"]["GAL"];
    c["LBS"]["KG"] = units::kPoundToKilogram;
    c["KG"]["LBS"] = 1.0 / c["LBS"]["KG"];
    c["SLUG"]["KG"] = 14.59390;
    c["KG"]["SLUG"] = 1.0 / c["SLUG"]["KG"];
    c["SLUG*FT2"]["KG*M2"] = 1.35594;
    c["KG*M2"]["SLUG*FT2"] = 1.0 / c["SLUG*FT2"]["KG*M2"];
    c["RAD"]["DEG"] = units::kRadToDeg;
    c["DEG"]["RAD"] = 1.0 / c["RAD"]["DEG"];
    c["RAD/SEC"]["DEG/SEC"] = c["RAD"]["DEG"];
    c["DEG/SEC"]["RAD/SEC"] = 1.0 / c["RAD/SEC"]["DEG/SEC"];
    c["LBS/FT"]["N/M"] = 14.5939;
    c["N/M"]["LBS/FT"] = 1.0 / c["LBS/FT"]["N/M"];
    c["LBS/FT/SEC"]["N/M/SEC"] = 14.5939;
    c["N/M/SEC"]["LBS/FT/SEC"] = 1.0 / c["LBS/FT/SEC"]["N/M/SEC"];
    c["LBS/FT2/SEC2"]["N/M2/SEC2"] = 47.880259;
    c["N/M2/SEC2"]["LBS/FT2/SEC2"] = 1.0 / c["LBS/FT2/SEC2"]["N/M2/SEC2"];
    c["WATTS"]["HP"] = 0.001341022;
    c["HP"]["WATTS"] = 1.0 / c["WATTS"]["HP"];
    c["N"]["LBS"] = 0.22482;
    c["LBS"]["N"] = 1.0 / c["N"]["LBS"];
    c["KTS"]["FT/SEC"] = 1.6878098571;
    c["FT/SEC"]["KTS"] = 1.0 / c["KTS"]["FT/SEC"];
    c["M/S"]["FT/S"] = 3.2808399;
    c["M/S"]["KTS"] = c["M/S"]["FT/S"] / c["KTS"]["FT/SEC"];
    c["M/SEC"]["FT/SEC"] = 3.2808399;
    c["FT/S"]["M/S"] = 1.0 / c["M/S"]["FT/S"];
    c["FT/SEC"]["M/SEC"] = 1.0 / c["M/SEC"]["FT/SEC"];
    c["KM/SEC"]["FT/SEC"] = 3280.8399;
    c["FT/SEC"]["KM/SEC"] = 1.0 / c["KM/SEC"]["FT/SEC"];
    c["FT*LBS"]["N*M"] = 1.35581795;
    c["N*M"]["FT*LBS"] = 1 / c["FT*LBS"]["N*M"];
    c["M4*SEC/KG"]["FT4*SEC/SLUG"] =
        c["M"]["FT"] * c["M"]["FT"] * c["M"]["FT"] * c["M"]["FT"] / c["KG"]["SLUG"];
    c["FT4*SEC/SLUG"]["M4*SEC/KG"] = 1.0 / c["M4*SEC/KG"]["FT4*SEC/SLUG"];
    c["INHG"]["PSF"] = 70.7180803;
    c["PSF"]["INHG"] = 1.0 / c["INHG"]["PSF"];
    c["ATM"]["INHG"] = 29.9246899;
    c["INHG"]["ATM"] = 1.0 / c["ATM"]["INHG"];
    c["PSI"]["INHG"] = 2.03625437;
    c["INHG"]["PSI"] = 1.0 / c["PSI"]["INHG"];
    c["INHG"]["PA"] = 3386.0;
    c["PA"]["INHG"] = 1.0 / c["INHG"]["PA"];
    c["LBS/FT2"]["N/M2"] = 14.5939 / c["FT"]["M"];
    c["N/M2"]["LBS/FT2"] = 1.0 / c["LBS/FT2"]["N/M2"];
    c["LBS/FT2"]["PA"] = c["LBS/FT2"]["N/M2"];
    c["PA"]["LBS/FT2"] = 1.0 / c["LBS/FT2"]["PA"];
    c["KG/MIN"]["LBS/MIN"] = c["KG"]["LBS"];
    c["KG/SEC"]["LBS/SEC"] = c["KG"]["LBS"];
    c["N/SEC"]["LBS/SEC"] = 0.224808943;
    c["LBS/SEC"]["N/SEC"] = 1.0 / c["N/SEC"]["LBS/SEC"];
    c["LBS/HP*HR"]["KG/KW*HR"] = 0.6083;
    c["KG/KW*HR"]["LBS/HP*HR"] = 1.0 / c["LBS/HP*HR"]["KG/KW*HR"];
    c["KG/L"]["LBS/GAL"] = 8.3454045;
    c["LBS/GAL"]["KG/L"] = 1.0 / c["KG/L"]["LBS/GAL"];
    c["FT3/SEC2"]["M3/SEC2"] = c["FT3"]["M3"];
    c["M3/SEC2"]["FT3/SEC2"] = c["M3"]["FT3"];
    // JSBSim lists identities for most units; aerie accepts from == to for every known unit.
    for (const char* u : {"VOLTS", "OHMS", "AMPERES", "LBS/MIN", "KG/SEC", "PSF", "N/M2"}) {
      c[u];
    }
  }

  [[nodiscard]] bool known(std::string_view unit) const {
    if (table_.find(unit) != table_.end()) return true;
    return std::any_of(table_.begin(), table_.end(),
                       [&](const auto& row) { return row.second.find(unit) != row.second.end(); });
  }

  [[nodiscard]] std::optional<double> factor(std::string_view from, std::string_view to) const {
    if (from == to) {
      if (known(from)) return 1.0;
      return std::nullopt;
    }
    const auto row = table_.find(from);
    if (row == table_.end()) return std::nullopt;
    const auto cell = row->second.find(to);
    if (cell == row->second.end()) return std::nullopt;
    return cell->second;
  }

 private:
  std::map<std::string, std::map<std::string, double, std::less<>>, std::less<>> table_;
};

const UnitTable& units() {
  static const UnitTable table;  // immutable after construction: not mutable global state
  return table;
}

}  // namespace

bool is_known_unit(std::string_view unit) {
  return units().known(unit);
}

std::optional<double> convert_units(double value, std::string_view from, std::string_view to) {
  if (from.empty()) return value;
  const auto f = units().factor(from, to);
  if (!f) return std::nullopt;
  return value * *f;
}

double number(pugi::xml_node element, const XmlDocument& doc, LoadReport& report) {
  const std::string_view text = trimmed_text(element);
  if (text.empty()) {
    report.error(doc.where(element), "expected a number, but the element is empty");
    return 0.0;
  }
  double v = 0.0;
  switch (parse_number_text(text, v)) {
    case NumberText::kFinite:
      return v;
    case NumberText::kNotFinite:
      report.error(doc.where(element),
                   str_cat({"expected a finite number, but got \"", text, "\""}));
      return 0.0;
    case NumberText::kNotANumber:
      break;
  }
  report.error(doc.where(element), str_cat({"expected a number, but got \"", text, "\""}));
  return 0.0;
}

namespace {

// A converted value that left the range of a double (1e308 M in IN) is an error at the element.
double finite_or_report(double v, pugi::xml_node element, const XmlDocument& doc,
                        LoadReport& report) {
  if (std::isfinite(v)) return v;
  report.error(doc.where(element),
               "the value converted to its unit is out of the range of a double");
  return 0.0;
}

}  // namespace

namespace {

// The factor from the element's unit= to target_unit, or nullopt (already reported).
std::optional<double> unit_factor(pugi::xml_node element, std::string_view target_unit,
                                  const XmlDocument& doc, LoadReport& report) {
  const std::string_view supplied = element.attribute("unit").value();
  // An empty target is FindElementValueAsNumber: a plain number, the unit attribute not used.
  if (supplied.empty() || target_unit.empty()) return 1.0;
  if (!units().known(supplied)) {
    report.error(doc.where(element),
                 "unknown unit \"" + std::string(supplied) + "\" (JSBSim has no such unit)");
    return std::nullopt;
  }
  const auto f = units().factor(supplied, target_unit);
  if (!f) {
    report.error(doc.where(element), "unit \"" + std::string(supplied) +
                                         "\" cannot be converted to " + std::string(target_unit));
  }
  return f;
}

}  // namespace

double number_as(pugi::xml_node element, std::string_view target_unit, const XmlDocument& doc,
                 LoadReport& report) {
  const auto f = unit_factor(element, target_unit, doc, report);
  const double v = number(element, doc, report);
  return f ? finite_or_report(v * *f, element, doc, report) : v;
}

Vec3 triplet_as(pugi::xml_node element, std::string_view target_unit, const XmlDocument& doc,
                LoadReport& report) {
  const double f = unit_factor(element, target_unit, doc, report).value_or(1.0);
  auto axis = [&](const char* a, const char* b) {
    pugi::xml_node item = element.child(a);
    if (!item) item = element.child(b);
    return item ? finite_or_report(number(item, doc, report) * f, item, doc, report) : 0.0;
  };
  return Vec3{axis("x", "roll"), axis("y", "pitch"), axis("z", "yaw")};
}

double child_number_as(pugi::xml_node parent, const char* name, std::string_view target_unit,
                       double fallback, const XmlDocument& doc, LoadReport& report) {
  const pugi::xml_node child = parent.child(name);
  if (!child) return fallback;
  return number_as(child, target_unit, doc, report);
}

}  // namespace aerie::fdm
