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

// How many errors a load reports before it stops (ReadOptions::max_errors, the factory).
inline constexpr std::size_t kDefaultMaxErrors = 50;

// Collects diagnostics; prints them as `file:line:col: error: message` followed by the
// include chain (`  included from file:line:col`). A diagnostic identical to an earlier one
// (same severity, place and message) is dropped, so one problem is reported once.
//
// Error limit: once `error_limit()` errors are kept (0: no limit), later errors are counted
// but not kept, and neither are the warnings and notes that follow them; format() ends with
// one line saying how many were left out. Whoever reports (reader, factory) checks
// at_error_limit() to stop working on input that can only add more.
class Diagnostics {
 public:
  void error(const Location& loc, std::string message);
  void warning(const Location& loc, std::string message);
  void note(const Location& loc, std::string message);

  bool has_errors() const { return error_count_ > 0; }
  // Every error reported, including those past the limit.
  std::size_t error_count() const { return error_count_; }
  const std::vector<Diagnostic>& all() const { return diagnostics_; }

  void set_error_limit(std::size_t max_errors) { error_limit_ = max_errors; }
  std::size_t error_limit() const { return error_limit_; }
  bool at_error_limit() const { return error_limit_ != 0 && error_count_ >= error_limit_; }
  // Errors and warnings reported past the limit, which all() does not hold.
  std::size_t suppressed_errors() const { return suppressed_errors_; }
  std::size_t suppressed_warnings() const { return suppressed_warnings_; }

  std::string format(const SourceManager& sources) const;

 private:
  bool add(Severity severity, const Location& loc, std::string message);

  std::vector<Diagnostic> diagnostics_;
  std::unordered_set<std::string> seen_;  // keys of diagnostics_, for dropping repeats
  std::size_t error_count_ = 0;
  std::size_t error_limit_ = kDefaultMaxErrors;
  std::size_t suppressed_errors_ = 0;
  std::size_t suppressed_warnings_ = 0;
};

// How much of a user's text a message quotes: a name, string or literal in a message is cut
// to about this many bytes, so a 50 MB identifier cannot make a 50 MB message.
inline constexpr std::size_t kMaxQuotedBytes = 80;

// `text` as a message quotes it: unchanged when short, else its first bytes (never half a
// UTF-8 sequence) followed by "...".
std::string clip(std::string_view text, std::size_t max_bytes = kMaxQuotedBytes);

// Closest candidates to `name` by edit distance, for "did you mean" hints (in base, which the
// transports' URL parser shares).
using aerie::closest_names;
// The hint as messages end with it: "; did you mean 'type'?" (the names clipped), or "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& known);

}  // namespace aerie::edl
