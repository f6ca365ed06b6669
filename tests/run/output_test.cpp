// O1-O2 (src/run/output.hpp, src/io/number.hpp): epochs.csv, manifest.json, the number
// format and the atomic writes.
#include "run/output.hpp"

#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "io/number.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

using test::readFile;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    out.push_back(text.substr(pos, end - pos));
    pos = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

TEST(Output, O1_FormatDoubleIsShortestRoundTrip) {
  EXPECT_EQ(formatDouble(0.1), "0.1");
  EXPECT_EQ(formatDouble(9.99), "9.99");
  EXPECT_EQ(formatDouble(1.0), "1");
  EXPECT_EQ(formatDouble(0.0), "0");
  EXPECT_EQ(formatDouble(-2.0), "-2");
  EXPECT_EQ(formatDouble(0.05), "0.05");
  EXPECT_EQ(formatDouble(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatDouble(1e300), "1e+300");
  for (double v : {0.1, 9.97002999, 1.0 / 3.0, 114.13915372248535, 5e-324, 1.7976931348623157e308, -0.0}) {
    const std::string s = formatDouble(v);
    double back = 0;
    std::from_chars(s.data(), s.data() + s.size(), back);
    EXPECT_EQ(back, v) << s;
    EXPECT_EQ(std::signbit(back), std::signbit(v)) << s;
  }
}

TEST(Output, O1_EpochsCsvByHand) {
  const RunConfig c = resolveRun(test::specDir(), "S1", "rbdae", {});
  const Scenario s = buildScenario(c.scenario);
  const std::vector<SeedResult> results{
      {0, {{1, 0, 725, true, 114.13915372248535, 7, 0.05, 1.0}, {81, 1, 5000, false, 0.1, 0, 9.0 * 0.9, 0.5}}},
      {12, {{1, 0, 13, true, 0.0, 0, 0.05, 1.0}}}};
  const auto csv = lines(epochsCsv(s, c.agent, results));
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[0], "scenario,agent,seed,epoch,maze,steps,reached_goal,estimation_error,detections,temperature,learning_rate");
  EXPECT_EQ(csv[0], kEpochsHeader);
  EXPECT_EQ(csv[1], "S1,rbdae,0,1,M1,725,1,114.13915372248535,7,0.05,1");
  EXPECT_EQ(csv[2], "S1,rbdae,0,81,M2,5000,0,0.1,0,8.1,0.5");
  EXPECT_EQ(csv[3], "S1,rbdae,12,1,M1,13,1,0,0,0.05,1");
  EXPECT_EQ(epochsCsv(s, c.agent, results).back(), '\n');
}

TEST(Output, O1_EpochsCsvOfARealRunHasOneRowPerEpoch) {
  const RunConfig c = resolveRun(test::specDir(), "S2", "rbe", {});
  const Scenario s = buildScenario(c.scenario);
  const auto results = runSeeds(s, c.agent, c.rootSeed, {0, 1}, 1);
  const auto csv = lines(epochsCsv(s, c.agent, results));
  ASSERT_EQ(csv.size(), 401u);
  EXPECT_THAT(csv[1], ::testing::StartsWith("S2,rbe,0,1,M1,"));
  EXPECT_THAT(csv[81], ::testing::StartsWith("S2,rbe,0,81,M3,"));
  EXPECT_THAT(csv[400], ::testing::StartsWith("S2,rbe,1,200,M3,"));
  for (const auto& l : csv) EXPECT_EQ(std::count(l.begin(), l.end(), ','), 10) << l;
}

TEST(Output, O2_Sha256OfKnownContent) {
  test::TempDir dir;
  EXPECT_EQ(sha256File(dir.write("abc", "abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256File(dir.write("empty", "")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_THROW((void)sha256File(dir.path() + "/none"), InputError);
}

TEST(Output, O2_ManifestRecordsTheRun) {
  const RunConfig c = resolveRun(test::specDir(), "S1", "rbdae", {"epoch.cap=10"});
  const std::string epochs = sealCsv(std::string(kEpochsHeader) + "\n", runParamsSha256(c));
  const std::string text = manifestJson(c, {0, 4}, 2, {"twofacets", "run", "--scenario", "S1"}, epochs);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(unsealJson(text, "manifest.json").dump(), [&] {
    auto unsealed = nlohmann::ordered_json::parse(text);
    unsealed.erase("seal");
    return unsealed.dump();
  }());
  EXPECT_EQ(j["tool"], "twofacets");
  EXPECT_EQ(j["scenario"], "S1");
  EXPECT_EQ(j["agent"], "rbdae");
  EXPECT_EQ(j["root_seed"], 2006);
  EXPECT_EQ(j["seeds"]["first"], 0);
  EXPECT_EQ(j["seeds"]["last"], 4);
  EXPECT_EQ(j["seeds"]["count"], 5);
  EXPECT_EQ(j["threads"], 2);
  EXPECT_EQ(j["command"], (std::vector<std::string>{"twofacets", "run", "--scenario", "S1"}));
  EXPECT_TRUE(j.contains("version"));
  EXPECT_TRUE(j.contains("git_commit"));
  EXPECT_TRUE(j.contains("compiler"));
  EXPECT_EQ(j["agent_parameters"]["temperature.t0"], 9.0);
  EXPECT_EQ(j["agent_parameters"]["detector.window"], 3);
  EXPECT_EQ(j["agent_parameters"]["recency.enabled"], true);
  EXPECT_EQ(j["agent_parameters"]["recency.scope"], "global");
  EXPECT_EQ(j["scenario_parameters"]["epoch.cap"], 10);
  EXPECT_EQ(j["parameter_origins"]["scenario"]["epoch.cap"], "--set epoch.cap=10");
  EXPECT_THAT(j["parameter_origins"]["agent"]["recency.enabled"].get<std::string>(),
              ::testing::StartsWith(test::specDir() + "/agents/rbdae.toml:"));
  const auto& files = j["spec_files_sha256"];
  EXPECT_EQ(files.size(), c.files.size());
  for (const auto& f : c.files) EXPECT_EQ(files[f], sha256File(f)) << f;
  // O4, O6: the parameter hash, and the record of the epochs.csv it describes.
  EXPECT_EQ(j["params_sha256"], runParamsSha256(c));
  const auto& rec = j["outputs"]["epochs.csv"];
  EXPECT_EQ(rec["lines"], 1);
  EXPECT_EQ(rec["inputs"], runParamsSha256(c));
  EXPECT_EQ(rec["sha256"], unsealCsv(epochs, "e").seal.sha256);
  EXPECT_EQ(rec["seeds"]["first"], 0);
  EXPECT_EQ(rec["seeds"]["last"], 4);
  EXPECT_EQ(rec["epochs"], 200);
  EXPECT_EQ(text.back(), '\n');
}

// O4: the hash moves with every parameter and maze, and with nothing else.
TEST(Output, O4_TheParameterHashFollowsTheParametersOnly) {
  const RunConfig a = resolveRun(test::specDir(), "S1", "rbdae", {});
  EXPECT_EQ(runParamsSha256(a), runParamsSha256(resolveRun(test::specDir(), "S1", "rbdae", {})));
  EXPECT_NE(runParamsSha256(a), runParamsSha256(resolveRun(test::specDir(), "S1", "rbdae", {"detector.alpha=0.01"})));
  EXPECT_NE(runParamsSha256(a), runParamsSha256(resolveRun(test::specDir(), "S1", "rbe", {})));
  EXPECT_NE(runParamsSha256(a), runParamsSha256(resolveRun(test::specDir(), "S2", "rbdae", {})));
  // The same value given by --set is the same experiment.
  EXPECT_EQ(runParamsSha256(a), runParamsSha256(resolveRun(test::specDir(), "S1", "rbdae", {"temperature.t0=9"})));
}

TEST(Output, O2_WriteFileAtomicLeavesOnlyTheFile) {
  test::TempDir dir;
  const std::string path = dir.path() + "/out.csv";
  writeFileAtomic(path, "first\n");
  EXPECT_EQ(readFile(path), "first\n");
  writeFileAtomic(path, "second\n");
  EXPECT_EQ(readFile(path), "second\n");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1) << "no temporary file left behind";
}

TEST(Output, O2_WriteFileAtomicIntoAMissingFolderIsAnInputError) {
  test::TempDir dir;
  const std::string path = dir.path() + "/no/such/out.csv";
  EXPECT_THAT(test::inputErrorOf([&] { writeFileAtomic(path, "x"); }), ::testing::StartsWith(path + ": "));
}

}  // namespace
}  // namespace twofacets
