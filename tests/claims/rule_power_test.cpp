// src/claims/rule_power.hpp: the power and MDE of the whole rule, against normal theory on
// populations whose answer is known, and Holm's part in it.
#include "claims/rule_power.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "core/rng.hpp"
#include "stats/descriptive.hpp"

namespace twofacets::claims {
namespace {

// Values with exactly the wanted mean and sample sd (so the resampling population is known).
std::vector<double> standardised(Rng& rng, std::size_t n, double mu, double sd) {
  std::vector<double> x(n);
  for (auto& v : x) v = standardNormal(rng);
  const double m = stats::mean(x), s = std::sqrt(stats::sampleVariance(x));
  for (auto& v : x) v = mu + sd * (v - m) / s;
  return x;
}

Claim welchClaim(const std::string& id, double minEffect) {
  Claim c;
  c.id = id;
  c.kind = Kind::compare;
  c.test = Test::welch;
  c.estimand = Estimand::mean;
  c.pairing = Pairing::independent;
  c.direction = Direction::greater;
  c.minEffect = minEffect;
  c.agents = {"a", "b"};
  return c;
}

// Normal theory for a one-sided Welch test of two groups of n at level alpha, sd 1 each:
// power at effect theta against margin m is Phi((theta - m) / se - z_{1 - alpha}), se = sqrt(2/n).
double normalPower(double theta, double m, double n, double alpha) {
  const boost::math::normal z;
  return boost::math::cdf(z, (theta - m) / std::sqrt(2.0 / n) - boost::math::quantile(z, 1.0 - alpha));
}

// The binomial bound of a simulated share against its true value at p <= 1e-6 (z = 4.9),
// plus a small allowance for normal theory itself (t vs z at n = 200, the resampled sd).
double allowed(double p, std::size_t replicates) {
  return 4.9 * std::sqrt(p * (1 - p) / static_cast<double>(replicates)) + 0.01;
}

TEST(RulePower, OneClaimMatchesNormalTheory) {
  Rng data = makeStream(3, "claims", "rule-power-data", 0);
  const auto a = standardised(data, 200, 5.0, 1.0), b = standardised(data, 200, 0.0, 1.0);
  const Claim c = welchClaim("W", 0.2);
  RulePowerOptions o;
  o.rootSeed = 3;
  o.replicates = 4000;
  for (const double theta : {0.2, 0.35, 0.5}) {
    const RuleInput in{&c, a, b, true, theta};
    const auto r = wholeRulePower(std::span<const RuleInput>(&in, 1), o).at(0);
    ASSERT_TRUE(r.computed);
    const double expected = normalPower(theta, 0.2, 200, 0.05);
    EXPECT_NEAR(r.power, expected, allowed(expected, o.replicates)) << theta;
    // The MDE: where normal theory puts power 0.8, m + (z_0.95 + z_0.8) se.
    const double mde = 0.2 + (1.6448536269514722 + 0.8416212335729143) * std::sqrt(2.0 / 200);
    EXPECT_NEAR(r.mde, mde, 0.03) << theta;
  }
}

TEST(RulePower, HolmInTheFamilyCostsPower) {
  Rng data = makeStream(3, "claims", "rule-power-holm", 0);
  const auto a = standardised(data, 100, 0.0, 1.0), b = standardised(data, 100, 0.0, 1.0);
  const Claim x = welchClaim("X", 0.0), y = welchClaim("Y", 0.0), z = welchClaim("Z", 0.0);
  RulePowerOptions o;
  o.rootSeed = 3;
  o.replicates = 2000;
  const RuleInput alone{&x, a, b, true, 0.3};
  const auto one = wholeRulePower(std::span<const RuleInput>(&alone, 1), o).at(0);
  // With two more claims whose effects are 0 (never rejected, so Holm tests X at alpha / 3 mostly).
  const std::vector<RuleInput> three{{&x, a, b, true, 0.3}, {&y, a, b, true, 0.0}, {&z, a, b, true, 0.0}};
  const auto all = wholeRulePower(three, o);
  EXPECT_LT(all[0].power, one.power);
  EXPECT_GT(all[0].mde, one.mde);
  // Every replicate X is reproduced in within the family, it is reproduced in alone (same streams).
  EXPECT_LE(all[0].reproduced, one.reproduced);
  // Claims at the boundary are reproduced at about alpha / 3 each or less.
  EXPECT_LT(all[1].power, 0.05);
}

TEST(RulePower, NotEstimableIsNotComputedAndThreadsDoNotMatter) {
  Rng data = makeStream(3, "claims", "rule-power-threads", 0);
  const auto a = standardised(data, 50, 1.0, 1.0), b = standardised(data, 50, 0.0, 1.0);
  const Claim x = welchClaim("X", 0.0), y = welchClaim("Y", 0.5);
  const std::vector<RuleInput> family{{&x, a, b, true, 0.4}, {&y, a, b, false, 0.7}};
  RulePowerOptions o;
  o.rootSeed = 3;
  o.replicates = 500;
  const auto one = wholeRulePower(family, o);
  o.threads = 2;
  const auto two = wholeRulePower(family, o);
  EXPECT_FALSE(one[1].computed);
  EXPECT_EQ(one[1].why, "not estimable");
  EXPECT_TRUE(std::isnan(one[1].mde));
  ASSERT_TRUE(one[0].computed);
  EXPECT_EQ(one[0].power, two[0].power);
  EXPECT_EQ(one[0].mde, two[0].mde);
  EXPECT_EQ(one[0].testsRun, two[0].testsRun);
}

TEST(RulePower, TheStatedAlternative) {
  const Claim c = welchClaim("S", 1.0);
  const std::vector<double> a{1, 2, 3}, b{2, 4, 6};  // pooled sd sqrt((2 x 1 + 2 x 4) / 4) = sqrt(2.5)
  EXPECT_NEAR(statedAlternative(c, a, b), 1.0 + 0.5 * std::sqrt(2.5), 1e-12);
  const std::vector<double> flat{3, 3, 3};
  EXPECT_NEAR(statedAlternative(c, flat, flat), 1.0 + 1e-6, 1e-15);
}

}  // namespace
}  // namespace twofacets::claims
