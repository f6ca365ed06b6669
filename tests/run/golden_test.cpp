// Golden traces: the first 50 steps of seed 0 of every preset on scenario S1, compared line by
// line with the fixtures in tests/data/golden/<preset>.csv. Any change to the random stream, the
// order of draws, the learner, the recency bonus or the detector shows up here.
//
// Regenerating the fixtures (only after a deliberate change of behaviour; review the diff):
//   TWOFACETS_REGENERATE_GOLDEN=1 ./build/tests/golden_test
// writes tests/data/golden/*.csv instead of comparing them, then commit them.
//
// Each row: epoch, step, state, action (N S W E), kind (move bump goal), the temperature the
// action was drawn at, the target, detected (0/1). Doubles use twofacets::formatDouble.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "config/spec.hpp"
#include "io/number.hpp"
#include "run/runner.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

constexpr std::size_t kSteps = 50;
const char* kHeader = "epoch,step,state,action,kind,temperature,target,detected";

const char* kindName(StepKind k) {
  switch (k) {
    case StepKind::Move: return "move";
    case StepKind::Bump: return "bump";
    case StepKind::Goal: return "goal";
  }
  return "?";
}

// The first kSteps steps of seed 0, from the stream runSeeds would give it.
std::vector<std::string> traceOf(const std::string& preset) {
  const RunConfig c = resolveRun(test::specDir(), "S1", preset, {});
  const Scenario s = buildScenario(c.scenario);
  std::vector<std::string> rows{kHeader};
  const TraceSink sink = [&rows](const StepTrace& t) {
    if (rows.size() > kSteps) return;
    rows.push_back(std::to_string(t.epoch) + "," + std::to_string(t.step) + "," + std::to_string(t.state) + "," +
                   kActionName[static_cast<std::size_t>(t.action)] + "," + kindName(t.kind) + "," +
                   formatDouble(t.temperature) + "," + formatDouble(t.target) + "," + (t.detected ? "1" : "0"));
  };
  (void)runSeed(s, c.agent, makeStream(c.rootSeed, s.params.name, c.agent.name, 0), &sink);
  return rows;
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool regenerating() {
  const char* v = std::getenv("TWOFACETS_REGENERATE_GOLDEN");
  return v != nullptr && std::string(v) == "1";
}

class Golden : public ::testing::TestWithParam<const char*> {};

TEST_P(Golden, FirstFiftyStepsOfSeedZeroOnS1) {
  const std::string preset = GetParam();
  const std::string path = test::dataPath("golden/" + preset + ".csv");
  const auto actual = traceOf(preset);
  ASSERT_EQ(actual.size(), kSteps + 1);
  if (regenerating()) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    for (const auto& l : actual) out << l << '\n';
    ASSERT_TRUE(out.good()) << "cannot write " << path;
    GTEST_SKIP() << "wrote " << path;
  }
  const auto expected = readLines(path);
  ASSERT_EQ(expected.size(), actual.size()) << path << " (regenerate with TWOFACETS_REGENERATE_GOLDEN=1)";
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(actual[i], expected[i]) << path << " line " << i + 1;
}

TEST_P(Golden, TraceIsReproducible) {
  EXPECT_EQ(traceOf(GetParam()), traceOf(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Presets, Golden,
                         ::testing::Values("q_tmin0.05", "q_tmin1.5", "q_tmin2", "rbe", "dae", "rbdae"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           for (char& ch : name)
                             if (ch == '.') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace twofacets
