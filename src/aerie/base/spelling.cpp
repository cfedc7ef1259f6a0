#include "aerie/base/spelling.hpp"

#include <algorithm>
#include <cctype>
#include <tuple>

namespace aerie {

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

std::string format_did_you_mean(const std::vector<std::string>& hints) {
  if (hints.empty()) return {};
  std::string out = "; did you mean ";
  for (std::size_t i = 0; i < hints.size(); ++i) {
    if (i > 0) out += i + 1 == hints.size() ? " or " : ", ";
    out += "'" + hints[i] + "'";
  }
  return out + "?";
}

}  // namespace aerie
