#include "aerie/base/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

namespace aerie {
namespace {

TEST(SplitMix64, MatchesReferenceOutput) {
  // First outputs of the reference splitmix64.c for seed 1234567.
  SplitMix64 g(1234567);
  EXPECT_EQ(g.next(), 6457827717110365317ULL);
  EXPECT_EQ(g.next(), 3203168211198807973ULL);
  EXPECT_EQ(g.next(), 9817491932198370423ULL);
}

TEST(Random, SameSeedAndStreamGiveSameSequence) {
  Random a(42, 7);
  Random b(42, 7);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a(), b());
}

TEST(Random, StreamsAndSeedsDiffer) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t stream = 0; stream < 100; ++stream) firsts.insert(Random(42, stream)());
  for (std::uint64_t seed = 0; seed < 100; ++seed) firsts.insert(Random(seed, 1000)());
  EXPECT_EQ(firsts.size(), 200U);
}

TEST(Random, DrawsOnOneStreamDoNotAffectAnother) {
  Random a(9, 1);
  Random b(9, 2);
  const std::uint64_t b_first = Random(9, 2)();
  for (int i = 0; i < 50; ++i) a();
  EXPECT_EQ(b(), b_first);
}

TEST(Random, UniformIsInRangeWithMeanAndVarianceOfU01) {
  Random r(1);
  constexpr int kN = 200000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / kN;
  const double var = sum2 / kN - mean * mean;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
  for (int i = 0; i < 1000; ++i) {
    const double v = r.uniform(-3.0, 5.0);
    ASSERT_GE(v, -3.0);
    ASSERT_LT(v, 5.0);
  }
}

TEST(Random, BelowCoversEveryValueEvenly) {
  Random r(5);
  std::vector<int> counts(7, 0);
  constexpr int kN = 70000;
  for (int i = 0; i < kN; ++i) {
    const std::uint64_t v = r.below(7);
    ASSERT_LT(v, 7U);
    ++counts[v];
  }
  for (int c : counts) EXPECT_NEAR(c, kN / 7.0, 400);
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t v = r.between(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
  }
  EXPECT_EQ(r.between(3, 3), 3);
}

TEST(Random, NormalHasUnitMomentsAndIsReproducible) {
  Random r(11);
  constexpr int kN = 200000;
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double x = r.normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.01);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.015);
  Random a(3, 4);
  Random b(3, 4);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.normal(10.0, 2.0), b.normal(10.0, 2.0));
}

}  // namespace
}  // namespace aerie
