// src/claims/views_tex.hpp: the report's table of changed verdicts and the per-claim panels,
// from claims.csv and its claims.json on the synthetic results (data/claims/claims_verdicts.toml).
#include "claims/views_tex.hpp"

#include <gtest/gtest.h>

#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "claims/verdict.hpp"
#include "claims_test_util.hpp"
#include "io/seal.hpp"

namespace twofacets::claims {
namespace {

Evaluation evaluated() {
  EvaluateOptions o;
  o.rootSeed = 2006;
  o.powerReplicates = 200;
  o.previousRule = true;
  o.aggregates = true;
  return evaluateClaims(readClaimsFile(test::dataPath("claims/claims_verdicts.toml")), test::sealedResults(), o);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ViewsTex, TheChangedVerdictsAndThePanels) {
  const auto ev = evaluated();
  const std::string csv = claimsCsv(ev);
  const auto unsealed = unsealCsv(csv, "claims.csv");
  const auto table = csvTableOf(std::string(unsealed.body), "claims.csv");
  const auto views = claimsViewsTex(ev.file, table, unsealed.seal.inputs, claimsJson(ev), "claims.json");

  // A row exactly for each claim whose class the new rule changed (counted here from the results).
  std::size_t changed = 0;
  for (const auto& r : ev.results) {
    ASSERT_TRUE(r.previous.computed) << r.claim.id;
    const bool moved = threeWayClass(verdictName(r.verdict)) != previousVerdictName(r.previous.verdict);
    changed += moved ? 1u : 0u;
    EXPECT_EQ(views.changes.find(r.claim.id + " & paper & ") != std::string::npos, moved) << r.claim.id << "\n" << views.changes;
  }
  EXPECT_EQ(count(views.changes, "\\\\\n"), changed);
  EXPECT_NE(views.defs.find("\\tfdef{changes}{changed}{" + std::to_string(changed) + "}"), std::string::npos) << views.defs;
  EXPECT_NE(views.defs.find("\\tfdef{changes}{kept}{" + std::to_string(ev.results.size() - changed) + "}"),
            std::string::npos);

  // One panel per claim; Kaplan-Meier (kind 1) exactly for the censored times.
  EXPECT_NE(views.panels.find("npanels = 5\n"), std::string::npos) << views.panels;
  for (std::size_t k = 0; k < ev.results.size(); ++k) {
    const bool km = ev.results[k].claim.estimand == Estimand::rmst;
    EXPECT_NE(views.panels.find("pkind[" + std::to_string(k + 1) + "] = " + (km ? "1" : "2") + "\n"), std::string::npos)
        << ev.results[k].claim.id;
  }
  EXPECT_EQ(views.data.rfind("panel,group,x,y\n", 0), 0u);
  // An ECDF runs from 0 to 1 per group; a survival curve starts at 1.
  EXPECT_NE(views.data.find("\n1,1,"), std::string::npos);
  EXPECT_NE(views.data.find(",1\n2,"), std::string::npos) << views.data.substr(0, 400);
}

TEST(ViewsTex, TheSidecarMustBeTheCsvs) {
  const auto ev = evaluated();
  const std::string csv = claimsCsv(ev);
  const auto unsealed = unsealCsv(csv, "claims.csv");
  const auto table = csvTableOf(std::string(unsealed.body), "claims.csv");
  const auto msg = test::inputErrorOf([&] { claimsViewsTex(ev.file, table, "0123", claimsJson(ev), "claims.json"); });
  EXPECT_NE(msg.find("claims.json: not the sidecar of claims.csv"), std::string::npos) << msg;
  // Claims run without the previous rule cannot fill the table.
  auto without = ev;
  for (auto& r : without.results) r.previous.computed = false;
  const std::string bare = claimsCsv(without);
  const auto u = unsealCsv(bare, "bare.csv");
  const auto t = csvTableOf(std::string(u.body), "bare.csv");
  EXPECT_NE(test::inputErrorOf([&] { claimsViewsTex(ev.file, t, u.seal.inputs, claimsJson(without), "bare.json"); })
                .find("has no previous verdict"),
            std::string::npos);
}

TEST(ViewsTex, WhyAVerdictChanged) {
  const std::string header = std::string(kClaimsHeader) + "\n";
  const auto table = csvTableOf(header + test::claimsRow({{"verdict", "below_margin"},
                                                          {"test", "welch"},
                                                          {"effect", "0.5"},
                                                          {"p_short_adjusted", "0.002"},
                                                          {"previous_verdict", "reproduced"},
                                                          {"previous_test", "mann-whitney"},
                                                          {"previous_effect", "1.5"},
                                                          {"previous_p_adjusted", "0.001"},
                                                          {"previous_ci_low", "1.1"},
                                                          {"previous_ci_high", "2"}}),
                                "claims.csv");
  const std::string why = verdictChangeReason(table, 0, 1.0);
  EXPECT_NE(why.find("tested on the mean by welch (was the median by mann-whitney): effect 1.5 $\\to$ 0.5"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("short of the margin 1 at $p_\\text{adj}$ = 0.002"), std::string::npos) << why;
  EXPECT_NE(why.find("before, the zero null at $p_\\text{adj}$ = 0.001 and an unadjusted 95\\% interval [1.1, 2]"),
            std::string::npos)
      << why;
}

}  // namespace
}  // namespace twofacets::claims
