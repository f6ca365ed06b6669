// Resolved parameters (src/config/params.hpp, src/config/spec.hpp): presets and scenarios by
// name or path, --set overrides, range checks and their messages.
#include "config/params.hpp"

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <filesystem>

#include "config/spec.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;
using test::inputErrorOf;
using test::specDir;

RunConfig resolve(const std::string& scenario, const std::string& agent,
                  const std::vector<std::string>& sets = {}) {
  return resolveRun(specDir(), scenario, agent, sets);
}

std::string resolveError(const std::vector<std::string>& sets, const std::string& agent = "rbdae",
                         const std::string& scenario = "S1") {
  return inputErrorOf([&] { (void)resolve(scenario, agent, sets); });
}

std::string normal(const std::string& p) {
  return std::filesystem::path(p).lexically_normal().string();
}

TEST(Params, PaperValuesOfRbdaeOnS1) {
  const RunConfig c = resolve("S1", "rbdae");
  const AgentParams& a = c.agent;
  EXPECT_EQ(a.name, "rbdae");
  EXPECT_EQ(a.temperature.t0, 9.0);
  EXPECT_EQ(a.temperature.decay, 0.9);
  EXPECT_EQ(a.temperature.floor, 0.05);
  EXPECT_EQ(a.temperature.reset, TemperatureReset::Run);
  EXPECT_EQ(a.qInit.low, 0.0);
  EXPECT_EQ(a.qInit.high, 1.0);
  EXPECT_EQ(a.gamma, 0.999);
  EXPECT_EQ(a.rate.initial, 1.0);
  EXPECT_EQ(a.rate.decay, 1.0);
  EXPECT_EQ(a.rate.floor, 0.0);
  EXPECT_TRUE(a.recency.enabled);
  EXPECT_EQ(a.recency.weight, 0.001);
  EXPECT_EQ(a.recency.decay, 0.8);
  EXPECT_EQ(a.recency.scope, RecencyScope::Global);
  EXPECT_TRUE(a.detector.enabled);
  EXPECT_EQ(a.detector.test, DetectorTest::Calibrated);
  EXPECT_EQ(a.detector.alpha, 0.05);
  EXPECT_EQ(a.detector.window, 3);
  EXPECT_EQ(a.detector.memory, 10);
  EXPECT_EQ(a.detector.zeroVariance, ZeroVariance::Limit);
  EXPECT_EQ(a.detector.clear, DetectClear::Pair);
  EXPECT_EQ(a.detector.when, DetectWhen::Floor);
  EXPECT_TRUE(a.detector.resetRate);
  const ScenarioParams& s = c.scenario;
  EXPECT_EQ(s.name, "S1");
  EXPECT_EQ(s.mazeBefore, normal(specDir() + "/mazes/M1.maze"));
  EXPECT_EQ(s.mazeAfter, normal(specDir() + "/mazes/M2.maze"));
  EXPECT_EQ(s.changeEpoch, 81);
  EXPECT_EQ(s.epochs, 200);
  EXPECT_EQ(s.cap, 5000);
  EXPECT_TRUE(s.cappedCounts);
  EXPECT_EQ(s.rewards.move, 0.0);
  EXPECT_EQ(s.rewards.bump, -2.0);
  EXPECT_EQ(s.rewards.goal, 10.0);
  EXPECT_EQ(s.path, PathReading::Mean);
  EXPECT_EQ(c.rootSeed, 2006u);
}

TEST(Params, FilesReadAreListed) {
  const RunConfig c = resolve("S2", "dae");
  EXPECT_EQ(c.scenario.mazeAfter, normal(specDir() + "/mazes/M3.maze"));
  const std::vector<std::string> expected{
      specDir() + "/agents/base.toml",    specDir() + "/agents/dae.toml",
      specDir() + "/scenarios/base.toml", specDir() + "/scenarios/S2.toml",
      specDir() + "/run.toml",            normal(specDir() + "/mazes/M1.maze"),
      normal(specDir() + "/mazes/M3.maze")};
  EXPECT_EQ(c.files, expected);
}

TEST(Params, PresetsDifferOnlyWhereTheirFilesSay) {
  const AgentParams q005 = resolve("S1", "q_tmin0.05").agent;
  EXPECT_EQ(q005.temperature.floor, 0.05);
  EXPECT_FALSE(q005.recency.enabled);
  EXPECT_FALSE(q005.detector.enabled);
  EXPECT_EQ(resolve("S1", "q_tmin1.5").agent.temperature.floor, 1.5);
  EXPECT_EQ(resolve("S1", "q_tmin2").agent.temperature.floor, 2.0);
  const AgentParams rbe = resolve("S1", "rbe").agent;
  EXPECT_TRUE(rbe.recency.enabled);
  EXPECT_FALSE(rbe.detector.enabled);
  const AgentParams dae = resolve("S1", "dae").agent;
  EXPECT_FALSE(dae.recency.enabled);
  EXPECT_TRUE(dae.detector.enabled);
  EXPECT_EQ(dae.temperature.floor, 0.05);
}

TEST(Params, SetOverridesBothLayers) {
  const RunConfig c = resolve("S1", "rbe",
                              {"epoch.cap=10", "temperature.t0=4.5", "recency.scope=state",
                               "epoch.capped_counts=false", "metrics.path=canonical"});
  EXPECT_EQ(c.scenario.cap, 10);
  EXPECT_FALSE(c.scenario.cappedCounts);
  EXPECT_EQ(c.scenario.path, PathReading::Canonical);
  EXPECT_EQ(c.agent.temperature.t0, 4.5);
  EXPECT_EQ(c.agent.recency.scope, RecencyScope::State);
  EXPECT_EQ(c.scenarioLayer.settings.origin("epoch.cap"), "--set epoch.cap=10");
}

TEST(Params, SetUnknownKey) {
  EXPECT_EQ(resolveError({"temperature.t1=3"}), "--set temperature.t1=3: unknown key 'temperature.t1'");
  EXPECT_EQ(resolveError({"epoch=3"}), "--set epoch=3: unknown key 'epoch'");
}

TEST(Params, SetMalformedAssignment) {
  EXPECT_EQ(resolveError({"temperature.t0"}), "--set temperature.t0: expected key=value");
  EXPECT_EQ(resolveError({"=3"}), "--set =3: expected key=value");
}

TEST(Params, SetNonFiniteValue) {
  EXPECT_EQ(resolveError({"temperature.t0=inf"}), "--set temperature.t0=inf: the value must be finite");
  EXPECT_EQ(resolveError({"learning.gamma=nan"}), "--set learning.gamma=nan: the value must be finite");
  EXPECT_EQ(resolveError({"reward.goal=-inf"}), "--set reward.goal=-inf: the value must be finite");
}

TEST(Params, OutOfRangeValuesNameTheKey) {
  EXPECT_EQ(resolveError({"temperature.floor=0"}),
            "--set temperature.floor=0: temperature.floor = 0: must be in (0, 9]");
  EXPECT_EQ(resolveError({"learning.gamma=1"}),
            "--set learning.gamma=1: learning.gamma = 1: must be in [0, 1)");
  EXPECT_EQ(resolveError({"detector.alpha=1.5"}),
            "--set detector.alpha=1.5: detector.alpha = 1.5: must be in (0, 1)");
  EXPECT_EQ(resolveError({"detector.window=0"}),
            "--set detector.window=0: detector.window = 0: must be a whole number from 1 to 64");
  EXPECT_EQ(resolveError({"temperature.floor=10"}),  // above T0 = 9
            "--set temperature.floor=10: temperature.floor = 10: must be in (0, 9]");
  EXPECT_THAT(resolveError({"temperature.decay=1.1"}), StartsWith("--set temperature.decay=1.1: temperature.decay = 1.1: "));
  EXPECT_THAT(resolveError({"epoch.cap=0"}), StartsWith("--set epoch.cap=0: epoch.cap = 0: "));
  EXPECT_THAT(resolveError({"reward.goal=0"}), StartsWith("--set reward.goal=0: reward.goal = 0: "));
  EXPECT_THAT(resolveError({"reward.bump=1"}), StartsWith("--set reward.bump=1: reward.bump = 1: "));
  EXPECT_THAT(resolveError({"q_init.high=-1"}), StartsWith("--set q_init.high=-1: q_init.high = -1: "));
  EXPECT_THAT(resolveError({"recency.decay=2"}), StartsWith("--set recency.decay=2: recency.decay = 2: "));
}

TEST(Params, RangeOfOneKeyDependsOnAnother) {
  // The floor's range follows T0; the change epoch's follows the epoch count.
  EXPECT_NO_THROW((void)resolve("S1", "rbe", {"temperature.t0=20", "temperature.floor=10"}));
  const std::string msg = resolveError({"epoch.count=50"});
  EXPECT_THAT(msg, StartsWith(specDir() + "/scenarios/base.toml:"));
  EXPECT_THAT(msg, HasSubstr("maze.change_epoch = 81: must be a whole number from 1 to 51"));
  EXPECT_NO_THROW((void)resolve("S1", "rbe", {"epoch.count=50", "maze.change_epoch=51"}));
}

TEST(Params, CalibratedTestNeedsThreeObservations) {
  EXPECT_THAT(resolveError({"detector.window=1", "detector.memory=1"}),
              HasSubstr("detector.memory = 1: the calibrated test needs window + memory >= 3"));
  EXPECT_NO_THROW((void)resolve("S1", "dae", {"detector.window=1", "detector.memory=1", "detector.test=as-printed"}));
}

TEST(Params, ChoiceValues) {
  EXPECT_EQ(resolveError({"recency.scope=pair"}),
            "--set recency.scope=pair: recency.scope = pair: expected global or state");
  EXPECT_THAT(resolveError({"temperature.reset=never"}), HasSubstr("expected run or episode"));
  EXPECT_THAT(resolveError({"detector.test=t"}), HasSubstr("expected calibrated or as-printed"));
  EXPECT_THAT(resolveError({"metrics.path=all"}), HasSubstr("expected mean, union or canonical"));
  EXPECT_EQ(resolve("S1", "rbe", {"temperature.reset=episode"}).agent.temperature.reset,
            TemperatureReset::Episode);
}

// E3, A21: the slip is a probability; the reading of V* one of two words.
TEST(Params, SlipAndItsValues) {
  EXPECT_EQ(resolve("S1", "dae", {}).scenario.slip, 0.0);
  EXPECT_EQ(resolve("S1", "dae", {"dynamics.slip=0.1"}).scenario.slip, 0.1);
  EXPECT_EQ(resolve("S1", "dae", {"dynamics.slip=1"}).scenario.slip, 1.0);
  EXPECT_THAT(resolveError({"dynamics.slip=1.5"}), HasSubstr("dynamics.slip = 1.5: must be in [0, 1]"));
  EXPECT_THAT(resolveError({"dynamics.slip=-0.1"}), HasSubstr("must be in [0, 1]"));
  EXPECT_THAT(resolveError({"dynamics.slip=nan"}), HasSubstr("dynamics.slip"));
  EXPECT_THAT(resolveError({"dynamics.slip=x"}), HasSubstr("dynamics.slip"));
  EXPECT_EQ(resolve("S1", "dae", {}).scenario.slipValues, SlipValues::Slippery);
  EXPECT_EQ(resolve("S1", "dae", {"metrics.slip_values=deterministic"}).scenario.slipValues, SlipValues::Deterministic);
  EXPECT_THAT(resolveError({"metrics.slip_values=both"}), HasSubstr("expected slippery or deterministic"));
}

TEST(Params, UnknownPresetListsTheKnownOnes) {
  EXPECT_EQ(resolveError({}, "nope"),
            "--agent: unknown agent preset 'nope' (known: action_bonus, dae, dynaq, dynaq_plus, egreedy_q, q_tmin0.05, q_tmin1.5, q_tmin2, rbdae, rbe)");
  EXPECT_THAT(resolveError({}, "base"), StartsWith("--agent: unknown agent preset 'base' (known: "));
  EXPECT_EQ(resolveError({}, "rbe", "S9"), "--scenario: unknown scenario 'S9' (known: S1, S2, blocking, shortcut)");
  EXPECT_EQ(knownNames(specDir() + "/scenarios"), (std::vector<std::string>{"S1", "S2", "blocking", "shortcut"}));
}

TEST(Params, MissingPresetOrScenarioFile) {
  test::TempDir dir;
  const std::string missing = dir.path() + "/nope.toml";
  EXPECT_EQ(resolveError({}, missing), "--agent: no such file '" + missing + "'");
  EXPECT_EQ(resolveError({}, "rbe", missing), "--scenario: no such file '" + missing + "'");
}

TEST(Params, UnknownKeyInAPresetFile) {
  test::TempDir dir;
  const std::string preset = dir.write("mine.toml", "# mine\n[recency]\nenabled = true\nbonus = 2.0\n");
  const std::string msg = resolveError({}, preset);
  EXPECT_THAT(msg, StartsWith(preset + ":4:"));
  EXPECT_THAT(msg, HasSubstr(": unknown key 'recency.bonus'"));
  EXPECT_TRUE(test::oneLine(msg));
}

TEST(Params, PresetByPath) {
  test::TempDir dir;
  const std::string preset = dir.write("mine.toml", "[recency]\nenabled = true\nweight = 0.5\n");
  const RunConfig c = resolve("S1", preset);
  EXPECT_EQ(c.agent.name, "mine");
  EXPECT_TRUE(c.agent.recency.enabled);
  EXPECT_EQ(c.agent.recency.weight, 0.5);
}

TEST(Params, OutOfRangeValueInAPresetFileNamesItsPosition) {
  test::TempDir dir;
  const std::string preset = dir.write("mine.toml", "[learning]\ngamma = 1.0\n");
  EXPECT_EQ(resolveError({}, preset), preset + ":2:9: learning.gamma = 1: must be in [0, 1)");
}

TEST(Params, ScenarioFileMazePathsAreRelativeToIt) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() + "/mine/mazes");
  dir.write("mine/mazes/a.maze", "S.G\n");
  const std::string scenario = dir.write("mine/s.toml", "[maze]\nbefore = \"mazes/a.maze\"\nafter = \"\"\n");
  const RunConfig c = resolve(scenario, "rbe");
  EXPECT_EQ(c.scenario.name, "s");
  EXPECT_EQ(c.scenario.mazeBefore, dir.path() + "/mine/mazes/a.maze");
  EXPECT_EQ(c.scenario.mazeAfter, "");
}

TEST(Params, ScenarioNeedsAFirstMaze) {
  EXPECT_EQ(resolveError({"maze.before="}), "--set maze.before=: maze.before = : a scenario needs a first maze");
}

TEST(Params, AgentFromSettingsDirectly) {
  Layered agent = loadAgentSettings(specDir(), "q_tmin1.5", "--agent");
  EXPECT_EQ(agent.name, "q_tmin1.5");
  EXPECT_EQ(agent.files.size(), 2u);
  EXPECT_TRUE(agent.settings.trySet("temperature.floor", "0.5"));
  EXPECT_EQ(agentFromSettings("x", agent.settings).temperature.floor, 0.5);
}

TEST(Params, WholeNumberInAPresetStillTakesADecimalSet) {
  // A preset writing "floor = 2" (not 2.0) for a decimal key, then --set floor=1.5.
  test::TempDir dir;
  const std::string preset = dir.write("whole.toml", "[temperature]\nfloor = 2\n");
  EXPECT_EQ(resolve("S1", preset).agent.temperature.floor, 2.0);
  EXPECT_NO_THROW((void)resolve("S1", preset, {"temperature.floor=1.5"}));
}

// Issue 17: a preset's or scenario's name is its file's stem, and it is written unquoted into
// epochs.csv: `--agent dir/my,agent.toml` shifted every column of its rows. Such names are
// refused when the file is chosen (spec/algorithms.md R1 gives the allowed set).
TEST(Params, NamesOutsideTheSafeSetAreRefused) {
  test::TempDir dir;
  const auto agentError = [&](const std::string& file) {
    const std::string preset = dir.write(file, "[recency]\nenabled = true\n");
    return resolveError({}, preset);
  };
  const std::string allowed = " (allowed: A-Z a-z 0-9 . _ -) (spec/algorithms.md R1)";
  EXPECT_EQ(agentError("my,agent.toml"),
            "--agent " + dir.path() + "/my,agent.toml: the agent preset's name 'my,agent' holds ','" + allowed);
  EXPECT_EQ(agentError("my\"agent.toml"),
            "--agent " + dir.path() + "/my\"agent.toml: the agent preset's name 'my\"agent' holds '\"'" + allowed);
  EXPECT_EQ(agentError("my agent.toml"),
            "--agent " + dir.path() + "/my agent.toml: the agent preset's name 'my agent' holds ' '" + allowed);
  // A line break is shown escaped, never as a second line; the name is not repeated.
  const std::string lf = agentError("my\nagent.toml");
  EXPECT_EQ(lf, "--agent " + dir.path() + "/my\\nagent.toml: the agent preset's name holds byte 10" + allowed);
  EXPECT_TRUE(test::oneLine(lf));
  EXPECT_THAT(agentError("my\ragent.toml"), HasSubstr("name holds byte 13"));
  EXPECT_THAT(agentError("caf\xc3\xa9.toml"), HasSubstr("name holds byte 195"));
  EXPECT_THAT(agentError("-agent.toml"), HasSubstr("name '-agent' must start with a letter or a digit"));
  EXPECT_THAT(agentError(std::string(65, 'a') + ".toml"), HasSubstr("is longer than 64 characters"));
  const std::string scenario = dir.write("s;1.toml", "");
  EXPECT_EQ(resolveError({}, "rbe", scenario),
            "--scenario " + scenario + ": the scenario's name 's;1' holds ';'" + allowed);
  // The allowed set: letters, digits, '.', '_', '-'.
  const std::string good = dir.write("My_agent-2.0.toml", "[recency]\nenabled = true\n");
  EXPECT_EQ(resolve("S1", good).agent.name, "My_agent-2.0");
}

// The maze column of epochs.csv is the maze file's stem: the same rule, at the key that set it.
TEST(Params, MazeNamesOutsideTheSafeSetAreRefused) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() + "/mine/mazes");
  dir.write("mine/mazes/a,b.maze", "S.G\n");
  const std::string scenario = dir.write("mine/s.toml", "[maze]\nbefore = \"mazes/a,b.maze\"\nafter = \"\"\n");
  EXPECT_EQ(resolveError({}, "rbe", scenario),
            scenario + ":2:10: maze.before = mazes/a,b.maze: the maze file's name 'a,b' holds ',' (allowed: A-Z a-z 0-9 . _ -)");
  EXPECT_THAT(resolveError({"maze.after=x/M\"2.maze"}), StartsWith("--set maze.after=x/M\"2.maze: maze.after = "));
}

TEST(Params, NameProblem) {
  EXPECT_EQ(nameProblem("q_tmin0.05"), "");
  EXPECT_EQ(nameProblem("S1"), "");
  EXPECT_EQ(nameProblem("9"), "");
  EXPECT_EQ(nameProblem(std::string(64, 'x')), "");
  EXPECT_EQ(nameProblem(""), "name is empty");
  EXPECT_EQ(nameProblem(".hidden"), "name '.hidden' must start with a letter or a digit");
  EXPECT_EQ(nameProblem("_x"), "name '_x' must start with a letter or a digit");
  EXPECT_EQ(nameProblem("a/b"), "name 'a/b' holds '/' (allowed: A-Z a-z 0-9 . _ -)");
  EXPECT_EQ(nameProblem(std::string("a\0b", 3)), "name holds byte 0 (allowed: A-Z a-z 0-9 . _ -)");
}

// Issue 17: a root seed that does not fit was clamped to 9223372036854775807 and run.
TEST(Params, RootSeedThatDoesNotFitIsRefused) {
  test::TempDir dir;
  std::filesystem::copy(specDir(), dir.path() + "/spec", std::filesystem::copy_options::recursive);
  const std::string run = dir.write("spec/run.toml", "[run]\nroot_seed = 99999999999999999999\n");
  EXPECT_EQ(inputErrorOf([&] { (void)resolveRun(dir.path() + "/spec", "S1", "rbe", {}); }),
            run + ":2:13: 99999999999999999999 does not fit a whole number (from -9223372036854775808 to "
                  "9223372036854775807)");
  dir.write("spec/run.toml", "[run]\nroot_seed = 9223372036854775807\n");
  EXPECT_EQ(resolveRun(dir.path() + "/spec", "S1", "rbe", {}).rootSeed, 9223372036854775807ULL);
}

}  // namespace
}  // namespace twofacets
