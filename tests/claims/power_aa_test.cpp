// src/claims/power.hpp and aa.hpp: power by simulation and A-vs-A calibration.
#include <gtest/gtest.h>

#include <vector>

#include "claims/aa.hpp"
#include "claims/power.hpp"

namespace twofacets::claims {
namespace {

std::vector<double> normals(Rng& rng, std::size_t n, double mu) {
  std::vector<double> x(n);
  for (auto& v : x) v = mu + standardNormal(rng);
  return x;
}

Claim compareClaim(claims::Test test, double minEffect) {
  Claim c;
  c.id = "power-test";
  c.kind = Kind::compare;
  c.test = test;
  c.direction = Direction::greater;
  c.minEffect = minEffect;
  return c;
}

TEST(Power, MatchesNormalTheoryForWelch) {
  // Two groups of 50 from N(0, 1), true shift 0.5: the one-sided 5% t test has power
  // Phi(0.5 / sqrt(2 / 50) - 1.645) = Phi(0.855) = 0.80 under normal theory.
  Rng data = makeStream(2006, "stats_tests", "power-data", 0);
  const auto a = normals(data, 50, 0.0), b = normals(data, 50, 0.0);
  Rng rng = makeStream(2006, "stats_tests", "power", 0);
  const auto p = simulatePower(compareClaim(claims::Test::welch, 0.5), a, b, 0.05, 2000, rng);
  EXPECT_EQ(p.replicates, 2000u);
  EXPECT_NEAR(p.power, 0.80, 0.05);
}

TEST(Power, WithoutAMinimumEffectItIsTheTestsSize) {
  Rng data = makeStream(2006, "stats_tests", "size-data", 0);
  const auto a = normals(data, 40, 3.0), b = normals(data, 40, -1.0);  // centring removes the gap
  for (claims::Test t : {claims::Test::welch, claims::Test::mannWhitney}) {
    Rng rng = makeStream(2006, "stats_tests", "size", 0);
    EXPECT_NEAR(simulatePower(compareClaim(t, 0.0), a, b, 0.05, 2000, rng).power, 0.05, 0.02);
  }
  // One-sample tests: the symmetrised population has its location exactly at the threshold.
  Claim c;
  c.id = "power-threshold";
  c.kind = Kind::threshold;
  c.threshold = 10.0;
  c.direction = Direction::less;
  for (claims::Test t : {claims::Test::t, claims::Test::wilcoxon}) {
    c.test = t;
    Rng rng = makeStream(2006, "stats_tests", "size1", 0);
    EXPECT_NEAR(simulatePower(c, a, {}, 0.05, 2000, rng).power, 0.05, 0.02);
  }
}

TEST(AaCheck, CalibratedTestsStayWithinTheBound) {
  Rng data = makeStream(2006, "stats_tests", "aa-data", 0);
  const auto a = normals(data, 200, 7.0);
  for (claims::Test t : {claims::Test::welch, claims::Test::mannWhitney, claims::Test::t, claims::Test::wilcoxon}) {
    Claim c = compareClaim(t, 0.0);
    Rng rng = makeStream(2006, "stats_tests", "aa", 0);
    const auto o = aaCheck(c, a, 0.05, 1000, rng);
    EXPECT_EQ(o.nPerHalf, 100u);
    EXPECT_EQ(o.repeats, 1000u);
    EXPECT_NEAR(o.rate, 0.05, 0.025) << testName(t);
    EXPECT_TRUE(o.withinBound) << testName(t);
    EXPECT_LE(o.exact.low, o.rate);
    EXPECT_GE(o.exact.high, o.rate);
    EXPECT_DOUBLE_EQ(o.bound, 0.05 + 3 * o.se);
  }
}

TEST(AaCheck, SameStreamSameResult) {
  Rng data = makeStream(2006, "stats_tests", "aa-data", 1);
  const auto a = normals(data, 31, 0.0);  // odd: one seed left out per split
  Rng r1 = makeStream(2006, "stats_tests", "aa-same", 0), r2 = makeStream(2006, "stats_tests", "aa-same", 0);
  const Claim c = compareClaim(claims::Test::welch, 0.0);
  EXPECT_EQ(aaCheck(c, a, 0.05, 300, r1).rejections, aaCheck(c, a, 0.05, 300, r2).rejections);
  EXPECT_EQ(aaCheck(c, a, 0.05, 1, r1).nPerHalf, 15u);
}

}  // namespace
}  // namespace twofacets::claims
