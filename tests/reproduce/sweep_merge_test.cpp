// runSweep and mergePlan as library calls (src/run/sweep_job.hpp, src/run/merge.hpp): the
// merged text equals epochsCsv of one runSeeds call whatever the shards, threads and
// interruptions, and a damaged sweep folder does not merge. The command line's end-to-end
// test is sweep_test.sh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/spec.hpp"
#include "core/error.hpp"
#include "run/merge.hpp"

#include <nlohmann/json.hpp>

#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"
#include "run/output.hpp"
#include "run/sweep_job.hpp"

namespace twofacets {
namespace {
namespace fs = std::filesystem;

const std::string kTiny = std::string(TWOFACETS_TEST_DATA_DIR) + "/plans/tiny.toml";
const std::vector<std::string> kShort{"epoch.count=12", "maze.change_epoch=7"};

// The text as readers see it: a CSV joined with its seal file (O5a).
std::string readFile(const fs::path& p) { return readFileText(p.string()); }

class SweepMerge : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("twofacets_sweep_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    plan_ = loadPlan(kTiny, TWOFACETS_SPEC_DIR);
  }
  void TearDown() override { fs::remove_all(root_); }

  SweepOptions options(const std::string& out, Shard shard = {}, int threads = 2) const {
    SweepOptions o;
    o.out = (root_ / out).string();
    o.specDir = TWOFACETS_SPEC_DIR;
    o.seeds = plan_.seeds;
    o.shard = shard;
    o.threads = threads;
    o.sets = kShort;
    o.argv = {"twofacets", "sweep"};
    return o;
  }
  // What `twofacets run` writes for the pair and the plan's seeds.
  std::string runText(const PlanPair& pair) const {
    const RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, pair.scenario, pair.agent, kShort);
    const Scenario s = buildScenario(c.scenario);
    return sealCsv(epochsCsv(s, c.agent, runSeeds(s, c.agent, c.rootSeed, plan_.seeds, 2)), runParamsSha256(c));
  }
  std::string merged(const std::string& out, const PlanPair& pair) const {
    return readFile(fs::path(pairDir((root_ / out).string(), pair)) / "epochs.csv");
  }
  fs::path chunks(const std::string& out, const PlanPair& pair) const {
    return fs::path(pairDir((root_ / out).string(), pair)) / "chunks";
  }

  fs::path root_;
  Plan plan_;
};

TEST_F(SweepMerge, MergedEqualsOneRunWhateverTheShardsAndThreads) {
  const auto whole = runSweep(plan_, options("whole"));
  EXPECT_EQ(whole.chunks, 14u);
  EXPECT_EQ(whole.computed, 14u);
  mergePlan(plan_, (root_ / "whole").string(), plan_.seeds);
  for (std::uint64_t i = 0; i < 4; ++i) runSweep(plan_, options("shards", Shard{i, 4}, 1));
  mergePlan(plan_, (root_ / "shards").string(), plan_.seeds);
  for (const auto& pair : plan_.pairs()) {
    const std::string expected = runText(pair);
    EXPECT_EQ(merged("whole", pair), expected) << pair.scenario << "/" << pair.agent;
    EXPECT_EQ(merged("shards", pair), expected) << pair.scenario << "/" << pair.agent;
  }
}

TEST_F(SweepMerge, AStoppedSweepResumesWithoutRecomputing) {
  auto o = options("stopped");
  o.stopAfterChunks = 5;
  const auto first = runSweep(plan_, o);
  EXPECT_TRUE(first.stopped);
  EXPECT_EQ(first.computed, 5u);
  EXPECT_THROW(mergePlan(plan_, o.out, plan_.seeds), InputError);
  o.stopAfterChunks = 0;
  const auto second = runSweep(plan_, o);
  EXPECT_FALSE(second.stopped);
  EXPECT_EQ(second.found, 5u);
  EXPECT_EQ(second.computed, 9u);
  mergePlan(plan_, o.out, plan_.seeds);
  for (const auto& pair : plan_.pairs()) EXPECT_EQ(merged("stopped", pair), runText(pair));
}

TEST_F(SweepMerge, AChunkThatFailsItsCheckIsComputedAgain) {
  const auto o = options("damaged");
  runSweep(plan_, o);
  const auto pair = plan_.pairs()[1];
  const fs::path chunk = chunks("damaged", pair) / chunkFileName({9, 11});
  const std::string good = readFile(chunk);
  std::ofstream(chunk, std::ios::binary | std::ios::trunc) << good.substr(0, good.size() / 2);
  std::vector<std::string> notices;
  const auto again = runSweep(plan_, o, {}, [&](const std::string& n) { notices.push_back(n); });
  EXPECT_EQ(again.computed, 1u);
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_NE(notices[0].find(chunkFileName({9, 11})), std::string::npos);
  EXPECT_EQ(readFile(chunk), good);
}

TEST_F(SweepMerge, MergeNamesThePairAndTheSeed) {
  const auto o = options("broken");
  runSweep(plan_, o);
  const auto pair = plan_.pairs()[0];
  fs::remove(chunks("broken", pair) / chunkFileName({12, 14}));
  try {
    mergePlan(plan_, o.out, plan_.seeds);
    FAIL() << "merge of a sweep with a missing chunk succeeded";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("merge S1/q_tmin0.05: seed 12 is missing", 0), 0u) << e.what();
  }
}

TEST_F(SweepMerge, AFolderSweptWithOtherSettingsIsNotReused) {
  runSweep(plan_, options("used"));
  auto o = options("used");
  o.sets.push_back("detector.alpha=0.01");
  EXPECT_THROW(runSweep(plan_, o), InputError);
}

TEST(ManifestConflict, ComparesWhatDecidesTheResultsOnly) {
  // Manifests are sealed (O7); a test's text is sealed as the sweep would seal it.
  const auto sealed = [](const std::string& text) { return sealJson(nlohmann::ordered_json::parse(text)); };
  const std::string a = sealed(R"({"root_seed": 1, "agent_parameters": {"x": 1}, "scenario_parameters": {"y": 2},
    "spec_files_sha256": {"/s/agents/base.toml": "aa", "/s/mazes/M1.maze": "bb"}, "plan": {"chunk_seeds": 3},
    "command": ["one"], "threads": 1, "params_sha256": "p"})");
  const std::string sameResultsText = R"({"root_seed": 1, "agent_parameters": {"x": 1}, "scenario_parameters": {"y": 2},
    "spec_files_sha256": {"/t/agents/base.toml": "cc", "/t/mazes/M1.maze": "bb"}, "plan": {"chunk_seeds": 3},
    "command": ["two"], "threads": 8, "params_sha256": "p"})";
  EXPECT_EQ(manifestConflict(a, sealed(sameResultsText)), "");
  std::string other = sameResultsText;
  other.replace(other.find("\"x\": 1"), 6, "\"x\": 2");
  EXPECT_NE(manifestConflict(a, sealed(other)).find("'x'"), std::string::npos);
  other = sameResultsText;
  other.replace(other.find("\"bb\""), 4, "\"dd\"");
  EXPECT_NE(manifestConflict(a, sealed(other)).find("M1.maze"), std::string::npos);
  other = sameResultsText;
  other.replace(other.find("\"chunk_seeds\": 3"), 16, "\"chunk_seeds\": 4");
  EXPECT_NE(manifestConflict(a, sealed(other)), "");
  other = sameResultsText;
  other.replace(other.find("\"p\""), 3, "\"q\"");
  EXPECT_NE(manifestConflict(a, sealed(other)).find("params_sha256"), std::string::npos);
  EXPECT_NE(manifestConflict("not json", a), "");
  // An edited manifest is not compared: its seal fails first.
  std::string edited = a;
  edited.replace(edited.find("\"x\": 1"), 6, "\"x\": 5");
  EXPECT_NE(manifestConflict(edited, a).find("does not match its seal"), std::string::npos);
}

}  // namespace
}  // namespace twofacets
