// src/claims/claim_model.hpp: the populations the simulations draw from hold the effect asked for.
#include "claims/claim_model.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "stats/descriptive.hpp"

namespace twofacets::claims {
namespace {

Claim modelClaim(Kind kind, claims::Test test, Direction d) {
  Claim c;
  c.id.assign("model-test");
  c.kind = kind;
  c.test = test;
  c.direction = d;
  c.agents = kind == Kind::compare ? std::vector<std::string>{"a", "b"} : std::vector<std::string>{"a"};
  return c;
}

TEST(ClaimModel, SharesAreScaledTowardTheClaimedBound) {
  // "fewer than 10% capped": 1 seed in 10 with a share of 0.5, the others none (mean 0.05).
  Claim c = modelClaim(Kind::threshold, claims::Test::share, Direction::less);
  c.threshold = 0.1;
  std::vector<double> a(10, 0.0);
  a[3] = 0.5;
  const ClaimModel m(c, a, {});
  std::vector<double> pa, pb;
  // An effect of -0.08: a mean share of 0.02, the one seed at 0.2, the zeros kept.
  const auto move = m.moveFor(-0.08);
  ASSERT_TRUE(move.reachable);
  m.population(move, pa, pb);
  EXPECT_NEAR(stats::mean(pa), 0.02, 1e-12);
  EXPECT_EQ(pa[0], 0.0);
  EXPECT_NEAR(pa[3], 0.2, 1e-12);
  // A mean share of 0 (effect -0.1): every seed at 0; beyond the bound: unreachable.
  m.population(m.moveFor(-0.1), pa, pb);
  EXPECT_EQ(stats::mean(pa), 0.0);
  EXPECT_FALSE(m.moveFor(-0.2).reachable);
  // "greater" mirrors it: the distances to 1 are scaled.
  Claim g = modelClaim(Kind::threshold, claims::Test::share, Direction::greater);
  g.threshold = 0.9;
  const std::vector<double> b{1.0, 1.0, 0.6, 0.8};
  const ClaimModel mg(g, b, {});
  mg.population(mg.moveFor(0.1), pa, pb);  // a mean share of 1: every seed at 1
  EXPECT_EQ(pa, (std::vector<double>{1, 1, 1, 1}));
  mg.population(mg.moveFor(0.0), pa, pb);
  EXPECT_NEAR(stats::mean(pa), 0.9, 1e-12);
  EXPECT_EQ(pa[0], 1.0);
}

TEST(ClaimModel, RestrictedTimesMoveDownAndKeepTheHorizon) {
  // "slower than": A later than B. A is at the horizon (never), B adapts in 2 of 4 seeds; the
  // effect of 5 comes from moving B down, not A up (A cannot pass the horizon).
  Claim c = modelClaim(Kind::compare, claims::Test::rmst, Direction::greater);
  c.horizon = 201.0;
  const std::vector<double> a{201, 201, 201, 201}, b{190, 201, 180, 201};
  const ClaimModel m(c, a, b);
  std::vector<double> pa, pb;
  const auto move = m.moveFor(5.0);
  ASSERT_TRUE(move.reachable);
  m.population(move, pa, pb);
  EXPECT_EQ(pa, a);
  EXPECT_NEAR(stats::mean(pa) - stats::mean(pb), 5.0, 1e-9);
  // "sooner than": A moved down, B kept.
  Claim l = modelClaim(Kind::compare, claims::Test::rmst, Direction::less);
  l.horizon = 201.0;
  const ClaimModel ml(l, b, a);  // A's mean 193, B's 201
  const auto down = ml.moveFor(-15.0);
  ASSERT_TRUE(down.reachable);
  ml.population(down, pa, pb);
  EXPECT_EQ(pb, a);
  EXPECT_NEAR(stats::mean(pa) - 201.0, -15.0, 1e-9);
  EXPECT_NEAR(pa[1], 201.0 - 7.0, 1e-9);  // a censored time shifted down by the same 15 - 8 = 7
  ml.population(ml.moveFor(-100.0), pa, pb);  // any effect downwards: no floor
  EXPECT_NEAR(stats::mean(pa) - 201.0, -100.0, 1e-9);
  // Upwards the horizon bounds it: every time at 201 gives 0 at most.
  EXPECT_FALSE(ml.moveFor(1.0).reachable);
  EXPECT_EQ(ml.effectRange().second, 0.0);
}

}  // namespace
}  // namespace twofacets::claims
