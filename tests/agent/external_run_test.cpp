// P6 (spec/algorithms.md) and `run --agent-cmd` as library calls (src/agent/external_run.hpp):
// the pipe changes nothing (the echo agent through it writes the rows its policy writes in
// process), the rows do not depend on the number of agent processes, the manifest records the
// agent and is read back by the results readers, and the identity follows the agent.
#include "agent/external_run.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "agent/episodes.hpp"
#include "agent/uniform_policy.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"
#include "run/output.hpp"
#include "run/results_check.hpp"
#include "test_util.hpp"

namespace twofacets::agent {
namespace {

const std::string kPython = TWOFACETS_PYTHON;
const std::string kExamples = TWOFACETS_EXAMPLES_DIR;
const std::string kEcho = TWOFACETS_ECHO_AGENT;
// Short epochs, so that a random agent's capped epochs cost little; the maze changes at epoch 4.
const std::vector<std::string> kShort{"epoch.count=6", "epoch.cap=300", "maze.change_epoch=4"};

ExternalRunConfig resolve(const std::string& command, const std::vector<std::string>& sets = kShort,
                          const std::string& scenario = "S1", const std::string& name = "") {
  ExternalAgentOptions o;
  o.command = command;
  o.name = name;
  return resolveExternalRun(test::specDir(), scenario, o, sets);
}

struct Played {
  ExternalResults results;
  RunFiles files;
};

Played play(ExternalRunConfig run, SeedRange seeds, int threads, const test::TempDir& dir) {
  const Scenario scenario = buildScenario(run.config.scenario);
  Played p{runExternalSeeds(scenario, run, {}, dir.path() + "/agent-logs", seeds, threads), {}};
  p.files = externalRunFiles(scenario, run, p.results, seeds, threads, {"twofacets", "run"});
  return p;
}

TEST(ExternalRun, TheEchoAgentThroughThePipeWritesTheRowsOfItsPolicyInProcess) {
  test::TempDir dir;
  const ExternalRunConfig run = resolve(kEcho, kShort, "S1", "echo");
  const SeedRange seeds{0, 4};
  const Played piped = play(run, seeds, 2, dir);

  const Scenario scenario = buildScenario(run.config.scenario);
  const EpisodeTask task = makeEpisodeTask(scenario, run.config.agent.gamma);
  std::vector<SeedResult> inProcess;
  for (std::uint64_t seed = seeds.first; seed <= seeds.last; ++seed) {
    UniformPolicy policy;
    policy.hello(helloFor(task));
    inProcess.push_back(
        runExternalSeed(task, policy, seed, makeStream(run.config.rootSeed, "S1", "echo", seed)).result);
  }
  const std::string expected = epochsCsv(scenario, run.config.agent, inProcess);
  EXPECT_EQ(unsealCsv(piped.files.data, "epochs.csv").body, expected);
  // Uniform actions on S1 do reach the goal within 300 steps now and then: both outcomes occur.
  EXPECT_NE(expected.find(",1,,,,\n"), std::string::npos);
  EXPECT_NE(expected.find(",300,0,,,,\n"), std::string::npos);
}

TEST(ExternalRun, TheRowsDoNotDependOnTheNumberOfAgentProcesses) {
  const std::string command = kPython + " " + kExamples + "/random_agent.py";
  test::TempDir a, b;
  const Played one = play(resolve(command), {3, 9}, 1, a);
  const Played three = play(resolve(command), {3, 9}, 3, b);
  EXPECT_EQ(one.files.data, three.files.data);
  EXPECT_EQ(one.files.dataName, "epochs.csv");
  // Three processes served the seeds, each with its own log.
  for (int k = 1; k <= 3; ++k) EXPECT_TRUE(std::filesystem::exists(b.path() + "/agent-logs/agent-" + std::to_string(k) + ".log"));
}

TEST(ExternalRun, TheManifestRecordsTheAgentAndTheReadersTakeIt) {
  test::TempDir dir;
  const std::string file = kExamples + "/boltzmann_q.py";
  const ExternalRunConfig run = resolve(kPython + " " + file);
  const Played p = play(run, {0, 1}, 2, dir);
  const auto m = nlohmann::json::parse(p.files.manifest);
  EXPECT_EQ(m["agent"], "boltzmann_q");
  EXPECT_EQ(m["agent_parameters"], nlohmann::json({{"learning.gamma", 0.999}}));
  const auto& x = m["external_agent"];
  EXPECT_EQ(x["command"], kPython + " " + file);
  EXPECT_EQ(x["identity"], std::filesystem::path(kPython).filename().string() + " <agent-file>");
  EXPECT_EQ(x["file"], file);
  EXPECT_EQ(x["file_sha256"], sha256File(file));
  EXPECT_EQ(x["protocol"], kProtocolVersion);
  EXPECT_EQ(m["params_sha256"], runParamsSha256(run.config));

  // The folder as `run` writes it is read by every results reader.
  std::filesystem::create_directories(dir.path() + "/S1/boltzmann_q");
  const std::string epochs = dir.path() + "/S1/boltzmann_q/epochs.csv";
  std::ofstream(epochs, std::ios::binary) << p.files.data;
  std::ofstream(dir.path() + "/S1/boltzmann_q/manifest.json", std::ios::binary) << p.files.manifest;
  const CheckedEpochs checked = readCheckedEpochs(epochs, "S1", "boltzmann_q");
  EXPECT_EQ(checked.seeds.first, 0u);
  EXPECT_EQ(checked.seeds.last, 1u);
  EXPECT_EQ(checked.epochs, 6);
  // The learner reports its values, temperature and rate, not detections: every row has an
  // estimation error, an empty detections field, and T on its schedule.
  std::istringstream rows{std::string(checked.body())};
  std::string row;
  std::getline(rows, row);  // the header
  int n = 0;
  while (std::getline(rows, row)) {
    ++n;
    std::vector<std::string> f;
    std::istringstream fields(row);
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    ASSERT_EQ(f.size(), 11u) << row;
    EXPECT_FALSE(f[7].empty()) << row;
    EXPECT_TRUE(f[8].empty()) << row;
    EXPECT_EQ(f[10], "1") << row;
  }
  EXPECT_EQ(n, 12);
  EXPECT_NE(checked.body().find(",,0.05,1\n"), std::string::npos);
}

TEST(ExternalRun, TheIdentityFollowsTheAgentNotWhereItIs) {
  test::TempDir dir;
  const std::string original = kExamples + "/random_agent.py";
  const std::string copy = dir.path() + "/random_agent.py";
  std::filesystem::copy_file(original, copy);
  const std::string here = runParamsSha256(resolve(kPython + " " + original).config);
  EXPECT_EQ(runParamsSha256(resolve(kPython + " " + copy).config), here);  // another folder, same file
  EXPECT_NE(runParamsSha256(resolve(kPython + " " + copy + " --x").config), here);  // other arguments
  EXPECT_NE(runParamsSha256(resolve(kPython + " " + original, {"epoch.count=6", "epoch.cap=300", "maze.change_epoch=4", "learning.gamma=0.9"}).config),
            here);
  std::ofstream(copy, std::ios::app) << "# changed\n";
  EXPECT_NE(runParamsSha256(resolve(kPython + " " + copy).config), here);  // another file
  // The name is the file's stem unless given; it keys the streams (R1), so it changes the rows.
  EXPECT_EQ(resolve(kPython + " " + original).config.agent.name, "random_agent");
  EXPECT_EQ(resolve(kPython + " " + original, kShort, "S1", "mine").config.agent.name, "mine");
}

TEST(ExternalRun, RefusesWhatAnExternalAgentCannotHave) {
  const std::string command = kPython + " " + kExamples + "/random_agent.py";
  EXPECT_EQ(test::inputErrorOf([&] { resolve(command, {"temperature.t0=1"}); }),
            "--set temperature.t0=1: an external agent (--agent-cmd) has no parameter 'temperature.t0'; it takes only "
            "learning.gamma (the discount it is told) and the scenario's keys");
  const std::string preset = test::inputErrorOf([&] { resolve(command, kShort, "S1", "rbe"); });
  EXPECT_TRUE(test::startsWith(preset, "--agent-name rbe: a preset of spec/agents has this name")) << preset;
  const std::string bad = test::inputErrorOf([&] { resolve(command, kShort, "S1", "my agent"); });
  EXPECT_TRUE(test::startsWith(bad, "--agent-name my agent: name 'my agent' holds ' '")) << bad;
}

TEST(ExternalRun, ATimeBudgetScenarioWritesStepsCsv) {
  test::TempDir dir;
  const Played p = play(resolve(kPython + " " + kExamples + "/random_agent.py", {}, "blocking"), {0, 1}, 2, dir);
  EXPECT_EQ(p.files.dataName, "steps.csv");
  const std::string body(unsealCsv(p.files.data, "steps.csv").body);
  EXPECT_EQ(std::count(body.begin(), body.end(), '\n'), 1 + 2 * 3000);
  EXPECT_EQ(nlohmann::json::parse(p.files.manifest)["agent_parameters"]["learning.gamma"], 0.95);  // the scenario's
}

TEST(ExternalRun, DeclaredColumnsFollowTheStandardOnes) {
  test::TempDir dir;
  const std::string agent = test::dataPath("agents/columns_agent.py");
  const Played p = play(resolve(kPython + " " + agent, {"epoch.count=2", "epoch.cap=5", "maze.change_epoch=3"}), {0, 0}, 1, dir);
  const std::string body(unsealCsv(p.files.data, "epochs.csv").body);
  EXPECT_EQ(body,
            std::string(kEpochsHeader) + ",epoch_squared,never\n"
            "S1,columns_agent,0,1,M1,5,0,,7,,,1,\n"
            "S1,columns_agent,0,2,M1,5,0,,7,,,4,\n");
}

}  // namespace
}  // namespace twofacets::agent
