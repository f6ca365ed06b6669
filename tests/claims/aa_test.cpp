// src/claims/aa.hpp: A-vs-A through the whole rule at the margin, with exact intervals.
#include "claims/aa.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "stats/clopper_pearson.hpp"

namespace twofacets::claims {
namespace {

Claim claimOf(Kind kind, Test test, Estimand estimand, double minEffect, Direction d) {
  Claim c;
  c.id = "aa";
  c.kind = kind;
  c.test = test;
  c.estimand = estimand;
  c.minEffect = minEffect;
  c.direction = d;
  c.pairing = kind == Kind::compare ? Pairing::independent : Pairing::none;
  c.agents = kind == Kind::compare ? std::vector<std::string>{"a", "b"} : std::vector<std::string>{"a"};
  return c;
}

std::vector<double> skewed(Rng& rng, std::size_t n) {
  std::vector<double> x(n);
  for (auto& v : x) v = std::exp(standardNormal(rng));  // log-normal: the skew of per-seed steps
  return x;
}

// The rate's exact interval at 1 - 1e-6 holds alpha: the rule's size at the margin is alpha.
void expectSizeAlpha(const AaOutcome& o, double alpha) {
  const auto wide = stats::clopperPearson(o.rejections, o.repeats, 1.0 - 1e-6);
  EXPECT_TRUE(wide.contains(alpha)) << o.rejections << " of " << o.repeats;
}

TEST(Aa, MeansAtTheMarginHaveSizeAlpha) {
  Rng data = makeStream(4, "claims", "aa-data", 0);
  const auto a = skewed(data, 600);
  for (const double margin : {0.0, 0.3}) {
    for (const Direction d : {Direction::greater, Direction::less}) {
      const Claim c = claimOf(Kind::compare, claims::Test::welch, Estimand::mean, margin, d);
      Rng rng = makeStream(4, "aa", "means", 0);
      const auto o = aaCheck(c, a, 0.05, 2000, rng);
      EXPECT_EQ(o.nPerHalf, 300u);
      EXPECT_EQ(o.notEstimable, 0u);
      EXPECT_DOUBLE_EQ(o.boundary, stats::directionSign(d) * margin);
      expectSizeAlpha(o, 0.05);
      EXPECT_EQ(o.flag == "ok", o.exact.contains(0.05));
    }
  }
  // A threshold claim runs in its two-sample form.
  Claim t = claimOf(Kind::threshold, claims::Test::t, Estimand::mean, 0.0, Direction::less);
  t.threshold = 2.0;
  EXPECT_EQ(aaForm(t).test, claims::Test::welch);
  EXPECT_EQ(aaForm(t).kind, Kind::compare);
  Rng rng = makeStream(4, "aa", "threshold", 0);
  expectSizeAlpha(aaCheck(t, a, 0.05, 2000, rng), 0.05);
}

TEST(Aa, RestrictedMeansAtTheMargin) {
  Rng data = makeStream(4, "claims", "aa-rmst", 0);
  std::vector<double> a;
  for (int i = 0; i < 600; ++i) a.push_back(i % 3 == 0 ? 201.0 : 85.0 + static_cast<double>(uniformBelow(data, 110)));
  Claim c = claimOf(Kind::compare, claims::Test::rmst, Estimand::rmst, 10.0, Direction::less);
  c.horizon = 201.0;
  Rng rng = makeStream(4, "aa", "rmst", 0);
  const auto o = aaCheck(c, a, 0.05, 2000, rng);
  EXPECT_EQ(o.boundary, -10.0);
  expectSizeAlpha(o, 0.05);
}

TEST(Aa, DataThatCannotDecideAreFlagged) {
  // Every seed censored: no event, the rule cannot reject at all.
  Claim c = claimOf(Kind::compare, claims::Test::rmst, Estimand::rmst, 0.0, Direction::less);
  c.horizon = 201.0;
  const std::vector<double> never(100, 201.0);
  Rng rng = makeStream(4, "aa", "never", 0);
  const auto o = aaCheck(c, never, 0.05, 200, rng);
  EXPECT_EQ(o.flag, "cannot_reject");
  EXPECT_EQ(o.rejections, 0u);
  EXPECT_EQ(o.notEstimable, 200u);
  EXPECT_NEAR(o.pExact, 2 * std::pow(0.95, 200), 1e-12);  // 0 of 200 against 0.05: the exact two-sided p
}

}  // namespace
}  // namespace twofacets::claims
