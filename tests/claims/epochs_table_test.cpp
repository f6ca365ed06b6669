// src/claims/epochs_table.hpp: reading DIR/<scenario>/<agent>/epochs.csv.
#include "claims/epochs_table.hpp"

#include <gtest/gtest.h>

#include "claims_test_util.hpp"

namespace twofacets::claims {
namespace {

using test::inputErrorOf;
using test::writeTemp;

const std::string kHeader =
    "scenario,agent,seed,epoch,maze,steps,reached_goal,estimation_error,detections,temperature,learning_rate\n";

TEST(EpochTable, ReadsTheSyntheticResults) {
  const auto t = readEpochTable(test::resultsPath("S1", "fast"), "S1", "fast");
  EXPECT_EQ(t.seeds.size(), 20u);
  EXPECT_EQ(t.seeds.front(), 0u);
  EXPECT_EQ(t.epochs, 4);
  EXPECT_EQ(t.value(Metric::steps, 0, 1), 11.0);   // 10 + 0 % 3 + 1 % 2
  EXPECT_EQ(t.value(Metric::steps, 2, 2), 12.0);   // 10 + 2 + 0
  EXPECT_EQ(t.value(Metric::estimationError, 0, 2), 50.0);
  EXPECT_EQ(t.value(Metric::capped, 0, 1), 0.0);
  EXPECT_EQ(t.sha256.size(), 64u);
  const auto adapt = readEpochTable(test::resultsPath("S1", "adapt"), "S1", "adapt");
  EXPECT_EQ(adapt.value(Metric::capped, 1, 1), 1.0);  // odd seeds hit the cap in epoch 1
}

TEST(EpochTable, RowsInAnyOrder) {
  const auto path = test::writeResults("order", kHeader + "S1,x,1,2,M1,7,1,0.5,0,1,1\nS1,x,0,2,M1,5,1,0.5,0,1,1\n"
                                                           "S1,x,1,1,M1,6,1,0.5,0,1,1\nS1,x,0,1,M1,4,0,0.5,0,1,1\n");
  const auto t = readEpochTable(path, "S1", "x");
  EXPECT_EQ(t.seeds, (std::vector<std::uint64_t>{0, 1}));
  EXPECT_EQ(t.value(Metric::steps, 0, 1), 4.0);
  EXPECT_EQ(t.value(Metric::steps, 1, 2), 7.0);
  EXPECT_EQ(t.value(Metric::capped, 0, 1), 1.0);
}

TEST(EpochTable, BadFilesAreOneLineErrors) {
  struct Case {
    std::string body, expected;
  };
  const std::vector<Case> cases{
      {"S1,x,0,1,M1,7,1,0.5,0,1\n", ":2: expected 11 fields, got 10"},
      {"S2,x,0,1,M1,7,1,0.5,0,1,1\n", ":2: scenario 'S2', expected 'S1'"},
      {"S1,y,0,1,M1,7,1,0.5,0,1,1\n", ":2: agent 'y', expected 'x'"},
      {"S1,x,0,1,M1,7,2,0.5,0,1,1\n", ":2: reached_goal '2' is not 0 or 1"},
      {"S1,x,0,1,M1,-7,1,0.5,0,1,1\n", ":2: steps '-7'"},
      {"S1,x,0,1,M1,7,1,nan,0,1,1\n", ":2: estimation_error 'nan' is not a finite number"},
      {"S1,x,0,1,M1,7,1,0.5,0,1,1\nS1,x,0,2,M1,7,1,0.5,0,1,1\nS1,x,1,1,M1,7,1,0.5,0,1,1\n",
       "seeds have different numbers of epochs"},
      {"S1,x,0,1,M1,7,1,0.5,0,1,1\nS1,x,0,1,M1,7,1,0.5,0,1,1\n", "does not have exactly the epochs 1..2"},
      {"", ": no rows"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const auto path = test::writeResults(test::numbered("bad", k++, ""), kHeader + c.body);
    const auto msg = inputErrorOf([&] { readEpochTable(path, "S1", "x"); });
    EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
  }
  const auto noColumn = test::writeResults("nocol", "scenario,agent,seed,epoch\n");
  EXPECT_NE(inputErrorOf([&] { readEpochTable(noColumn, "S1", "x"); }).find(":1: the header lacks the column 'steps'"),
            std::string::npos);
}

// O6: the rows must be what the manifest records, and the file what the manifest sealed.
TEST(EpochTable, TheManifestBesideItMustRecordExactlyThisFile) {
  const std::string rows = "S1,x,0,1,M1,7,1,0.5,0,1,1\nS1,x,0,2,M1,7,1,0.5,0,1,1\nS1,x,1,1,M1,7,1,0.5,0,1,1\n"
                           "S1,x,1,2,M1,7,1,0.5,0,1,1\n";
  EXPECT_EQ(readEpochTable(test::writeResults("ok", kHeader + rows), "S1", "x").seeds.size(), 2u);
  const auto wider = test::writeResults("wider", kHeader + rows, {0, 2});
  EXPECT_NE(inputErrorOf([&] { readEpochTable(wider, "S1", "x"); }).find("seeds 0-1, its manifest records 0-2"),
            std::string::npos);
  const auto longer = test::writeResults("longer", kHeader + rows, {0, 1}, 3);
  EXPECT_NE(inputErrorOf([&] { readEpochTable(longer, "S1", "x"); }).find("2 epochs a seed, its manifest records 3"),
            std::string::npos);
  // The same content under another pair's name: the manifest says whose it is.
  const auto other = test::writeResults("other", kHeader + rows);
  EXPECT_NE(inputErrorOf([&] { readEpochTable(other, "S1", "y"); }).find("the manifest of S1/x, not of S1/y"),
            std::string::npos);
  // A manifest sealed for other bytes.
  const auto swapped = test::writeResults("swapped", kHeader + rows);
  const auto another = test::writeResults("another", kHeader + rows.substr(0, rows.size() / 2));
  for (const std::string suffix : {"", ".seal"})  // the file with its seal (O5a), as a user copies it
    std::filesystem::copy_file(another + suffix, swapped + suffix, std::filesystem::copy_options::overwrite_existing);
  EXPECT_NE(inputErrorOf([&] { readEpochTable(swapped, "S1", "x"); }).find("manifest.json: does not match"),
            std::string::npos);
}

TEST(EpochTable, MissingFileIsAnInputError) {
  const auto msg = inputErrorOf([&] { readEpochTable(test::resultsPath("S1", "nobody"), "S1", "nobody"); });
  EXPECT_NE(msg.find("nobody/epochs.csv: cannot open file"), std::string::npos) << msg;
}

TEST(EpochTable, SeedRanges) {
  EXPECT_EQ(seedRanges({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(seedRanges({0, 1, 2, 7, 9, 10}), "0-2,7,9-10");
  EXPECT_EQ(seedRanges({}), "");
}

}  // namespace
}  // namespace twofacets::claims
