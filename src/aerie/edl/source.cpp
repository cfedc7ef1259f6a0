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
  return out;
}

}  // namespace aerie::edl
