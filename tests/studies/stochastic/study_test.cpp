// The stochastic study's plan and statistics (spec/algorithms.md Y5): the plan reader refuses
// bad plans at file:line:col; the quiet-epoch summaries and the alarm row computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "run/plan.hpp"
#include "studies/stochastic/study.hpp"
#include "studies/stochastic/plan.hpp"
#include "test_util.hpp"

namespace twofacets::study {
namespace {

StudyContext contextFor(const std::string& figures) {
  StudyContext ctx;
  ctx.specDir = test::specDir();
  ctx.plan = loadPlan(figures, ctx.specDir);
  ctx.seeds = ctx.plan.testSeeds;
  return ctx;
}

const char* kGood = R"(slips = [0, 0.1]
bootstrap = 200
power_replicates = 10
quiet = "20-80"
[[alarm]]
agent = "dae"
twin = "q_tmin0.05"
[[alarm]]
agent = "rbdae"
twin = "rbe"
[figure]
agents = ["rbe", "rbdae"]
)";

TEST(StochasticPlan, ReadsThePlan) {
  test::TempDir dir;
  const auto ctx = contextFor(test::dataPath("plans/slip.toml"));
  const auto plan = loadStochasticPlan(dir.write("s.toml", kGood), ctx);
  ASSERT_EQ(plan.slips.size(), 2u);
  EXPECT_EQ(slipPointId(plan.slips[0]), "p0");
  EXPECT_EQ(slipSets(plan.slips[1]), std::vector<std::string>{"dynamics.slip=0.1"});
  EXPECT_EQ(plan.quiet.first, 20);
  EXPECT_EQ(plan.quiet.last, 80);
  ASSERT_EQ(plan.alarms.size(), 2u);
  EXPECT_EQ(plan.alarms[1].twin, "rbe");
  EXPECT_EQ(plan.figureAgents, (std::vector<std::string>{"rbe", "rbdae"}));
  // The study's own plan loads against the figures plan.
  const auto real = loadStochasticPlan(std::string(TWOFACETS_REPRODUCE_DIR) + "/stochastic.toml",
                                       contextFor(std::string(TWOFACETS_REPRODUCE_DIR) + "/figures.toml"));
  EXPECT_EQ(real.slips.front().text, "0");
  EXPECT_EQ(real.slips.back().text, "0.2");
}

TEST(StochasticPlan, RefusesBadPlansAtTheirPosition) {
  test::TempDir dir;
  const auto ctx = contextFor(test::dataPath("plans/slip.toml"));
  auto refused = [&](const std::string& from, const std::string& to, const std::string& why) {
    std::string text = kGood;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = dir.write("bad.toml", text);
    const std::string msg = test::inputErrorOf([&] { (void)loadStochasticPlan(path, ctx); });
    EXPECT_TRUE(std::regex_search(msg, std::regex("^" + path + ":[0-9]+:[0-9]+: "))) << msg;
    EXPECT_NE(msg.find(why), std::string::npos) << msg;
    EXPECT_TRUE(test::oneLine(msg)) << msg;
  };
  refused("quiet =", "colour = 1\nquiet =", "unknown key 'colour'");
  refused("slips = [0, 0.1]", "slips = [0, 1.5]", "slips 1.5 is out of range");
  refused("slips = [0, 0.1]", "slips = [-0.1, 0.1]", "out of range");
  refused("slips = [0, 0.1]", "slips = [0.1, 0]", "strictly increasing");
  refused("slips = [0, 0.1]", "slips = [0, nan]", "out of range");
  refused("slips = [0, 0.1]", "slips = []", "non-empty array");
  refused("quiet = \"20-80\"", "quiet = \"20-81\"", "quiet must end before epoch 81");
  refused("quiet = \"20-80\"", "quiet = \"x\"", "expected A-B");
  refused("agent = \"dae\"", "agent = \"rbe\"", "has no detector");
  refused("twin = \"q_tmin0.05\"", "twin = \"rbdae\"", "has a detector");
  refused("agent = \"dae\"\ntwin = \"q_tmin0.05\"", "agent = \"rbdae\"\ntwin = \"rbe\"", "named twice");
  // Issue 23: the twin is the agent without its detector, and a figure agent is drawn once.
  refused("twin = \"rbe\"", "twin = \"q_tmin0.05\"", "is not 'rbdae' without its detector (recency.enabled");
  refused("agents = [\"rbe\", \"rbdae\"]", "agents = [\"rbe\", \"rbdae\", \"rbe\"]", "named twice");
  refused("agent = \"dae\"", "agent = \"nobody\"", "run by no pair");
  refused("agents = [\"rbe\", \"rbdae\"]", "agents = [\"dynaq\"]", "run by no pair");
  refused("bootstrap = 200", "bootstrap = 5", "whole number from 100");
}

std::vector<EpochRecord> epochs(int n, int steps, int detectEvery) {
  std::vector<EpochRecord> out;
  for (int e = 1; e <= n; ++e)
    out.push_back({e, 0, steps + e % 3, true, 0.0, detectEvery > 0 && e % detectEvery == 0 ? 2 : 0, 0.05, 1.0});
  return out;
}

TEST(StochasticAlarms, QuietSeedByHand) {
  // Epochs 20-80: 61 epochs; steps 10 + e % 3; a detection (2 of them) every 10th epoch.
  const QuietSeed q = quietSeed(epochs(200, 10, 10), {20, 80});
  double steps = 0;
  for (int e = 20; e <= 80; ++e) steps += 10 + e % 3;
  EXPECT_DOUBLE_EQ(q.steps, steps / 61);
  EXPECT_DOUBLE_EQ(q.alarmShare, 7.0 / 61);  // epochs 20, 30, ..., 80
  EXPECT_DOUBLE_EQ(q.detections, 14.0 / 61);
}

TEST(StochasticAlarms, AlarmRowAndItsWelchInterval) {
  const std::vector<QuietSeed> agent{{20, 0.1, 0.2}, {22, 0.3, 0.4}, {24, 0.2, 0.2}};
  const std::vector<QuietSeed> twin{{18, 0, 0}, {19, 0, 0}, {20, 0, 0}, {21, 0, 0}};
  const AlarmRow r = alarmRow(agent, twin);
  EXPECT_EQ(r.seeds, 3);
  EXPECT_NEAR(r.alarmShare, 0.2, 1e-15);
  EXPECT_NEAR(r.detectionsPerEpoch, 0.8 / 3, 1e-15);
  EXPECT_DOUBLE_EQ(r.stepsAgent, 22);
  EXPECT_DOUBLE_EQ(r.stepsTwin, 19.5);
  EXPECT_DOUBLE_EQ(r.cost, 2.5);
  // By hand: va = 4/3, vt = (5/3)/4; se = sqrt(4/3 + 5/12) = sqrt(1.75); df = 1.75^2 /
  // ((4/3)^2 / 2 + (5/12)^2 / 3) = 3.0625 / (0.888889 + 0.0578704) = 3.2347; t(0.975, 3.2347) = 3.0557.
  const double half = (r.costHigh - r.costLow) / 2;
  EXPECT_NEAR(half, 3.0557 * std::sqrt(1.75), 1e-3);
  EXPECT_NEAR((r.costHigh + r.costLow) / 2, 2.5, 1e-12);
  // The share's t interval: sd 0.1, n 3, t(0.975, 2) = 4.3027.
  EXPECT_NEAR((r.alarmHigh - r.alarmLow) / 2, 4.3027 * 0.1 / std::sqrt(3.0), 1e-4);
}

}  // namespace
}  // namespace twofacets::study
