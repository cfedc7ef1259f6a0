#pragma once
// Deterministic random numbers for simulations that must give the same result on every
// machine, standard library and thread count.
//
// Random is xoshiro256** (Blackman & Vigna) seeded through SplitMix64. The distributions
// (uniform, normal, integer ranges) are written here rather than taken from <random>, whose
// distributions differ between library implementations. Independent streams come from
// (seed, stream id): give every player or system its own stream (e.g. its player id) and the
// numbers it draws never depend on which thread runs it or in what order others draw.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "aerie/base/units.hpp"

namespace aerie {

// SplitMix64: a tiny generator used to expand a 64-bit seed into a full xoshiro state.
class SplitMix64 final {
 public:
  explicit constexpr SplitMix64(std::uint64_t seed) : state_(seed) {}
  constexpr std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
  }

 private:
  std::uint64_t state_;
};

class Random final {
 public:
  using result_type = std::uint64_t;

  // Stream 0 of `seed`.
  explicit constexpr Random(std::uint64_t seed) : Random(seed, 0) {}
  // An independent stream: the stream id is mixed into the seed before expansion, so streams
  // (seed, 1), (seed, 2), ... share no state and do not overlap in practice.
  constexpr Random(std::uint64_t seed, std::uint64_t stream) {
    SplitMix64 mix(seed ^ SplitMix64(stream ^ 0xA0761D6478BD642FULL).next());
    for (auto& word : s_) word = mix.next();
  }

  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }

  // Next raw 64-bit output of xoshiro256**.
  constexpr result_type operator()() {
    const std::uint64_t result = rotl(s_[1] * 5U, 7) * 9U;
    const std::uint64_t t = s_[1] << 17U;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1): the top 53 bits as a double, so every value is exactly representable.
  constexpr double uniform() { return static_cast<double>((*this)() >> 11U) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Uniform integer in [0, n) without modulo bias: raw values below 2^64 mod n are rejected,
  // so every residue is equally likely. n > 0.
  constexpr std::uint64_t below(std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;
    for (;;) {
      const std::uint64_t x = (*this)();
      if (x >= threshold) return x % n;
    }
  }
  // Uniform integer in [lo, hi] (inclusive); lo <= hi.
  constexpr std::int64_t between(std::int64_t lo, std::int64_t hi) {
    const auto span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
    if (span == std::numeric_limits<std::uint64_t>::max())
      return static_cast<std::int64_t>((*this)());
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(lo) + below(span + 1));
  }

  // Standard normal by the Box-Muller transform (both values used, so two draws per pair).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();  // log(0) guard
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * units::kPi * u2;
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
    return (x << static_cast<unsigned>(k)) | (x >> static_cast<unsigned>(64 - k));
  }

  std::array<std::uint64_t, 4> s_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace aerie
