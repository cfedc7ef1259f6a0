#pragma once
// "Did you mean" hints: the known names closest to a misspelt one, for every message that
// refuses a name (EDL types and slots, transport URL schemes).

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace aerie {

// The candidates in `known` closest to `name` by edit distance (ignoring case, a transposition
// counting as one edit), nearest first, at most `max`; names further than about a third of
// their length away are left out, so the result may be empty.
std::vector<std::string> closest_names(std::string_view name, const std::vector<std::string>& known,
                                       std::size_t max = 3);

// "; did you mean 'a'?", "; did you mean 'a' or 'b'?", "; did you mean 'a', 'b' or 'c'?" to
// end a message with, or "" when there are no hints.
std::string format_did_you_mean(const std::vector<std::string>& hints);

}  // namespace aerie
