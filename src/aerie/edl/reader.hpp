#pragma once
// Reading an EDL/EPP scenario: preprocess (#include, #define, #if...), tokenise, parse.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aerie/edl/source.hpp"
#include "aerie/edl/syntax.hpp"

namespace aerie::edl {

struct ReadOptions {
  std::vector<std::filesystem::path> include_dirs;  // -I, searched after the includer's folder
  // -D: each (NAME, VALUE) is read as `#define NAME VALUE` before the file, so an empty VALUE
  // defines NAME as empty. (The command line turns `-D NAME` into (NAME, "1"), as cpp does.)
  std::vector<std::pair<std::string, std::string>> defines;
  std::size_t max_include_depth = 64;
  std::size_t max_macro_expansion_depth = 256;

  // Syntax-only checking of foreign files (the MIXR corpus): an include that cannot be found
  // is a warning naming the file and the folders tried, and is skipped.
  bool missing_includes_are_warnings = false;
  // False forbids #include altogether (an error each time): for untrusted text, e.g. fuzzing.
  bool allow_includes = true;
  // Limits that keep hostile input from exhausting memory or the stack.
  std::size_t max_file_size_bytes = 64u << 20;
  std::size_t max_tokens = 4'000'000;   // after preprocessing, all files together
  std::size_t max_nesting_depth = 256;  // ( { [ nested inside each other
  // Stop reading after this many errors (0: never). Reading applies it to the Diagnostics
  // too, so whoever reports to them next (the factory) stops at the same count.
  std::size_t max_errors = kDefaultMaxErrors;
};

// Reads and parses a file. On any error returns std::nullopt; the problems are in `diags`,
// and `sources` holds every file that was read (for formatting the messages). Sets the error
// limit of `diags` to options.max_errors.
std::optional<Document> read_file(const std::filesystem::path& path, const ReadOptions& options,
                                  SourceManager& sources, Diagnostics& diags);

// The same for text in memory; `name` is what messages call it. Includes resolve relative to
// the current directory, then include_dirs.
std::optional<Document> read_string(std::string_view text, std::string_view name,
                                    const ReadOptions& options, SourceManager& sources,
                                    Diagnostics& diags);

}  // namespace aerie::edl
