// src/claims/verdict.hpp and evaluate.hpp: the five-way verdict from adjusted tests, and the
// whole evaluation on the synthetic results in data/claims/results (data/claims/claims_verdicts.toml).
#include "claims/verdict.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "claims_test_util.hpp"

namespace twofacets::claims {
namespace {

TEST(Verdict, DecidedByTheAdjustedTestsAlone) {
  EXPECT_EQ(decideVerdict({0.01, 0.99, 1.0}, 0.05, true), Verdict::reproduced);
  EXPECT_EQ(decideVerdict({0.2, 0.8, 0.9}, 0.05, true), Verdict::inconclusive);
  EXPECT_EQ(decideVerdict({0.99, 0.01, 0.3}, 0.05, true), Verdict::belowMargin);   // short of the margin, not below 0
  EXPECT_EQ(decideVerdict({0.999, 0.001, 0.01}, 0.05, true), Verdict::contradicted);
  EXPECT_EQ(decideVerdict({0.01, 0.99, 1.0}, 0.05, false), Verdict::notEstimable);  // the data cannot decide
  EXPECT_EQ(decideVerdict({0.05, 0.95, 1.0}, 0.05, true), Verdict::reproduced);     // at alpha: rejected
  EXPECT_STREQ(verdictName(Verdict::belowMargin), "below_margin");
  EXPECT_STREQ(verdictName(Verdict::notEstimable), "not_estimable");
  EXPECT_EQ(threeWayClass("contradicted"), "not_reproduced");
  EXPECT_EQ(threeWayClass("below_margin"), "not_reproduced");
  EXPECT_EQ(threeWayClass("not_estimable"), "inconclusive");
  EXPECT_EQ(threeWayClass("reproduced"), "reproduced");
}

TEST(Verdict, ThePreviousRule) {
  using D = Direction;
  EXPECT_EQ(decidePreviousVerdict(0.01, 0.05, {2, 5}, 1, D::greater), PreviousVerdict::reproduced);
  EXPECT_EQ(decidePreviousVerdict(0.2, 0.05, {2, 5}, 1, D::greater), PreviousVerdict::inconclusive);
  EXPECT_EQ(decidePreviousVerdict(0.01, 0.05, {0.2, 0.9}, 1, D::greater), PreviousVerdict::notReproduced);
  EXPECT_EQ(decidePreviousVerdict(0.01, 0.05, {-5, -2}, 1, D::less), PreviousVerdict::reproduced);
  EXPECT_EQ(decidePreviousVerdict(0.01, 0.05, {-0.9, 3}, 1, D::less), PreviousVerdict::notReproduced);
}

Evaluation evaluate(const std::string& claimsFile, int threads = 1) {
  EvaluateOptions o;
  o.rootSeed = 2006;
  o.powerReplicates = 200;
  o.threads = threads;
  o.previousRule = true;
  o.aggregates = true;
  return evaluateClaims(readClaimsFile(test::dataPath(std::string("claims/") + claimsFile)), test::sealedResults(), o);
}

TEST(Verdict, EachVerdictOnSyntheticResults) {
  const auto ev = evaluate("claims_verdicts.toml");
  ASSERT_EQ(ev.results.size(), 5u);
  const auto& r = ev.results[0];  // slow > fast by at least 5: the difference is 41.05
  EXPECT_EQ(r.claim.id, "R");
  EXPECT_EQ(r.verdict, Verdict::reproduced);
  EXPECT_NEAR(r.effect, 41.05, 1e-9);  // 52.5 - 11.45 (per-seed means of four epochs)
  EXPECT_GT(r.ci.low, 5.0);            // the bound at Holm's level clears the margin
  EXPECT_LT(r.pAdjusted, 1e-10);
  EXPECT_EQ(r.groups[0].values.size(), 20u);
  EXPECT_TRUE(r.power.computed);
  EXPECT_GT(r.power.mde, 5.0);  // beyond min_effect 5, in its own units
  EXPECT_LT(r.power.mde, r.effect);
  EXPECT_EQ(r.previous.verdict, PreviousVerdict::reproduced);
  const auto& n = ev.results[1];  // fast > slow: the opposite holds
  EXPECT_EQ(n.verdict, Verdict::contradicted);
  EXPECT_LT(n.ci.high, 0.0);
  EXPECT_EQ(n.previous.verdict, PreviousVerdict::notReproduced);
  EXPECT_NEAR(n.views.probabilityOfImprovement, 0.0, 1e-12);
  EXPECT_EQ(ev.results[2].verdict, Verdict::inconclusive);  // fast vs fast2: no difference
  EXPECT_LT(ev.results[2].ci.low, 0.0);
  EXPECT_GT(ev.results[2].ci.high, 0.0);
  const auto& s = ev.results[3];  // significant, but short of min_effect 100
  EXPECT_EQ(s.verdict, Verdict::belowMargin);
  EXPECT_LT(s.ci.high, 100.0);
  EXPECT_GT(s.adjusted.opposite, 0.05);
  const auto& e = ev.results[4];  // no seed of either agent ever reaches a 5-step path
  EXPECT_EQ(e.verdict, Verdict::notEstimable);
  EXPECT_NE(e.reason.find("no events"), std::string::npos) << e.reason;
  EXPECT_FALSE(e.power.computed);
  EXPECT_TRUE(std::isnan(e.power.mde));
  EXPECT_EQ(e.evidence.eventShareA, 0.0);
  // Holm within the family, for each of the three tests.
  for (const auto& x : ev.results) {
    EXPECT_GE(x.pAdjusted, x.pBeyond);
    EXPECT_GE(x.adjusted.shortOf, x.pShort);
    EXPECT_GE(x.adjusted.opposite, x.pOpposite);
  }
}

TEST(Verdict, TheIntervalIsAtTheLevelOfTheDecision) {
  for (const char* file : {"claims_verdicts.toml", "claims_example.toml"}) {
    for (const auto& r : evaluate(file).results) {
      if (std::isnan(r.ci.low)) continue;
      const double sign = stats::directionSign(r.claim.direction);
      const double claimedEnd = r.claim.direction == Direction::greater ? r.ci.low : r.ci.high;
      const double otherEnd = r.claim.direction == Direction::greater ? r.ci.high : r.ci.low;
      EXPECT_EQ(sign * claimedEnd > r.claim.minEffect, r.verdict == Verdict::reproduced) << r.claim.id;
      EXPECT_EQ(sign * otherEnd < r.claim.minEffect, r.adjusted.shortOf <= 0.05) << r.claim.id;
    }
  }
}

TEST(Verdict, TheAggregateViews) {
  const auto ev = evaluate("claims_example.toml");
  const auto& compare = ev.results[0];  // slow against fast: every slow seed above every fast one
  ASSERT_TRUE(compare.views.computed);
  EXPECT_EQ(compare.views.probabilityOfImprovement, 1.0);
  EXPECT_LE(compare.views.improvementCi.low, 1.0);
  ASSERT_EQ(compare.views.quantiles.size(), 2u);
  ASSERT_EQ(compare.views.quantiles[0].size(), kEcdfPoints);
  EXPECT_EQ(compare.views.quantiles[0].front(), *std::min_element(compare.groups[0].values.begin(), compare.groups[0].values.end()));
  EXPECT_EQ(compare.views.quantiles[0].back(), *std::max_element(compare.groups[0].values.begin(), compare.groups[0].values.end()));
  EXPECT_DOUBLE_EQ(compare.views.quantiles[0][50], compare.groups[0].median);
  ASSERT_EQ(compare.views.iqm.size(), 2u);
  EXPECT_LE(compare.views.iqmCi[0].low, compare.views.iqm[0]);
  EXPECT_TRUE(compare.views.survival.empty());
  const auto& rmst = ev.results[4];  // the adaptation epochs: a Kaplan-Meier curve per group
  ASSERT_EQ(rmst.views.survival.size(), 1u);
  EXPECT_EQ(rmst.views.survival[0].subjects, 20u);
  EXPECT_TRUE(std::isnan(rmst.views.probabilityOfImprovement));  // a threshold claim has no second group
  const std::string json = claimsJson(ev);
  EXPECT_NE(json.find("\"kaplan_meier\""), std::string::npos);
  EXPECT_NE(json.find("\"quantiles\""), std::string::npos);
}

TEST(Verdict, OutputsDoNotDependOnThreads) {
  const auto one = evaluate("claims_example.toml", 1);
  const auto two = evaluate("claims_example.toml", 2);
  EXPECT_EQ(claimsCsv(one), claimsCsv(two));
  EXPECT_EQ(claimsJson(one), claimsJson(two));
  for (const auto& r : one.results) EXPECT_EQ(r.verdict, Verdict::reproduced) << r.claim.id;
}

TEST(Verdict, CsvQuotesTheStatement) {
  const auto csv = claimsCsv(evaluate("claims_verdicts.toml"));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), kClaimsHeader);
  EXPECT_NE(csv.find("\nR,\"slow takes more steps than fast\",paper,confirmatory,mean,seed,independent,welch,reproduced,,"),
            std::string::npos)
      << csv;
  // Not estimable: the reason in the row, power and MDE blank.
  EXPECT_NE(csv.find("rmst,seed,independent,rmst,not_estimable,\"no events"), std::string::npos) << csv;
  EXPECT_EQ(sidecarPath("out/v.csv"), "out/v.json");
  EXPECT_EQ(sidecarPath("v"), "v.json");
}

TEST(Verdict, MissingFileIsAnInputError) {
  const auto msg = test::inputErrorOf([] { evaluate("claims_missing.toml"); });
  EXPECT_NE(msg.find("/S1/nobody/epochs.csv: cannot open file"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(Verdict, DifferentSeedSetsAreAnInputError) {
  const auto msg = test::inputErrorOf([] { evaluate("claims_few_seeds.toml"); });
  EXPECT_NE(msg.find("claim seeds: the seed sets of"), std::string::npos) << msg;
  EXPECT_NE(msg.find("only in slow: 10 (first 10)"), std::string::npos) << msg;
}

}  // namespace
}  // namespace twofacets::claims
