// The scale study's pieces (spec/algorithms.md Y6): the scaled protocol, the per-run measures
// on hand-made records, the bands, and the plan's refusals.
#include <gtest/gtest.h>

#include "run/plan.hpp"
#include "studies/scale/study.hpp"
#include "studies/scale/plan.hpp"
#include "test_util.hpp"

namespace twofacets::study {
namespace {

const std::vector<std::pair<std::string, std::string>> kAfter{{"S1", "M2"}, {"S2", "M3"}};

TEST(ScaledProtocol, ThePapersAtSevenAndTheRuleAbove) {
  const ScaleScaling s;  // 7, 5000 f^2, 200 f, change after 80 f
  const auto at = [&](int side) { return scaledProtocol(s, side); };
  EXPECT_EQ(at(7).cap, 5000);
  EXPECT_EQ(at(7).epochs, 200);
  EXPECT_EQ(at(7).changeEpoch, 81);
  EXPECT_EQ(at(15).cap, 22959);  // 5000 * 225 / 49 = 22959.18
  EXPECT_EQ(at(15).epochs, 429);  // 428.57
  EXPECT_EQ(at(15).changeEpoch, 172);
  EXPECT_EQ(at(31).cap, 98061);
  EXPECT_EQ(at(31).epochs, 886);
  EXPECT_EQ(at(31).changeEpoch, 355);
  EXPECT_EQ(at(63).cap, 405000);
  EXPECT_EQ(at(63).epochs, 1800);
  EXPECT_EQ(at(63).changeEpoch, 721);
  ScaleScaling half = s;
  half.referenceSide = 2;
  half.cap = 1;
  half.capPower = 1;
  EXPECT_EQ(scaledProtocol(half, 7).cap, 4);  // 3.5 rounds half up
}

SeedResult records(const std::vector<int>& steps, double error) {
  SeedResult r{5, {}};
  for (std::size_t i = 0; i < steps.size(); ++i)
    r.epochs.push_back({static_cast<int>(i + 1), 0, steps[i], true, error + static_cast<double>(i), 0, 0.05, 1});
  return r;
}

ScalePlan planWith(int runLength) {
  ScalePlan p;
  p.measures.tolerance = 1.5;
  p.measures.runLength = runLength;
  p.measures.finalPercent = 20;
  return p;
}

TEST(MeasureRun, ReadaptationCountsFromTheChangeAndNeedsTheRun) {
  const ScaledProtocol pr{100, 10, 4};  // epochs 4..10 after the change
  // new shortest path 10: limit 15; epochs 5, 7, 8, 9 within; the run of 3 starts at 7.
  const auto r = measureRun(planWith(3), pr, ScaleMeasure::readaptEpochs, 8, 10,
                            records({30, 30, 30, 40, 15, 16, 12, 15, 14, 90}, 1.0));
  EXPECT_EQ(r.epochsAfterChange, 4);  // 7 - 4 + 1
  EXPECT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.finalStepsRatio, (14.0 + 90.0) / 2 / 10);  // last 20 % = epochs 9-10
  EXPECT_DOUBLE_EQ(r.finalErrorPerStep, (9.0 + 10.0) / 2 / 10);
  const auto never = measureRun(planWith(3), pr, ScaleMeasure::readaptEpochs, 8, 10,
                                records({30, 30, 30, 40, 15, 16, 12, 15, 99, 14}, 1.0));
  EXPECT_EQ(never.epochsAfterChange, 8);  // censored: 7 epochs after the change + 1
  EXPECT_FALSE(never.found);
}

TEST(MeasureRun, TheShortCutIsTheFirstVisitOfTheOpenedCell) {
  const ScaledProtocol pr{100, 10, 4};
  const auto steps = records({9, 9, 9, 13, 13, 20, 12, 40, 40, 40}, 0);
  const auto r = measureRun(planWith(3), pr, ScaleMeasure::shortcutEpochs, 13, 9, steps, 6);
  EXPECT_EQ(r.epochsAfterChange, 3);  // epoch 6 - 4 + 1, whatever the steps
  EXPECT_TRUE(r.found);
  const auto none = measureRun(planWith(3), pr, ScaleMeasure::shortcutEpochs, 13, 9, steps, 0);
  EXPECT_FALSE(none.found);
  EXPECT_EQ(none.epochsAfterChange, 8);  // censored
  EXPECT_THROW((void)measureRun(planWith(3), pr, ScaleMeasure::shortcutEpochs, 13, 9, steps, 2), std::logic_error);
}

TEST(ScaleBands, MeansWithTIntervalsAndSharesWithClopperPearson) {
  std::vector<ScaleRun> runs;
  for (int i = 0; i < 4; ++i) {
    ScaleRun r;
    r.side = 15;
    r.scenario = "S2";
    r.agent = "rbe";
    r.epochsAfterChange = i;  // 0, 1, 2, 3: mean 1.5, s = 1.291
    r.found = i < 1;
    runs.push_back(r);
  }
  const auto bands = scaleBands(runs);
  ASSERT_EQ(bands.size(), 4u);
  EXPECT_EQ(bands[0].measure, "epochs_after_change");
  EXPECT_DOUBLE_EQ(bands[0].mean, 1.5);
  EXPECT_NEAR(bands[0].high - bands[0].mean, 3.182446305 * 1.290994449 / 2, 1e-8);  // t(0.975, 3) s / sqrt(4)
  EXPECT_EQ(bands[1].measure, "found");
  EXPECT_DOUBLE_EQ(bands[1].mean, 0.25);
  EXPECT_NEAR(bands[1].low, 0.006309463, 1e-8);  // Clopper-Pearson 1 of 4
  EXPECT_NEAR(bands[1].high, 0.805879550, 1e-8);
}

std::string planError(const std::string& text) {
  test::TempDir dir;
  const std::string path = dir.write("scale.toml", text);
  const Plan figures = loadPlan(std::string(TWOFACETS_REPRODUCE_DIR) + "/figures.toml", test::specDir());
  return test::inputErrorOf([&] { (void)loadScalePlan(path, figures, kAfter); });
}

const std::string kHead =
    "generator_seed = 1\n[scaling]\nreference_side = 7\ncap = 5000\ncap_power = 2\nepochs = 200\nepochs_power = 1\n"
    "change_after = 80\n[measures]\ntolerance = 1.5\nrun_length = 3\nfinal_epochs_percent = 10\n";
const std::string kSize = "[[size]]\nside = 15\nmazes = 2\nseeds = \"0-3\"\ntest_mazes = 2\ntest_seeds = \"0-1\"\n";
const std::string kClaim =
    "[[claim]]\nid = \"Z1\"\nscenario = \"S2\"\nagents = [\"rbe\", \"dae\"]\nmeasure = \"shortcut_epochs\"\n"
    "direction = \"less\"\ntest = \"paired_t\"\nsides = [15]\nstatement = \"s\"\nreason = \"r\"\n";

TEST(ScalePlanFile, TheReproducePlanLoads) {
  const Plan figures = loadPlan(std::string(TWOFACETS_REPRODUCE_DIR) + "/figures.toml", test::specDir());
  const auto p = loadScalePlan(std::string(TWOFACETS_REPRODUCE_DIR) + "/scale.toml", figures, kAfter);
  std::vector<int> sides;
  for (const auto& s : p.sizes) sides.push_back(s.side);
  EXPECT_EQ(sides, (std::vector<int>{7, 15, 31, 63}));
  ASSERT_EQ(p.claims.size(), 2u);
  EXPECT_EQ(p.claims[0].sides, (std::vector<int>{15, 31, 63}));
}

void replaceOnce(std::string& s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
}

TEST(ScalePlanFile, BadPlansAreErrorsAtTheirPlace) {
  {
    test::TempDir dir;
    const Plan figures = loadPlan(std::string(TWOFACETS_REPRODUCE_DIR) + "/figures.toml", test::specDir());
    const auto p = loadScalePlan(dir.write("scale.toml", kHead + kSize + kClaim), figures, kAfter);  // the base loads
    EXPECT_EQ(p.sizes.size(), 1u);
  }
  struct Case {
    std::string from, to, what;
  };
  const std::vector<Case> cases{
      {"side = 15", "side = 16", "maze side 16 must be odd"},
      {"side = 15", "side = 65", "must be a whole number from 7 to 63"},
      {"agents = [\"rbe\", \"dae\"]", "agents = [\"rbe\", \"q_tmin1.5\"]", "is not a pair of"},
      {"measure = \"shortcut_epochs\"", "measure = \"readapt_epochs\"", "changes to M3"},
      {"sides = [15]", "sides = [31]", "each side must be the side of a [[size]]"},
      {"sides = [15]", "sides = [15, 15]", "side listed twice"},
      {"run_length = 3", "run_length = 3\nwindow = 2", "window"},
      {"mazes = 2", "mazes = 0", "mazes"},
      {"change_after = 80", "change_after = 200", "change_after"},
      // Issue 21 item 9: the unit is the maze, the agents paired by it.
      {"test = \"paired_t\"", "test = \"mann-whitney\"", "test must be paired_t"},
      {"mazes = 2", "mazes = 1", "one maze under mazes; its unit is the maze"},
      {"test_mazes = 2", "test_mazes = 1", "one maze under test_mazes"},
  };
  for (const auto& c : cases) {
    std::string text = kHead + kSize + kClaim;
    replaceOnce(text, c.from, c.to);
    const std::string e = planError(text);
    EXPECT_NE(e.find(c.what), std::string::npos) << c.to << ": " << e;
    EXPECT_NE(e.find("scale.toml:"), std::string::npos) << e;  // file:line:col
    EXPECT_TRUE(test::oneLine(e)) << e;
  }
  EXPECT_NE(planError(kHead + kSize + kSize + kClaim).find("listed twice"), std::string::npos);
}

ScaleRun runOf(std::uint64_t triple, const std::string& agent, double epochs, bool found) {
  ScaleRun r;
  r.side = 15;
  r.triple = triple;
  r.scenario = "S2";
  r.agent = agent;
  r.epochsAfterChange = epochs;
  r.found = found;
  return r;
}

// Each maze's runs become one unit: the mean of their (censored) epochs and the share with the
// event, in triple order, other sides, scenarios and agents left out.
TEST(ScaleMazeUnits, OneUnitPerTripleFromItsRuns) {
  const std::vector<ScaleRun> runs{runOf(1, "rbe", 10, true),  runOf(0, "rbe", 4, true),   runOf(1, "rbe", 259, false),
                                   runOf(0, "rbe", 6, true),   runOf(0, "dae", 259, false), runOf(1, "rbe", 20, true),
                                   runOf(0, "rbe", 8, true)};
  std::vector<ScaleRun> other = runs;
  other[0].side = 31;
  other[1].scenario = "S1";
  const auto u = mazeUnits(runs, 15, "S2", "rbe");
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].triple, 0u);
  EXPECT_EQ(u[0].runs, 3u);
  EXPECT_DOUBLE_EQ(u[0].restrictedMean, 6.0);
  EXPECT_DOUBLE_EQ(u[0].eventShare, 1.0);
  EXPECT_EQ(u[1].triple, 1u);
  EXPECT_DOUBLE_EQ(u[1].restrictedMean, (10.0 + 259.0 + 20.0) / 3.0);
  EXPECT_DOUBLE_EQ(u[1].eventShare, 2.0 / 3.0);
  const auto o = mazeUnits(other, 15, "S2", "rbe");
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].runs, 2u);  // the S1 run left out
  EXPECT_EQ(o[1].runs, 2u);  // the side-31 run left out
  EXPECT_TRUE(mazeUnits(runs, 15, "S2", "q_tmin1.5").empty());
}

}  // namespace
}  // namespace twofacets::study
