// src/claims/margin_test.hpp: each estimand's evidence and one-sided margin tests, against the
// src/stats functions they stand on, and the bound that inverts each test.
#include "claims/margin_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "stats/descriptive.hpp"
#include "stats/t_tests.hpp"

namespace twofacets::claims {
namespace {

Claim claimOf(Kind kind, Test test, Estimand estimand, Direction d, double minEffect) {
  Claim c;
  c.id.assign("margin-test");
  c.kind = kind;
  c.test = test;
  c.estimand = estimand;
  c.direction = d;
  c.minEffect = minEffect;
  c.pairing = kind == Kind::compare ? Pairing::independent : kind == Kind::within ? Pairing::within : Pairing::none;
  c.agents = kind == Kind::compare ? std::vector<std::string>{"a", "b"} : std::vector<std::string>{"a"};
  return c;
}

std::vector<double> normals(Rng& rng, std::size_t n, double mu, double sd) {
  std::vector<double> x(n);
  for (auto& v : x) v = mu + sd * standardNormal(rng);
  return x;
}

TEST(MarginTest, WelchAgainstTheMarginAndItsBound) {
  Rng rng = makeStream(1, "claims", "margin-welch", 0);
  const auto a = normals(rng, 60, 12, 3), b = normals(rng, 50, 10, 2);
  const Claim c = claimOf(Kind::compare, claims::Test::welch, Estimand::mean, Direction::greater, 1.0);
  const Evidence e = claimEvidence(c, a, b);
  ASSERT_TRUE(e.estimable);
  EXPECT_NEAR(e.estimate, stats::mean(a) - stats::mean(b), 1e-12);
  const double p = marginP(c, a, b, marginValue(c), c.direction);
  EXPECT_EQ(p, stats::welchTest(a, b, 1.0, Direction::greater).p);
  // The one-sided bound at level p lies on the margin: below it the test rejects, above not.
  EXPECT_NEAR(confidenceBound(c, e, a.size(), p, c.direction), 1.0, 1e-9);
  const double q = marginP(c, a, b, 0.0, opposite(c.direction));
  EXPECT_NEAR(confidenceBound(c, e, a.size(), q, opposite(c.direction)), 0.0, 1e-9);
}

TEST(MarginTest, PairedOnIdenticalStreamsIsZeroAndNotEstimable) {
  Rng rng = makeStream(1, "claims", "margin-paired", 0);
  const auto a = normals(rng, 30, 5, 1);
  Claim c = claimOf(Kind::compare, claims::Test::pairedT, Estimand::mean, Direction::less, 0.0);
  c.pairing = Pairing::paired;
  const Evidence e = claimEvidence(c, a, a);
  EXPECT_EQ(e.estimate, 0.0);
  EXPECT_FALSE(e.estimable);
  EXPECT_NE(e.reason.find("zero variance"), std::string::npos);
  EXPECT_EQ(marginP(c, a, a, 0.0, Direction::less), 1.0);
  EXPECT_EQ(marginP(c, a, a, 0.0, Direction::greater), 1.0);
  // Shared streams plus a small real difference: paired sees it.
  std::vector<double> b(a);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] += 0.2 + 0.01 * static_cast<double>(i % 3);
  EXPECT_LT(marginP(c, a, b, 0.0, Direction::less), 1e-6);
}

TEST(MarginTest, SharesAtABoundAndInside) {
  Claim c = claimOf(Kind::threshold, claims::Test::share, Estimand::share, Direction::less, 0.0);
  c.threshold = 0.1;
  const std::vector<double> zeros(200, 0.0);
  const Evidence z = claimEvidence(c, zeros, {});
  EXPECT_TRUE(z.estimable);
  EXPECT_TRUE(z.exactBound);
  EXPECT_DOUBLE_EQ(z.estimate, -0.1);
  EXPECT_NEAR(marginP(c, zeros, {}, 0.0, Direction::less), std::pow(0.9, 200), 1e-30);
  // The upper bound of the mean share: 1 - 0.05^(1/200), minus the threshold.
  EXPECT_NEAR(confidenceBound(c, z, 200, 0.05, Direction::less), 1.0 - std::pow(0.05, 1.0 / 200) - 0.1, 1e-12);
  const std::vector<double> half(50, 0.5);
  const Evidence h = claimEvidence(c, half, {});
  EXPECT_FALSE(h.estimable);
  EXPECT_NE(h.reason.find("point mass"), std::string::npos);
}

TEST(MarginTest, RestrictedMeansOfCensoredTimes) {
  Claim c = claimOf(Kind::compare, claims::Test::rmst, Estimand::rmst, Direction::less, 10.0);
  c.horizon = 201.0;
  Rng rng = makeStream(1, "claims", "margin-rmst", 0);
  std::vector<double> a, b;
  for (int i = 0; i < 200; ++i) {
    a.push_back(i % 5 == 0 ? 201.0 : 100.0 + static_cast<double>(uniformBelow(rng, 60)));
    b.push_back(i % 2 == 0 ? 201.0 : 110.0 + static_cast<double>(uniformBelow(rng, 80)));
  }
  const Evidence e = claimEvidence(c, a, b);
  ASSERT_TRUE(e.estimable);
  // Censoring only at the horizon: the restricted means are the plain means.
  EXPECT_NEAR(e.estimate, stats::mean(a) - stats::mean(b), 1e-9);
  EXPECT_NEAR(e.eventShareA, 0.8, 1e-12);
  EXPECT_NEAR(e.eventShareB, 0.5, 1e-12);
  EXPECT_LT(e.logRankP, 1e-6);  // a's events come sooner and more often
  EXPECT_LT(e.gehanP, 1e-6);
  const double p = marginP(c, a, b, -10.0, Direction::less);
  EXPECT_NEAR(confidenceBound(c, e, a.size(), p, Direction::less), -10.0, 1e-9);
  // Nobody has the event: not estimable, and no test can reject.
  const std::vector<double> never(20, 201.0);
  const Evidence n = claimEvidence(c, never, never);
  EXPECT_FALSE(n.estimable);
  EXPECT_NE(n.reason.find("no events"), std::string::npos);
  EXPECT_EQ(marginP(c, never, never, 0.0, Direction::greater), 1.0);
}

TEST(MarginTest, NoEventInOneSampleIsDecidedByTheExactBound) {
  // "Adapts by epoch 140 on average" when no seed of 50 adapts in epochs 81-200 (201 = never):
  // under H0 RMST <= 140 the chance q of adapting is >= 61 / 120, so no event in 50 has
  // probability <= (59 / 120)^50; the RMST's lower bound is 201 - 120 (1 - 0.05^(1/50)).
  Claim c = claimOf(Kind::threshold, claims::Test::rmst, Estimand::rmst, Direction::less, 0.0);
  c.threshold = 140.0;
  c.horizon = 201.0;
  c.windows = {{81, 200}};
  const std::vector<double> never(50, 201.0);
  const Evidence e = claimEvidence(c, never, {});
  EXPECT_TRUE(e.estimable);
  EXPECT_TRUE(e.exactBound);
  EXPECT_EQ(e.estimate, 61.0);
  EXPECT_EQ(e.eventShareA, 0.0);
  EXPECT_NEAR(marginP(c, never, {}, 0.0, Direction::greater), std::pow(59.0 / 120.0, 50), 1e-25);
  EXPECT_EQ(marginP(c, never, {}, 0.0, Direction::less), 1.0);  // the claim: never supported
  EXPECT_NEAR(confidenceBound(c, e, 50, 0.05, Direction::greater), 201.0 - 120.0 * (1.0 - std::pow(0.05, 0.02)) - 140.0,
              1e-9);
  EXPECT_EQ(confidenceBound(c, e, 50, 0.05, Direction::less), 61.0);
}

TEST(MarginTest, OneSampleMeanAgainstTheThresholdPlusTheMargin) {
  Claim c = claimOf(Kind::threshold, claims::Test::t, Estimand::mean, Direction::less, 0.9);
  c.threshold = 13.0;
  Rng rng = makeStream(1, "claims", "margin-t", 0);
  const auto a = normals(rng, 40, 11.5, 1.0);
  EXPECT_EQ(marginP(c, a, {}, marginValue(c), Direction::less), stats::oneSampleTTest(a, 12.1, Direction::less).p);
  EXPECT_NEAR(claimEvidence(c, a, {}).estimate, stats::mean(a) - 13.0, 1e-12);
}

}  // namespace
}  // namespace twofacets::claims
