// The mechanism study's plan and rules (spec/algorithms.md Y4): the plan reader refuses bad plans
// at file:line:col; the most paper-like point's tie rule.
#include <gtest/gtest.h>

#include <regex>

#include "run/plan.hpp"
#include "studies/mechanism/study.hpp"
#include "studies/mechanism/plan.hpp"
#include "test_util.hpp"

namespace twofacets::study {
namespace {

// --- the plan ------------------------------------------------------------------------------

StudyContext contextFor(const std::string& figures) {
  StudyContext ctx;
  ctx.specDir = test::specDir();
  ctx.plan = loadPlan(figures, ctx.specDir);
  ctx.seeds = ctx.plan.testSeeds;
  return ctx;
}

const char* kGood = R"([grid]
floor = [0.01, 0.05]
gamma = [0.99, 0.999]
floor_agents = ["rbdae"]
[probe]
pre = "41-80"
post = "81-200"
seeds = 50
[claims]
bootstrap = 200
power_replicates = 10
[confirm]
seeds = "100-109"
test_seeds = "110-119"
)";

TEST(MechanismPlan, ReadsTheGrid) {
  test::TempDir dir;
  const auto ctx = contextFor(test::dataPath("plans/tiny.toml"));
  const auto plan = loadMechanismPlan(dir.write("m.toml", kGood), ctx);
  ASSERT_EQ(plan.floors.size(), 2u);
  EXPECT_EQ(plan.floors[0].text, "0.01");
  EXPECT_EQ(plan.gammas[1].text, "0.999");
  EXPECT_EQ(gridPointId(plan.floors[0], plan.gammas[1]), "f0.01-g0.999");
  EXPECT_EQ(plan.floorAgents, std::vector<std::string>{"rbdae"});
  EXPECT_EQ(plan.post.first, 81);
  EXPECT_EQ(plan.probeSeeds, 50u);
  EXPECT_EQ(plan.bootstrap, 200u);
  EXPECT_EQ(plan.confirmSeeds.first, 100u);
  EXPECT_EQ(gridAgentSets(plan, plan.floors[0]).front().second, std::vector<std::string>{"temperature.floor=0.01"});
  // The study's own plan loads against the figures plan.
  const auto real = loadMechanismPlan(std::string(TWOFACETS_REPRODUCE_DIR) + "/mechanism.toml",
                                      contextFor(std::string(TWOFACETS_REPRODUCE_DIR) + "/figures.toml"));
  EXPECT_EQ(real.floors.front().text, "0.001");
  EXPECT_EQ(real.gammas.back().text, "0.999");
}

// Each bad plan is refused with one line starting file:line:col, naming what is wrong.
TEST(MechanismPlan, RefusesBadPlansAtTheirPosition) {
  test::TempDir dir;
  const auto ctx = contextFor(test::dataPath("plans/tiny.toml"));
  auto refused = [&](const std::string& from, const std::string& to, const std::string& why) {
    std::string text = kGood;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = dir.write("bad.toml", text);
    const std::string msg = test::inputErrorOf([&] { (void)loadMechanismPlan(path, ctx); });
    EXPECT_TRUE(std::regex_search(msg, std::regex("^" + path + ":[0-9]+:[0-9]+: "))) << msg;
    EXPECT_NE(msg.find(why), std::string::npos) << msg;
    EXPECT_TRUE(test::oneLine(msg)) << msg;
  };
  refused("[probe]", "colour = 1\n[probe]", "unknown key 'colour'");
  refused("floor = [0.01, 0.05]", "floor = [0, 0.05]", "floor 0 is out of range");
  refused("floor = [0.01, 0.05]", "floor = [0.01, 12]", "floor 12 is out of range");
  refused("floor = [0.01, 0.05]", "floor = [-0.01, 0.05]", "out of range");
  refused("gamma = [0.99, 0.999]", "gamma = [0.99, 1]", "gamma 1 is out of range");
  refused("gamma = [0.99, 0.999]", "gamma = [0.99, 1.5]", "out of range");
  refused("floor = [0.01, 0.05]", "floor = [0.05, 0.01]", "strictly increasing");
  refused("floor = [0.01, 0.05]", "floor = [\"a\"]", "must be a number");
  refused("floor_agents = [\"rbdae\"]", "floor_agents = [\"rbe\"]", "run by no pair");
  refused("floor_agents = [\"rbdae\"]", "floor_agents = [\"rbdae\", \"rbdae\"]", "named twice");
  refused("post = \"81-200\"", "post = \"81-900\"", "ends after epoch 200");
  refused("post = \"81-200\"", "post = \"x\"", "expected A-B");
  refused("bootstrap = 200", "bootstrap = 5", "whole number from 100");
  refused("seeds = 50", "seeds = 0", "whole number from 1");
  refused("test_seeds = \"110-119\"", "test_seeds = \"105-119\"", "overlaps seeds");
  refused("[claims]\nbootstrap = 200\npower_replicates = 10\n", "", "lacks the key 'claims'");
}

GridPoint point(double floor, double gamma, int reproduced, int notReproduced) {
  GridPoint g;
  g.floor = {floor, std::to_string(floor)};
  g.gamma = {gamma, std::to_string(gamma)};
  g.counts.reproduced = reproduced;
  g.counts.notReproduced = notReproduced;
  return g;
}

TEST(MechanismStudy, MostPaperLikeBreaksTiesByNotReproducedThenGammaThenFloor) {
  EXPECT_EQ(mostPaperLike({point(0.01, 0.9, 9, 5), point(0.05, 0.9, 10, 9)}), 1u);
  EXPECT_EQ(mostPaperLike({point(0.01, 0.9, 10, 5), point(0.05, 0.9, 10, 9)}), 0u);
  EXPECT_EQ(mostPaperLike({point(0.01, 0.99, 10, 5), point(0.05, 0.9, 10, 5)}), 0u);
  EXPECT_EQ(mostPaperLike({point(0.01, 0.99, 10, 5), point(0.05, 0.99, 10, 5)}), 1u);
}

}  // namespace
}  // namespace twofacets::study
