#pragma once
// Source files and diagnostics of the EDL reader, shared with everyone who reports problems
// about a scenario (the factory reports unknown types and slots through the same sink).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "aerie/base/spelling.hpp"
#include "aerie/edl/syntax.hpp"

namespace aerie::edl {

struct SourceFile {
  std::string name;  // as shown in messages: the path as given, or "<string>"
  std::string text;
  Location included_from;  // line 0 when this file is the root
};

// Owns the text of every file read, so Locations stay valid for the life of a load.
class SourceManager {
 public:
  std::uint32_t add(SourceFile file) {
    files_.push_back(std::move(file));
    return static_cast<std::uint32_t>(files_.size() - 1);
  }
  const std::vector<SourceFile>& files() const { return files_; }
  const SourceFile& file(std::uint32_t id) const { return files_.at(id); }
  // "file:line:col"
  std::string format_location(const Location& loc) const;

 private:
  std::vector<SourceFile> files_;
};

enum class Severity : std::uint8_t { Note, Warning, Error };

struct Diagnostic {
  Severity severity = Severity::Error;
  Location location;
  std::string message;
};

// Collects diagnostics; prints them as `file:line:col: error: message` followed by the
// include chain (`  included from file:line:col`). A diagnostic identical to an earlier one
// (same severity, place and message) is dropped, so one problem is reported once.
class Diagnostics {
 public:
  void error(const Location& loc, std::string message);
  void warning(const Location& loc, std::string message);
  void note(const Location& loc, std::string message);

  bool has_errors() const { return error_count_ > 0; }
  std::size_t error_count() const { return error_count_; }
  const std::vector<Diagnostic>& all() const { return diagnostics_; }

  std::string format(const SourceManager& sources) const;

 private:
  bool add(Severity severity, const Location& loc, std::string message);

  std::vector<Diagnostic> diagnostics_;
  std::unordered_set<std::string> seen_;  // keys of diagnostics_, for dropping repeats
  std::size_t error_count_ = 0;
};

// Closest candidates to `name` by edit distance, for "did you mean" hints (in base, which the
// transports' URL parser shares).
using aerie::closest_names;

}  // namespace aerie::edl
