// src/stats/proportion.hpp: exact binomial tests, Farrington-Manning, and the per-seed share test.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats/clopper_pearson.hpp"
#include "stats/proportion.hpp"
#include "stats/t_tests.hpp"

namespace twofacets::stats {
namespace {

TEST(Binomial, TailsWorkedByHand) {
  // 0 of 10 at p0 = 0.1: P(X <= 0) = 0.9^10.
  EXPECT_NEAR(binomialTestOneSided(0, 10, 0.1, Direction::less), std::pow(0.9, 10), 1e-15);
  EXPECT_EQ(binomialTestOneSided(0, 10, 0.1, Direction::greater), 1.0);
  // 9 of 10 at 0.5: P(X >= 9) = (10 + 1) / 1024; two-sided doubles it.
  EXPECT_NEAR(binomialTestOneSided(9, 10, 0.5, Direction::greater), 11.0 / 1024.0, 1e-15);
  EXPECT_NEAR(binomialTestTwoSided(9, 10, 0.5), 22.0 / 1024.0, 1e-15);
  EXPECT_EQ(binomialTestTwoSided(5, 10, 0.5), 1.0);
  EXPECT_THROW(binomialTestOneSided(11, 10, 0.5, Direction::less), std::invalid_argument);
}

TEST(Binomial, TheTwoSidedTestAgreesWithClopperPearson) {
  // The central exact test rejects at a exactly when the Clopper-Pearson interval at 1 - a
  // excludes p0 (both invert the same two tails).
  for (std::uint64_t n : {20u, 1000u})
    for (std::uint64_t k = 0; k <= n; k += n / 20)
      for (double p0 : {0.01, 0.05, 0.2, 0.5}) {
        const bool rejects = binomialTestTwoSided(k, n, p0) < 0.05;
        const bool excludes = !clopperPearson(k, n, 0.95).contains(p0);
        EXPECT_EQ(rejects, excludes) << k << " of " << n << " at " << p0;
      }
}

// The log-likelihood of two binomial samples.
double logLikelihood(double p1, double p2, double k1, double n1, double k2, double n2) {
  auto term = [](double k, double n, double p) {
    return (k > 0 ? k * std::log(p) : 0.0) + (n - k > 0 ? (n - k) * std::log(1 - p) : 0.0);
  };
  return term(k1, n1, p1) + term(k2, n2, p2);
}

TEST(FarringtonManning, TheRestrictedEstimateMaximisesTheLikelihood) {
  // An independent check of the closed form: a fine grid search of the likelihood on the line
  // p1 - p2 = delta finds the same maximum.
  struct Case {
    std::uint64_t k1, n1, k2, n2;
    double delta;
  };
  for (const Case c : {Case{30, 100, 20, 100, 0.15}, Case{5, 40, 12, 60, -0.1}, Case{0, 50, 0, 50, 0.05},
                       Case{48, 50, 30, 70, 0.3}}) {
    const auto r = farringtonManningTest(c.k1, c.n1, c.k2, c.n2, c.delta, Direction::greater);
    EXPECT_NEAR(r.p1Restricted - r.p2Restricted, c.delta, 1e-9);
    double best = -1e300, bestP1 = 0;
    for (int i = 1; i < 200000; ++i) {
      const double p1 = std::max(0.0, c.delta) + (1.0 - std::fabs(c.delta)) * i / 200000.0;
      const double ll = logLikelihood(p1, p1 - c.delta, static_cast<double>(c.k1), static_cast<double>(c.n1),
                                      static_cast<double>(c.k2), static_cast<double>(c.n2));
      if (ll > best) best = ll, bestP1 = p1;
    }
    EXPECT_NEAR(r.p1Restricted, bestP1, 2e-5) << c.k1 << "/" << c.n1 << " " << c.k2 << "/" << c.n2;
  }
}

TEST(FarringtonManning, AtZeroItIsThePooledTest) {
  // 30/100 against 20/100: pooled 0.25, se sqrt(0.25 x 0.75 x 2 / 100), z = 0.1 / se.
  const auto r = farringtonManningTest(30, 100, 20, 100, 0.0, Direction::greater);
  EXPECT_DOUBLE_EQ(r.p1Restricted, 0.25);
  EXPECT_NEAR(r.z, 0.1 / std::sqrt(0.25 * 0.75 * 0.02), 1e-12);
  const auto less = farringtonManningTest(30, 100, 20, 100, 0.0, Direction::less);
  EXPECT_NEAR(less.p, 1.0 - r.p, 1e-12);
  // Both at 0 with no margin: no variance, no evidence.
  EXPECT_EQ(farringtonManningTest(0, 10, 0, 10, 0.0, Direction::less).p, 1.0);
  // Both at 0 against a margin of 0.1 (H1 p1 - p2 < 0.1): the restricted estimate is off the
  // bound and the test can reject with enough seeds.
  EXPECT_LT(farringtonManningTest(0, 1000, 0, 1000, 0.1, Direction::less).p, 1e-6);
}

TEST(ShareTest, SpreadSharesAreTheOneSampleTTest) {
  const std::vector<double> s{0.0, 0.25, 1.0, 0.9, 0.95, 0.5};
  const auto r = shareTest(s, 0.9, Direction::greater);
  const auto t = oneSampleTTest(s, 0.9, Direction::greater);
  EXPECT_EQ(r.p, t.p);
  EXPECT_EQ(r.statistic, t.t);
  EXPECT_FALSE(r.exactBound);
  EXPECT_TRUE(r.testable);
  EXPECT_EQ(shareConfidenceBound(r, s.size(), 0.05, Direction::greater), tConfidenceBound(t, 0.05, Direction::greater));
}

TEST(ShareTest, APointMassAtABoundIsDecidedByTheExactBound) {
  const std::vector<double> zeros(1000, 0.0), ones(50, 1.0);
  const auto z = shareTest(zeros, 0.1, Direction::less);  // "fewer than 10% capped", none capped
  EXPECT_TRUE(z.exactBound);
  EXPECT_NEAR(z.p, std::pow(0.9, 1000), 1e-60);
  EXPECT_EQ(shareTest(zeros, 0.1, Direction::greater).p, 1.0);
  // 0 of 1000 seeds with a positive share: the mean share is at most 1 - 0.05^(1/1000) = 0.002991.
  EXPECT_NEAR(shareConfidenceBound(z, 1000, 0.05, Direction::less), 1.0 - std::pow(0.05, 1e-3), 1e-15);
  EXPECT_EQ(shareConfidenceBound(z, 1000, 0.05, Direction::greater), 0.0);
  const auto o = shareTest(ones, 0.9, Direction::greater);
  EXPECT_NEAR(o.p, std::pow(0.9, 50), 1e-15);
  EXPECT_NEAR(shareConfidenceBound(o, 50, 0.05, Direction::greater), std::pow(0.05, 1.0 / 50), 1e-15);
  // A point mass inside (0, 1) cannot be tested.
  const auto mid = shareTest(std::vector<double>{0.5, 0.5, 0.5}, 0.4, Direction::greater);
  EXPECT_FALSE(mid.testable);
  EXPECT_EQ(mid.p, 1.0);
  EXPECT_THROW(shareTest(std::vector<double>{1.5}, 0.4, Direction::greater), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets::stats
