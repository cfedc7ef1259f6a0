#include "aerie/experiment/grid.hpp"

#include <cctype>
#include <charconv>
#include <set>
#include <stdexcept>

namespace aerie::experiment {
namespace {

bool is_macro_name(std::string_view s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) != 0) return false;
  for (char c : s) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = s.find(sep, start);
    parts.push_back(
        s.substr(start, end == std::string_view::npos ? s.size() - start : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::uint64_t parse_seed(std::string_view s, std::string_view whole) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
    throw std::invalid_argument("seeds '" + std::string(whole) + "': '" + std::string(s) +
                                "' is not a whole number");
  }
  return v;
}

}  // namespace

Factor parse_factor(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw std::invalid_argument("--vary " + std::string(text) + ": expected NAME=V1,V2,...");
  }
  Factor f;
  f.name = std::string(text.substr(0, eq));
  if (!is_macro_name(f.name)) {
    throw std::invalid_argument("--vary " + std::string(text) + ": '" + f.name +
                                "' is not a macro name (letters, digits, '_')");
  }
  std::set<std::string_view> seen;
  for (std::string_view v : split(text.substr(eq + 1), ',')) {
    if (v.empty()) {
      throw std::invalid_argument("--vary " + std::string(text) + ": an empty value");
    }
    if (!seen.insert(v).second) {
      throw std::invalid_argument("--vary " + std::string(text) + ": value '" + std::string(v) +
                                  "' given twice");
    }
    f.values.emplace_back(v);
  }
  return f;
}

std::vector<std::uint64_t> parse_seeds(std::string_view text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  constexpr std::uint64_t kMaxSeeds = 1'000'000;
  for (std::string_view part : split(text, ',')) {
    const std::size_t dash = part.find('-');
    std::uint64_t lo = 0;
    std::uint64_t hi = 0;
    if (dash == std::string_view::npos) {
      lo = hi = parse_seed(part, text);
    } else {
      lo = parse_seed(part.substr(0, dash), text);
      hi = parse_seed(part.substr(dash + 1), text);
      if (hi < lo) {
        throw std::invalid_argument("seeds '" + std::string(text) + "': range " +
                                    std::string(part) + " runs backwards");
      }
    }
    if (hi - lo >= kMaxSeeds || seeds.size() + (hi - lo) >= kMaxSeeds) {
      throw std::invalid_argument("seeds '" + std::string(text) + "': more than a million seeds");
    }
    for (std::uint64_t s = lo;; ++s) {
      if (!seen.insert(s).second) {
        throw std::invalid_argument("seeds '" + std::string(text) + "': seed " + std::to_string(s) +
                                    " given twice");
      }
      seeds.push_back(s);
      if (s == hi) break;
    }
  }
  return seeds;
}

std::string point_folder(const std::vector<std::pair<std::string, std::string>>& point) {
  if (point.empty()) return "all";
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const auto& [name, value] : point) {
    if (!out.empty()) out += '+';
    out += name;
    out += '=';
    for (char c : value) {
      const auto u = static_cast<unsigned char>(c);
      if (std::isalnum(u) != 0 || c == '.' || c == '_' || c == '-') {
        out += c;
      } else {
        out += '%';
        out += kHex[u >> 4U];
        out += kHex[u & 15U];
      }
    }
  }
  return out;
}

std::vector<PlannedRun> expand(const std::vector<Factor>& factors,
                               const std::vector<std::uint64_t>& seeds) {
  std::set<std::string> names;
  std::size_t points = 1;
  for (const Factor& f : factors) {
    if (!names.insert(f.name).second) {
      throw std::invalid_argument("--vary: macro " + f.name + " varied twice");
    }
    if (f.values.empty()) throw std::invalid_argument("--vary " + f.name + ": no value");
    points *= f.values.size();
  }
  if (seeds.empty()) throw std::invalid_argument("no seed to run");
  std::vector<PlannedRun> runs;
  runs.reserve(points * seeds.size());
  std::vector<std::size_t> digit(factors.size(), 0);  // mixed-radix counter, last fastest
  for (std::size_t p = 0; p < points; ++p) {
    std::vector<std::pair<std::string, std::string>> point;
    for (std::size_t k = 0; k < factors.size(); ++k) {
      point.emplace_back(factors[k].name, factors[k].values[digit[k]]);
    }
    const std::string folder = "runs/" + point_folder(point);
    for (std::uint64_t seed : seeds) {
      runs.push_back({point, seed, p, folder + "/seed-" + std::to_string(seed)});
    }
    for (std::size_t k = factors.size(); k-- > 0;) {
      if (++digit[k] < factors[k].values.size()) break;
      digit[k] = 0;
    }
  }
  return runs;
}

}  // namespace aerie::experiment
