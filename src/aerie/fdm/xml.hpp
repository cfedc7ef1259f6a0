#pragma once
// XML loading for JSBSim-format files: a parsed document that remembers its file name and the
// line of every node (for messages), a report that collects load errors and warnings with their
// locations, and JSBSim's unit conversions for element values.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <pugixml.hpp>

#include "aerie/base/vec3.hpp"
#include "aerie/fdm/text_file.hpp"

namespace aerie::fdm {

// One load diagnostic. `where` is "file:line: <element>" (or just the file when no node applies).
struct Diagnostic {
  enum class Severity { kError, kWarning };
  Severity severity = Severity::kError;
  std::string where;
  std::string message;
};

// Collects the errors and warnings of one model load. Loading never throws to the caller and never
// aborts at the first problem: each loader records what it found and carries on with a safe value,
// so the user sees every problem of a file at once.
class LoadReport final {
 public:
  void error(std::string where, std::string message);
  void warning(std::string where, std::string message);

  [[nodiscard]] bool has_errors() const { return error_count_ > 0; }
  [[nodiscard]] std::size_t error_count() const { return error_count_; }
  [[nodiscard]] std::size_t warning_count() const { return diagnostics_.size() - error_count_; }
  [[nodiscard]] const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

  // True if any diagnostic message contains `text` (handy for tests and tools).
  [[nodiscard]] bool mentions(std::string_view text) const;

  // One line per diagnostic: "file:line: <element>: error: message".
  [[nodiscard]] std::string format() const;

 private:
  std::vector<Diagnostic> diagnostics_;
  std::size_t error_count_ = 0;
};

// A parsed XML file. It keeps the text so that a node's byte offset maps back to a line number.
// Movable, not copyable; node handles stay valid across moves (the pugi document is on the heap).
class XmlDocument final {
 public:
  XmlDocument();
  ~XmlDocument();
  XmlDocument(XmlDocument&&) noexcept;
  XmlDocument& operator=(XmlDocument&&) noexcept;
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  // Reads and parses a file (read_text_file). A missing file, one that is not a regular file (a
  // device such as /dev/zero, a FIFO, a folder), one larger than max_file_size_bytes, or a
  // parse error is recorded in `report` (naming the file, and the
  // line and column of a parse error) and gives a document with no root (ok() == false).
  static XmlDocument load_file(const std::filesystem::path& path, LoadReport& report,
                               std::size_t max_file_size_bytes = kMaxInputFileBytes);
  // Parses text; `name` stands for the file name in messages.
  static XmlDocument load_string(std::string_view text, std::string name, LoadReport& report);

  [[nodiscard]] bool ok() const;
  // The document element (e.g. <fdm_config>), or a null node when not ok().
  [[nodiscard]] pugi::xml_node root() const;
  [[nodiscard]] const std::string& file_name() const { return file_name_; }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  // 1-based line of a node of this document (0 if unknown, e.g. a node of another document).
  [[nodiscard]] int line_of(pugi::xml_node node) const;
  // "file:line: <element>" for messages.
  [[nodiscard]] std::string where(pugi::xml_node node) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string file_name_;
  std::filesystem::path path_;
};

// ---- JSBSim units ------------------------------------------------------------------------------
// Unit names are JSBSim's (FGXMLElement's conversion table): FT, IN, M, KM, FT2, M2, IN2, CM2,
// FT3, IN3, M3, CC, L, LBS, KG, SLUG, SLUG*FT2, KG*M2, DEG, RAD, FT/SEC, FT/S, KTS, M/S, M/SEC,
// KM/H, KM/SEC, N, LBS/FT, N/M, LBS/FT/SEC, N/M/SEC, LBS/FT2, PSF, PSI, INHG, PA, ATM, WATTS, HP,
// KW, FT*LBS, N*M, RAD/SEC, DEG/SEC, RPM, LBS/SEC, KG/MIN, LBS/MIN, KG/SEC, LBS/HR, KG/KG, DEG*C,
// ... Temperature units (DEGC/DEGF/DEGK/DEGR) convert with offsets as JSBSim does.

// value converted from unit `from` to unit `to`; nullopt if either is unknown or they do not
// convert (different dimensions). Empty `from` means "already in `to`".
[[nodiscard]] std::optional<double> convert_units(double value, std::string_view from,
                                                  std::string_view to);
[[nodiscard]] bool is_known_unit(std::string_view unit);

// One number token read strictly, as JSBSim reads XML numbers: the whole text (with an optional
// leading '+') must be one decimal number. A number that is not finite (nan, inf, or one out of
// the range of a double such as 1e999) is refused with kNotFinite, so that no NaN or infinity
// ever enters a model from its file. `value` is set only for kFinite.
enum class NumberText : std::uint8_t { kFinite, kNotFinite, kNotANumber };
[[nodiscard]] NumberText parse_number_text(std::string_view text, double& value);

// The element's text as a number. Bad, empty or non-finite text is an error (at the element)
// and gives 0.
[[nodiscard]] double number(pugi::xml_node element, const XmlDocument& doc, LoadReport& report);

// The element's text converted from its unit= attribute (none: already in target_unit) to
// target_unit, as FGXMLElement::FindElementValueAsNumberConvertTo does. An unknown unit or one
// that does not convert is an error and the unconverted number is returned; a value that the
// conversion takes out of the range of a double is an error and gives 0. An empty
// target_unit reads the plain number and ignores unit= (FindElementValueAsNumber).
[[nodiscard]] double number_as(pugi::xml_node element, std::string_view target_unit,
                               const XmlDocument& doc, LoadReport& report);

// The <x><y><z> children (or <roll><pitch><yaw>) of `element` converted from the element's
// unit= attribute to target_unit, as FGXMLElement::FindElementTripletConvertTo does: a missing
// child is 0 (x/y/z) or, when none of x/y/z exist, roll/pitch/yaw are read.
[[nodiscard]] Vec3 triplet_as(pugi::xml_node element, std::string_view target_unit,
                              const XmlDocument& doc, LoadReport& report);

// The first child element named `name` converted to target_unit, or `fallback` when there is
// no such child (no diagnostic: the caller decides whether the child is required).
[[nodiscard]] double child_number_as(pugi::xml_node parent, const char* name,
                                     std::string_view target_unit, double fallback,
                                     const XmlDocument& doc, LoadReport& report);

// Concatenation for messages (avoids a GCC 12 -Wrestrict false positive on "x" + std::string).
[[nodiscard]] std::string str_cat(std::initializer_list<std::string_view> parts);

// Text without the blanks (space, tab, CR, LF) around it.
[[nodiscard]] std::string_view trim_blanks(std::string_view text);
// Trimmed text of an element (JSBSim trims surrounding white space from data lines).
[[nodiscard]] std::string_view trimmed_text(pugi::xml_node element);

}  // namespace aerie::fdm
