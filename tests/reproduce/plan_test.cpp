// reproduce/figures.toml as the sweep reads it, and the plan reader's errors
// (src/run/plan.hpp).
#include "run/plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "core/error.hpp"

namespace twofacets {
namespace {

const std::string kFigures = std::string(TWOFACETS_REPRODUCE_DIR) + "/figures.toml";

TEST(FiguresPlan, HoldsTheFiguresOfThePaper) {
  const Plan plan = loadPlan(kFigures, TWOFACETS_SPEC_DIR);
  EXPECT_EQ(plan.chunkSeeds, 50u);
  EXPECT_EQ(plan.seeds.first, 0u);
  EXPECT_EQ(plan.seeds.last, 999u);
  EXPECT_LT(plan.testSeeds.count(), 100u);
  std::vector<std::string> ids;
  for (const auto& f : plan.figures) {
    ids.push_back(f.id);
    EXPECT_FALSE(f.caption.empty()) << f.id;
    EXPECT_EQ(f.panels.size(), f.metrics.size()) << f.id;
  }
  EXPECT_EQ(ids, (std::vector<std::string>{"3", "4", "5", "6", "8a", "8b"}));
  EXPECT_EQ(plan.figures[0].agents, (std::vector<std::string>{"q_tmin0.05", "q_tmin1.5"}));
  EXPECT_EQ(plan.figures[2].metrics, (std::vector<std::string>{"steps", "estimation_error"}));
}

TEST(FiguresPlan, RunsEachDistinctPairOnceInPlanOrder) {
  const auto pairs = loadPlan(kFigures, TWOFACETS_SPEC_DIR).pairs();
  std::vector<std::string> names;
  for (const auto& p : pairs) names.push_back(p.scenario + "/" + p.agent);
  EXPECT_EQ(names, (std::vector<std::string>{"S1/q_tmin0.05", "S1/q_tmin1.5", "S1/dae", "S1/rbe", "S2/q_tmin0.05",
                                             "S2/q_tmin2", "S2/dae", "S2/rbe", "S1/rbdae", "S2/rbdae"}));
}

class PlanErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("twofacets_plan_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The message loadPlan throws for a plan whose text is `text`.
  std::string errorFor(const std::string& text) {
    const std::string path = (dir_ / "plan.toml").string();
    std::ofstream(path) << text;
    try {
      loadPlan(path, TWOFACETS_SPEC_DIR);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  static std::string plan(const std::string& top, const std::string& figure) {
    return top + "\n[[figure]]\nid = \"1\"\ncaption = \"c\"\nsection = \"3\"\nscenario = \"S1\"\n" + figure;
  }
  static constexpr const char* kTop = "chunk_seeds = 3\nseeds = \"0-9\"\ntest_seeds = \"0-1\"";
  static constexpr const char* kFigure = "agents = [\"dae\"]\nmetrics = [\"steps\"]\n";

  std::filesystem::path dir_;
};

TEST_F(PlanErrors, AGoodPlanLoads) { EXPECT_EQ(errorFor(plan(kTop, kFigure)), ""); }

// P5: a scenario under the time-step budget writes steps.csv, which no figure plan can draw.
TEST_F(PlanErrors, RefusesATimeStepBudgetScenario) {
  std::string text = plan(kTop, kFigure);
  text.replace(text.find("scenario = \"S1\""), 15, "scenario = \"blocking\"");
  const std::string msg = errorFor(text);
  EXPECT_TRUE(std::regex_match(msg, std::regex(".*plan\\.toml:8:12: scenario 'blocking' counts time steps .*"))) << msg;
}

TEST_F(PlanErrors, NameFileLineAndColumn) {
  const std::regex at(".*plan\\.toml:[0-9]+:[0-9]+: .*");
  const std::string cases[] = {
      plan(kTop, std::string(kFigure) + "colour = \"red\"\n"),             // unknown figure key
      plan(std::string(kTop) + "\nchunks = 3", kFigure),                    // unknown top key
      plan(kTop, "agents = [\"dae\", \"rbx\"]\nmetrics = [\"steps\"]\n"),   // unknown preset
      plan(kTop, "agents = [\"dae\", \"dae\"]\nmetrics = [\"steps\"]\n"),   // listed twice
      plan(kTop, "agents = [\"dae\"]\nmetrics = [\"speed\"]\n"),            // unknown metric
      plan(kTop, "agents = []\nmetrics = [\"steps\"]\n"),                   // no agents
      plan(kTop, std::string(kFigure) + "panels = [\"a\", \"b\"]\n"),       // panels != metrics
      plan("chunk_seeds = 0\nseeds = \"0-9\"\ntest_seeds = \"0-1\"", kFigure),
      plan("chunk_seeds = 3\nseeds = \"9-0\"\ntest_seeds = \"0-1\"", kFigure),
      plan("chunk_seeds = 3\nseeds = 5\ntest_seeds = \"0-1\"", kFigure),
      plan("chunk_seeds = \"3\"\nseeds = \"0-9\"\ntest_seeds = \"0-1\"", kFigure),
      "chunk_seeds = [\n",  // not TOML
  };
  for (const auto& text : cases) {
    const std::string msg = errorFor(text);
    EXPECT_TRUE(std::regex_match(msg, at)) << "message: '" << msg << "' for\n" << text;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_NE(errorFor(plan(kTop, "agents = [\"dae\", \"rbx\"]\nmetrics = [\"steps\"]\n")).find("unknown agent preset 'rbx'"),
            std::string::npos);
}

TEST_F(PlanErrors, ReportAMissingKey) {
  EXPECT_NE(errorFor("chunk_seeds = 3\nseeds = \"0-9\"\n").find("test_seeds"), std::string::npos);
  EXPECT_NE(errorFor(plan(kTop, "agents = [\"dae\"]\n")).find("metrics"), std::string::npos);
  EXPECT_NE(errorFor(kTop).find("figure"), std::string::npos);
}

TEST(PlanSeeds, DefaultsToThePlanAndNamesTheFlag) {
  const Plan plan = loadPlan(kFigures, TWOFACETS_SPEC_DIR);
  EXPECT_EQ(planSeeds(plan, "", "--seeds").last, 999u);
  EXPECT_EQ(planSeeds(plan, "test", "--seeds").last, plan.testSeeds.last);
  EXPECT_EQ(planSeeds(plan, "5-9", "--seeds").first, 5u);
  try {
    planSeeds(plan, "9-5", "--seeds");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--seeds 9-5: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace twofacets
