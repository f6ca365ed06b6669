// W8-W9 (spec/algorithms.md): the game plan, its claims file and the claims' evaluation by the
// claims engine (Holm within the game's family).
#include <gtest/gtest.h>

#include "claims/verdict.hpp"
#include "core/error.hpp"
#include "studies/game/study.hpp"
#include "test_util.hpp"

namespace twofacets::game {
namespace {

const std::string kRepro = TWOFACETS_REPRODUCE_DIR;

TEST(GamePlan, TheProjectsPlanAndClaimsRead) {
  const GamePlan p = loadGamePlan(kRepro + "/game.toml", test::specDir());
  EXPECT_EQ(p.game.name, "coordination");
  EXPECT_EQ(p.agents.size(), 5u);
  EXPECT_EQ(p.seeds.count(), 1000u);
  ASSERT_EQ(p.claims.claims.size(), 3u);
  EXPECT_EQ(p.claims.claims[0].claim.id, "G1");
  EXPECT_EQ(p.claims.claims[0].metric, GameMetric::Recoordination);
  EXPECT_EQ(p.claims.claims[0].segments, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(p.claims.claims[2].metric, GameMetric::Payoff);
  EXPECT_EQ(p.claims.claims[2].first, 201);
  EXPECT_EQ(p.claims.claims[2].last, 1000);
  for (const auto& c : p.claims.claims) EXPECT_EQ(c.claim.family, kGameFamily);
  EXPECT_EQ(p.panels.size(), 2u);
}

std::string planError(const std::string& plan, const std::string& claims, const std::string& gameEdit = "") {
  test::TempDir dir;
  std::string game = test::readFile(test::specPath("games/coordination.toml"));
  if (!gameEdit.empty()) game += gameEdit;
  dir.write("g.toml", game);
  dir.write("c.toml", claims);
  const std::string path = dir.write("p.toml", plan);
  try {
    loadGamePlan(path, test::specDir());
  } catch (const InputError& e) {
    std::string m = e.what();
    const auto at = m.find(dir.path() + "/");  // the folder is temporary: keep the file name
    while (m.find(dir.path() + "/") != std::string::npos) m.erase(m.find(dir.path() + "/"), dir.path().size() + 1);
    (void)at;
    return m;
  }
  return "";
}

const std::string kPlan = "game = \"g.toml\"\nclaims = \"c.toml\"\nagents = [\"dae\", \"q_tmin0.05\"]\nseeds = \"0-9\"\n"
                          "test_seeds = \"0-2\"\npanels = [[\"dae\"]]\n";
const std::string kClaim = "[family]\nalpha = 0.05\nbootstrap = 1000\nconfidence = 0.95\n[[claim]]\nid = \"X\"\n"
                           "statement = \"s\"\nreason = \"r\"\nagents = [\"dae\", \"q_tmin0.05\"]\ndirection = \"less\"\n"
                           "test = \"welch\"\nmin_effect = 0\n";

TEST(GamePlan, BadPlansAndClaimsAreOneLineAtTheirPlace) {
  const std::string rec = "metric = \"recoordination\"\nsegments = [2]\n";
  EXPECT_EQ(planError(kPlan, kClaim + rec), "");
  EXPECT_EQ(planError(kPlan, kClaim + "metric = \"payoff\"\nrounds = [1, 1000]\n"), "");
  struct Case {
    std::string plan, claims, gameEdit, starts, says;
  };
  const Case cases[] = {
      {kPlan, kClaim + "metric = \"recoordination\"\nsegments = [1]\n", "", "c.toml:14:", "from 2"},
      {kPlan, kClaim + "metric = \"recoordination\"\nsegments = [5]\n", "", "c.toml:14:", "to 4"},
      {kPlan, kClaim + "metric = \"payoff\"\nrounds = [1, 4001]\n", "", "c.toml:14:", "<= game.rounds"},
      // The claims' premises (issue 23): a payoff window across a switch, a segment twice.
      {kPlan, kClaim + "metric = \"payoff\"\nrounds = [1, 4000]\n", "", "c.toml:14:", "switch at round 1001"},
      {kPlan, kClaim + "metric = \"recoordination\"\nsegments = [2, 2]\n", "", "c.toml:14:", "listed twice"},
      {kPlan, kClaim + "metric = \"score\"\n", "", "c.toml:13:", "metric must be"},
      {kPlan, kClaim + rec + "window = 3\n", "", "c.toml:15:", "unknown key 'window'"},
      {kPlan, std::string(kClaim).replace(kClaim.find("\"dae\", \"q"), 5, "\"rbe\"") + rec, "", "c.toml:9:",
       "not one of the plan's agents"},
      {kPlan + "extra = 1\n", kClaim + rec, "", "p.toml:7:", "unknown key 'extra'"},
      {std::string(kPlan).replace(kPlan.find("\"dae\", \"q"), 5, "\"nosuch\""), kClaim + rec, "", "p.toml:3:",
       "unknown agent 'nosuch'"},
      {kPlan, kClaim + rec, "gammma = 1.0\n", "g.toml:29:", "unknown key 'learning.gammma'"},
      {std::string(kPlan).replace(kPlan.find("g.toml"), 6, "nope.toml"), kClaim + rec, "", "p.toml:1:", "cannot be opened"},
  };
  for (const auto& c : cases) {
    const std::string msg = planError(c.plan, c.claims, c.gameEdit);
    EXPECT_TRUE(test::oneLine(msg)) << msg;
    EXPECT_TRUE(test::startsWith(msg, c.starts)) << c.says << ": " << msg;
    EXPECT_NE(msg.find(c.says), std::string::npos) << msg;
  }
}

GamePlan smallPlan() { return loadGamePlan(kRepro + "/game.toml", test::specDir()); }

AgentResult fake(const GamePlan& plan, const std::string& name, double base, double step) {
  AgentResult r;
  r.agent.name = name;
  for (std::uint64_t s = 0; s < 40; ++s) r.seeds.push_back(s);
  for (std::size_t c = 0; c < plan.claims.claims.size(); ++c) {
    std::vector<double> v;
    for (std::size_t i = 0; i < 40; ++i) v.push_back(base + step * static_cast<double>(i % 7));
    r.claimValues.push_back(v);
  }
  return r;
}

// The engine's verdicts on per-seed values built to decide each way: DAE far below both plain
// learners (G1, G2 reproduced); RBE above plain Q, against G3's direction (contradicted).
TEST(GameClaims, TheEnginesVerdictsFollowThePerSeedValues) {
  const GamePlan plan = smallPlan();
  std::vector<AgentResult> results{fake(plan, "q_tmin0.05", 50, 1), fake(plan, "q_tmin1.5", 60, 1),
                                   fake(plan, "dae", 20, 1), fake(plan, "rbe", 60, 1), fake(plan, "rbdae", 20, 1)};
  const auto ev = evaluateGameClaims(plan, results, StudyOptions{2006, 1, 100}, std::string(64, '0'));
  ASSERT_EQ(ev.results.size(), 3u);
  EXPECT_EQ(ev.results[0].verdict, claims::Verdict::reproduced);
  EXPECT_NEAR(ev.results[0].effect, -30, 1e-9);
  EXPECT_EQ(ev.results[1].verdict, claims::Verdict::reproduced);
  EXPECT_EQ(ev.results[2].verdict, claims::Verdict::contradicted);
  EXPECT_NEAR(ev.results[2].effect, 10, 1e-9);
  // Holm over the three: each adjusted p at least its raw p.
  for (const auto& r : ev.results) EXPECT_GE(r.pAdjusted, r.pBeyond);
}

}  // namespace
}  // namespace twofacets::game
