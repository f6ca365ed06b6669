// The cross-comparison's rule (reproduce/cross.toml, src/studies/cross/study.hpp): which claims are
// substituted, how, and what the plan refuses.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "claims/claims_file.hpp"
#include "studies/cross/study.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

std::string writePlan(const test::TempDir& dir, const std::string& text) {
  const std::string path = dir.path() + "/cross.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(Cross, SubstitutesEveryNamedPaperAgentOnceForEachLearner) {
  test::TempDir dir;
  const auto plan = study::loadCrossPlan(
      writePlan(dir, "scenarios = [\"S1\", \"S2\"]\nlearners = [\"dynaq\", \"dynaq_plus\"]\nstand_for = [\"rbe\", \"dae\"]\n"), test::specDir());
  const auto paper = claims::readClaimsFile(test::specPath("claims.toml"));
  const auto cross = study::crossClaims(paper, plan);
  // Expected count from the paper's claims themselves: each slot naming rbe or dae on S1/S2, twice.
  std::size_t slots = 0;
  for (const auto& c : paper.claims)
    if (c.scenario == "S1" || c.scenario == "S2")
      for (const auto& a : c.agents) if (a == "rbe" || a == "dae") ++slots;
  ASSERT_GT(slots, 0u);
  ASSERT_EQ(cross.claims.size(), 2 * slots);
  std::set<std::string> ids;
  for (const auto& x : cross.claims) {
    EXPECT_TRUE(ids.insert(x.id).second) << x.id;
    const auto colon = x.id.find(':'), eq = x.id.find('=');
    ASSERT_NE(colon, std::string::npos);
    const std::string from = x.id.substr(colon + 1, eq - colon - 1), to = x.id.substr(eq + 1);
    const auto original = std::find_if(paper.claims.begin(), paper.claims.end(),
                                       [&](const claims::Claim& c) { return c.id == x.id.substr(0, colon); });
    ASSERT_NE(original, paper.claims.end());
    // Exactly one agent differs, from `from` to `to`; windows, threshold and test are kept.
    ASSERT_EQ(original->agents.size(), x.agents.size());
    int changed = 0;
    for (std::size_t i = 0; i < x.agents.size(); ++i)
      if (x.agents[i] != original->agents[i]) {
        ++changed;
        EXPECT_EQ(original->agents[i], from);
        EXPECT_EQ(x.agents[i], to);
      }
    EXPECT_EQ(changed, 1) << x.id;
    EXPECT_EQ(x.threshold, original->threshold);
    EXPECT_EQ(x.minEffect, original->minEffect);
    EXPECT_EQ(x.test, original->test);
    EXPECT_EQ(x.windows.size(), original->windows.size());
    EXPECT_FALSE(x.paperEffect.has_value());
  }
}

TEST(Cross, PlanRefusesUnknownPresetsRepeatsAndOverlaps) {
  test::TempDir dir;
  auto err = [&](const std::string& text) {
    const std::string path = writePlan(dir, text);
    return test::inputErrorOf([&] { study::loadCrossPlan(path, test::specDir()); });
  };
  EXPECT_THAT(err("scenarios = [\"S1\", \"S2\"]\nlearners = [\"nope\"]\nstand_for = [\"rbe\"]\n"), ::testing::HasSubstr("cross.toml:2:"));
  EXPECT_THAT(err("scenarios = [\"S7\"]\nlearners = [\"dynaq\"]\nstand_for = [\"rbe\"]\n"), ::testing::HasSubstr("unknown scenario 'S7'"));
  EXPECT_THAT(err("scenarios = [\"S1\", \"S2\"]\nlearners = [\"nope\"]\nstand_for = [\"rbe\"]\n"), ::testing::HasSubstr("unknown agent preset 'nope'"));
  EXPECT_THAT(err("scenarios = [\"S1\", \"S2\"]\nlearners = [\"dynaq\", \"dynaq\"]\nstand_for = [\"rbe\"]\n"), ::testing::HasSubstr("named twice"));
  EXPECT_THAT(err("scenarios = [\"S1\", \"S2\"]\nlearners = [\"rbe\"]\nstand_for = [\"rbe\"]\n"), ::testing::HasSubstr("both a learner"));
  EXPECT_THAT(err("scenarios = [\"S1\", \"S2\"]\nlearners = [\"dynaq\"]\nstand_for = [\"rbe\"]\nextra = 1\n"), ::testing::HasSubstr("extra"));
  EXPECT_THAT(err("scenarios = [\"S1\", \"S2\"]\nlearners = [\"dynaq\"]\n"), ::testing::HasSubstr("stand_for"));
  EXPECT_THAT(err("learners = [\"dynaq\"]\nstand_for = [\"rbe\"]\n"), ::testing::HasSubstr("scenarios"));
}

TEST(Cross, NoClaimToSubstituteIsAnError) {
  test::TempDir dir;
  const auto plan = study::loadCrossPlan(writePlan(dir, "scenarios = [\"S1\", \"S2\"]\nlearners = [\"dynaq\"]\nstand_for = [\"q_tmin2\"]\n"),
                                         test::specDir());
  auto paper = claims::readClaimsFile(test::specPath("claims.toml"));
  for (auto& c : paper.claims) c.scenario = "elsewhere";
  EXPECT_THAT(test::inputErrorOf([&] { study::crossClaims(paper, plan); }), ::testing::HasSubstr("no claim of"));
}

// The table's marks and counts read the verdicts as claims.csv writes them.
TEST(Cross, TableMarksAndCountsEachVerdict) {
  study::CrossPlan plan;
  plan.learners = {"dynaq", "dynaq_plus"};
  twofacets::CsvTable paper{"claims.csv", {"claim", "verdict", "effect"}, {{"C7", "inconclusive", "13"}}};
  twofacets::CsvTable cross{"cross.csv",
                      {"claim", "verdict", "effect"},
                      {{"C7:dae=dynaq", "not_reproduced", "-0.5"}, {"C7:dae=dynaq_plus", "reproduced", "-1.25"}}};
  const std::string t = study::crossTableTex(plan, paper, cross);
  EXPECT_THAT(t, ::testing::HasSubstr("C7 & \\texttt{dae} & ? 13 & N -0.5 & \\textbf{R} -1.2"));
  EXPECT_THAT(t, ::testing::HasSubstr("\\texttt{dynaq}: 0 reproduced, 1 not reproduced, 0 inconclusive"));
  EXPECT_THAT(t, ::testing::HasSubstr("\\texttt{dynaq\\_plus}: 1 reproduced, 0 not reproduced, 0 inconclusive"));
  cross.rows.pop_back();
  EXPECT_THAT(test::inputErrorOf([&] { study::crossTableTex(plan, paper, cross); }),
              ::testing::HasSubstr("cross.csv: no row for C7:dae=dynaq_plus"));
}

}  // namespace
}  // namespace twofacets
