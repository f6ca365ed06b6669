// src/claims/verdict.hpp and evaluate.hpp: the three verdicts, on the rule and end to end on the
// synthetic results in data/results (see data/claims_verdicts.toml).
#include "claims/verdict.hpp"

#include <gtest/gtest.h>

#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "claims_test_util.hpp"

namespace twofacets::claims {
namespace {

TEST(Verdict, RuleInTheClaimedDirection) {
  using D = Direction;
  EXPECT_EQ(decideVerdict(0.01, 0.05, {2, 5}, 1, D::greater), Verdict::reproduced);
  EXPECT_EQ(decideVerdict(0.2, 0.05, {2, 5}, 1, D::greater), Verdict::inconclusive);  // p fails
  EXPECT_EQ(decideVerdict(0.01, 0.05, {0.5, 5}, 1, D::greater), Verdict::inconclusive);  // straddles
  EXPECT_EQ(decideVerdict(0.01, 0.05, {0.2, 0.9}, 1, D::greater), Verdict::notReproduced);  // too small
  EXPECT_EQ(decideVerdict(0.9, 0.05, {-3, -1}, 0, D::greater), Verdict::notReproduced);  // contradicted
  EXPECT_EQ(decideVerdict(0.9, 0.05, {0, 0}, 0, D::greater), Verdict::notReproduced);  // exactly none
  // less: the interval must lie below -min_effect.
  EXPECT_EQ(decideVerdict(0.01, 0.05, {-5, -2}, 1, D::less), Verdict::reproduced);
  EXPECT_EQ(decideVerdict(0.01, 0.05, {-5, -0.5}, 1, D::less), Verdict::inconclusive);
  EXPECT_EQ(decideVerdict(0.01, 0.05, {-0.9, 3}, 1, D::less), Verdict::notReproduced);
}

Evaluation evaluate(const std::string& claimsFile, int threads = 1) {
  EvaluateOptions o;
  o.rootSeed = 2006;
  o.powerReplicates = 200;
  o.threads = threads;
  return evaluateClaims(readClaimsFile(test::dataPath(std::string("claims/") + claimsFile)), test::sealedResults(), o);
}

TEST(Verdict, EachVerdictOnSyntheticResults) {
  const auto ev = evaluate("claims_verdicts.toml");
  ASSERT_EQ(ev.results.size(), 4u);
  const auto& r = ev.results[0];  // slow > fast by at least 5: the difference is 41.05
  EXPECT_EQ(r.claim.id, "R");
  EXPECT_EQ(r.verdict, Verdict::reproduced);
  EXPECT_NEAR(r.effect, 41.05, 1e-9);  // 52.5 - 11.45 (per-seed means of four epochs)
  EXPECT_GT(r.ci.low, 5.0);
  EXPECT_LT(r.pAdjusted, 1e-10);
  EXPECT_EQ(r.groups[0].values.size(), 20u);
  // At min_effect + 0.5 s, tested against the boundary 5 with 20 seeds: neither the size nor 1.
  EXPECT_GT(r.power.atAlternative.power, 0.2);
  EXPECT_LT(r.power.atAlternative.power, 0.95);
  EXPECT_GT(r.power.mde, 5.0);  // beyond min_effect 5, in its own units
  EXPECT_LT(r.power.mde, r.effect);
  EXPECT_EQ(ev.results[1].verdict, Verdict::notReproduced);  // fast > slow: contradicted
  EXPECT_LT(ev.results[1].ci.high, 0.0);
  EXPECT_NEAR(ev.results[1].test.probabilityOfImprovement, 0.0, 1e-12);
  EXPECT_EQ(ev.results[2].verdict, Verdict::inconclusive);  // fast vs fast2: no difference
  EXPECT_LT(ev.results[2].ci.low, 0.0);
  EXPECT_GT(ev.results[2].ci.high, 0.0);
  EXPECT_EQ(ev.results[3].verdict, Verdict::notReproduced);  // significant but below min_effect 100
  EXPECT_LT(ev.results[3].test.p, 1e-10);
  // Holm over the family: the adjusted p-values are >= the raw ones.
  for (const auto& x : ev.results) EXPECT_GE(x.pAdjusted, x.test.p);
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
  EXPECT_NE(csv.find("\nR,\"slow takes more steps than fast\",reproduced,"), std::string::npos) << csv;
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
