// R1-R5 (src/core/rng.hpp): stream derivation and the hand-written conversions.
#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>

namespace twofacets {
namespace {

using u128 = pcg_extras::pcg128_t;

TEST(Rng, R1_Mix64IsTheSplitMix64Finaliser) {
  // The published SplitMix64 sequence from state 0: outputs 1 and 2.
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(mix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
  static_assert(mix64(0) == 0xe220a8397b1dcdafULL, "constexpr");
}

TEST(Rng, R1_HashNameIsFnv1a64) {
  // Published FNV-1a 64-bit test vectors.
  EXPECT_EQ(hashName(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(hashName("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(hashName("foobar"), 0x85944171f73967e8ULL);
}

TEST(Rng, R1_SameKeyGivesTheSameStream) {
  Rng a = makeStream(2006, "S1", "rbdae", 3);
  Rng b = makeStream(2006, "S1", "rbdae", 3);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a(), b()) << "draw " << i;
}

TEST(Rng, R1_EveryKeyPartChangesTheStream) {
  const std::uint64_t base = makeStream(2006, "S1", "rbdae", 0)();
  EXPECT_NE(makeStream(2007, "S1", "rbdae", 0)(), base);
  EXPECT_NE(makeStream(2006, "S2", "rbdae", 0)(), base);
  EXPECT_NE(makeStream(2006, "S1", "rbe", 0)(), base);
  EXPECT_NE(makeStream(2006, "S1", "rbdae", 1)(), base);
}

TEST(Rng, R1_NearbySeedsShareNoEarlyOutputs) {
  std::set<std::uint64_t> seen;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng r = makeStream(2006, "S1", "dae", seed);
    for (int i = 0; i < 200; ++i) seen.insert(r());
  }
  EXPECT_EQ(seen.size(), 50u * 200u);
}

TEST(Rng, R1_SwappedNamesGiveDifferentStreams) {
  // (experiment, agent) = (a, b) and (b, a) must not collide.
  EXPECT_NE(makeStream(1, "a", "b", 0)(), makeStream(1, "b", "a", 0)());
}

TEST(Rng, R2_Uniform01IsTheTop53BitsOfOneDraw) {
  Rng rng = makeStream(1, "x", "y", 0);
  for (int i = 0; i < 1000; ++i) {
    Rng copy = rng;
    const std::uint64_t raw = copy();
    const double u = uniform01(rng);
    ASSERT_EQ(u, static_cast<double>(raw >> 11) / 9007199254740992.0);  // 2^53
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_TRUE(rng == copy) << "exactly one engine output per uniform";
  }
}

TEST(Rng, R3_UniformInScalesTheUnitDraw) {
  Rng rng = makeStream(1, "x", "y", 1);
  for (int i = 0; i < 1000; ++i) {
    Rng copy = rng;
    const double v = uniformIn(rng, -3.0, 5.0);
    ASSERT_EQ(v, -3.0 + 8.0 * uniform01(copy));
    ASSERT_GE(v, -3.0);
    ASSERT_LT(v, 5.0);
  }
}

TEST(Rng, R3_EmptyIntervalGivesLow) {
  Rng rng = makeStream(1, "x", "y", 2);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(uniformIn(rng, 0.25, 0.25), 0.25);
}

TEST(Rng, R4_BelowOneIsAlwaysZero) {
  Rng rng = makeStream(1, "x", "y", 3);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(uniformBelow(rng, 1), 0u);
}

TEST(Rng, R4_PowerOfTwoTakesTheTopBits) {
  // n = 8: the threshold (2^64 - 8) mod 8 is 0, nothing is rejected, the result is x >> 61.
  Rng rng = makeStream(1, "x", "y", 4);
  for (int i = 0; i < 1000; ++i) {
    Rng copy = rng;
    ASSERT_EQ(uniformBelow(rng, 8), copy() >> 61);
    ASSERT_TRUE(rng == copy);
  }
}

TEST(Rng, R4_MatchesLemireMultiplyShift) {
  // For n = 3 the rejection threshold is 2^64 mod 3 = 1: essentially every draw is kept and
  // the result is the high word of x * 3.
  Rng rng = makeStream(1, "x", "y", 5);
  for (int i = 0; i < 1000; ++i) {
    Rng copy = rng;
    const std::uint64_t x = copy();
    const u128 m = u128(x) * 3u;
    if (static_cast<std::uint64_t>(m) < 1u) continue;  // would be rejected (never in practice)
    const std::uint64_t v = uniformBelow(rng, 3);
    ASSERT_EQ(v, static_cast<std::uint64_t>(m >> 64));
    ASSERT_LT(v, 3u);
  }
}

TEST(Rng, R4_IsRoughlyUniform) {
  Rng rng = makeStream(1, "x", "y", 6);
  int counts[5] = {0, 0, 0, 0, 0};
  const int draws = 50000;
  for (int i = 0; i < draws; ++i) ++counts[uniformBelow(rng, 5)];
  for (int c : counts) EXPECT_NEAR(c, draws / 5, 500);  // 5 sigma is about 450
}

TEST(Rng, R5_StandardNormalIsBoxMullerOnTwoDraws) {
  Rng rng = makeStream(1, "x", "y", 7);
  for (int i = 0; i < 1000; ++i) {
    Rng copy = rng;
    const double u1 = 1.0 - uniform01(copy);
    const double u2 = uniform01(copy);
    const double expected = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    ASSERT_EQ(standardNormal(rng), expected);
    ASSERT_TRUE(rng == copy) << "exactly two engine outputs per normal";
  }
}

TEST(Rng, R5_StandardNormalHasMeanZeroAndVarianceOne) {
  Rng rng = makeStream(1, "x", "y", 8);
  const int n = 40000;
  double sum = 0, sumSq = 0;
  for (int i = 0; i < n; ++i) {
    const double z = standardNormal(rng);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sumSq += z * z;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(sumSq / n - mean * mean, 1.0, 0.05);
}

}  // namespace
}  // namespace twofacets
