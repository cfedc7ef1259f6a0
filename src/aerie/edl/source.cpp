#include "aerie/edl/source.hpp"

#include <algorithm>
#include <cctype>
#include <tuple>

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

namespace {

// Optimal string alignment distance (Levenshtein plus adjacent transpositions), ignoring
// case: "tyep" is one edit from "type", "initalt" none from "initAlt".
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::size_t> prev2(m + 1);
  std::vector<std::size_t> prev(m + 1);
  std::vector<std::size_t> cur(m + 1);
  for (std::size_t j = 0; j <= m; ++j) prev[j] = j;
  auto low = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 1; i <= n; ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = low(a[i - 1]) == low(b[j - 1]) ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && low(a[i - 1]) == low(b[j - 2]) && low(a[i - 2]) == low(b[j - 1])) {
        cur[j] = std::min(cur[j], prev2[j - 2] + 1);
      }
    }
    std::swap(prev2, prev);
    std::swap(prev, cur);
  }
  return prev[m];
}

}  // namespace

std::vector<std::string> closest_names(std::string_view name, const std::vector<std::string>& known,
                                       std::size_t max) {
  // Names further than about a third of their length away are not offered: a hint that is
  // rarely right is worse than none.
  const std::size_t limit = std::max<std::size_t>(1, (name.size() + 2) / 3);
  // Nobody mistypes a name this long; comparing such names would only cost time.
  constexpr std::size_t kLongest = 256;
  if (name.size() > kLongest) return {};
  std::vector<std::tuple<std::size_t, std::string>> scored;
  for (const std::string& k : known) {
    // The distance is at least the difference in length: no need to compute it then.
    const std::size_t gap =
        name.size() > k.size() ? name.size() - k.size() : k.size() - name.size();
    if (gap > limit || k.size() > kLongest) continue;
    const std::size_t d = edit_distance(name, k);
    if (d <= limit) scored.emplace_back(d, k);
  }
  std::sort(scored.begin(), scored.end());
  scored.erase(std::unique(scored.begin(), scored.end()), scored.end());
  std::vector<std::string> out;
  for (auto& [d, k] : scored) {
    if (out.size() >= max) break;
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(std::move(k));
  }
  return out;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known) {
  const auto close = closest_names(name, known);
  if (close.empty()) return {};
  std::string out = "; did you mean ";
  for (std::size_t i = 0; i < close.size(); ++i) {
    if (i > 0) out += i + 1 == close.size() ? " or " : ", ";
    out += "'" + clip(close[i]) + "'";
  }
  return out + "?";
}

}  // namespace aerie::edl
