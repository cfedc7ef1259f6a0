#include "aerie/edl/source.hpp"

#include <utility>

namespace aerie::edl {

std::string SourceManager::format_location(const Location& loc) const {
  std::string out;
  if (loc.file_id < files_.size()) {
    out = files_[loc.file_id].name;
  } else {
    out = "<unknown>";
  }
  if (loc.line == 0) return out;
  out += ':' + std::to_string(loc.line) + ':' + std::to_string(loc.column);
  return out;
}

namespace {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Note:
      return "note";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

}  // namespace

bool Diagnostics::add(Severity severity, const Location& loc, std::string message) {
  // Past the error limit nothing more is kept: the notes and warnings that would follow a
  // left-out error would explain nothing.
  if (suppressed_errors_ > 0 || (severity == Severity::Error && at_error_limit())) {
    if (severity == Severity::Error) ++suppressed_errors_;
    if (severity == Severity::Warning) ++suppressed_warnings_;
    return severity == Severity::Error;
  }
  // The same problem reached twice (a file included from two places, a parser retrying) is
  // reported once.
  std::string key = std::to_string(static_cast<int>(severity)) + ':' + std::to_string(loc.file_id) +
                    ':' + std::to_string(loc.line) + ':' + std::to_string(loc.column) + ':' +
                    message;
  if (!seen_.insert(std::move(key)).second) return false;
  diagnostics_.push_back({severity, loc, std::move(message)});
  return true;
}

void Diagnostics::error(const Location& loc, std::string message) {
  if (add(Severity::Error, loc, std::move(message))) ++error_count_;
}

void Diagnostics::warning(const Location& loc, std::string message) {
  add(Severity::Warning, loc, std::move(message));
}

void Diagnostics::note(const Location& loc, std::string message) {
  add(Severity::Note, loc, std::move(message));
}

std::string Diagnostics::format(const SourceManager& sources) const {
  std::string out;
  for (const Diagnostic& d : diagnostics_) {
    if (d.location.line != 0) {
      out += sources.format_location(d.location);
      out += ": ";
    }
    out += severity_name(d.severity);
    out += ": ";
    out += d.message;
    out += '\n';
    // Include chain; bounded by the number of files so a malformed chain cannot loop.
    std::uint32_t id = d.location.line != 0 ? d.location.file_id : ~std::uint32_t{0};
    for (std::size_t hops = 0; hops < sources.files().size() && id < sources.files().size();
         ++hops) {
      const Location& from = sources.file(id).included_from;
      if (from.line == 0) break;
      out += "  included from " + sources.format_location(from) + '\n';
      id = from.file_id;
    }
  }
  if (suppressed_errors_ > 0) {
    out += "note: " + std::to_string(suppressed_errors_) + " more error(s)";
    if (suppressed_warnings_ > 0) {
      out += " and " + std::to_string(suppressed_warnings_) + " warning(s)";
    }
    out += " not shown (at most " + std::to_string(error_limit_) + " errors are reported)\n";
  }
  return out;
}

std::string clip(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  std::size_t cut = max_bytes > 3 ? max_bytes - 3 : 0;
  // Back up to the start of a UTF-8 sequence (continuation bytes are 10xxxxxx).
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0U) == 0x80U) --cut;
  std::string out(text.substr(0, cut));
  out += "...";
  return out;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
  std::vector<std::string> close = closest_names(name, known);
  for (std::string& c : close) c = clip(c);
  return format_did_you_mean(close);
}

}  // namespace aerie::edl
