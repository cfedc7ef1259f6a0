#pragma once
// Validators for the numeric options of the subcommands. CLI11's NonNegativeNumber and
// PositiveNumber let `nan` through (every comparison with nan is false, so `--duration nan`
// ran forever) and quote their bound as a 309-digit number. These require a finite number
// in a stated range and quote the value as it was given:
//
//   --duration: expected a finite number >= 0, got 'nan'
//
// CLI11 turns the message into a ParseError, which main() exits with as bad input (2).

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <system_error>
#include <utility>

#include "aerie/edl/source.hpp"

namespace aerie::app {

// A finite number for which `in_range` holds; `range` says which ("> 0", "in [-90, 90]") in
// the message and, after "NUMBER", in --help.
inline CLI::Validator finite_number(const std::string& range,
                                    std::function<bool(double)> in_range) {
  const std::string what = range.empty() ? "a finite number" : "a finite number " + range;
  return CLI::Validator(
      [what, in_range = std::move(in_range)](std::string& input) -> std::string {
        double v = 0.0;
        // The same conversion CLI11 applies after the check (strtold: "1e400" is infinite).
        if (CLI::detail::lexical_cast(input, v) && std::isfinite(v) && in_range(v)) return {};
        return "expected " + what + ", got '" + edl::clip(input) + "'";
      },
      range.empty() ? std::string("NUMBER") : "NUMBER " + range);
}

inline CLI::Validator finite_number() {
  return finite_number("", [](double) { return true; });
}
inline CLI::Validator finite_at_least_zero() {
  return finite_number(">= 0", [](double v) { return v >= 0.0; });
}
inline CLI::Validator finite_positive() {
  return finite_number("> 0", [](double v) { return v > 0.0; });
}

// A whole number from 0 to 2^64 - 1 in decimal digits. CLI11 alone reads `-1` and
// `99999999999999999999` both as 18446744073709551615 (two seeds, one run) and `010` as 8;
// the value passes on in plain decimal, so `010` is 10.
inline CLI::Validator whole_number_u64() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        std::uint64_t v = 0;
        const char* end = input.data() + input.size();
        const auto res = std::from_chars(input.data(), end, v);
        if (!input.empty() && res.ec == std::errc() && res.ptr == end) {
          input = std::to_string(v);
          return {};
        }
        return "expected a whole number from 0 to 18446744073709551615, got '" + edl::clip(input) +
               "'";
      },
      "0..2^64-1");
}

}  // namespace aerie::app
