#pragma once
// Which file of the viewer's app an HTTP request target names, and its MIME type. Pure
// functions (no I/O but the final canonical check), so the refusals are tested and fuzzed alone.
//
// A target is served only when it names a regular file inside the app's folder: the query and
// fragment are dropped, %XX escapes are decoded once, and a target is refused when it is not
// origin-form ("/..."), holds an invalid escape, a NUL, a backslash, an empty, "." or ".."
// segment or one starting with '.', or (after symlinks are followed) leaves the folder. "/"
// and a folder name serve its index.html.

#include <filesystem>
#include <string>
#include <string_view>

namespace aerie::view {

struct ResolvedPath {
  enum class Status { Ok, BadRequest, Forbidden, NotFound };
  Status status = Status::NotFound;
  std::filesystem::path file;  // Ok: the canonical path of the file to send
  std::string why;             // otherwise: one line for the log and the response body
};

// Percent-decodes `text` (no '+' rule: that is for forms). Returns false on a bad escape.
bool percent_decode(std::string_view text, std::string& out);

// The file `target` names under `root` (an existing folder; canonical or not).
ResolvedPath resolve_target(const std::filesystem::path& root, std::string_view target);

// The Content-Type for a file name, by its extension (application/octet-stream if unknown).
std::string_view mime_type(const std::filesystem::path& file);

}  // namespace aerie::view
