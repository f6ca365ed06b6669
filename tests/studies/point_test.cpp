// The studies' building blocks (src/study): in-memory tables equal to what the claims code reads
// from epochs.csv, verdict counts, Clopper-Pearson shares.
#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <filesystem>

#include "claims/claims_row.hpp"
#include "claims/epochs_table.hpp"
#include "claims/report.hpp"
#include "config/spec.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"
#include "run/run_folder.hpp"
#include "run/output.hpp"
#include "studies/point.hpp"
#include "studies/robustness/study.hpp"
#include "test_util.hpp"

namespace twofacets::study {
namespace {

// The studies never write epochs.csv: the in-memory table must hold exactly what the claims
// code would read back from the file `twofacets sweep`/`run` writes for the same results.
TEST(StudyPoint, InMemoryTableEqualsTheTableReadFromEpochsCsv) {
  test::TempDir dir;
  const RunConfig c = resolveRun(test::specDir(), "S2", "rbdae", {"epoch.count=30", "maze.change_epoch=16"});
  const Scenario s = buildScenario(c.scenario);
  const auto results = runSeeds(s, c.agent, c.rootSeed, {3, 7}, 2);
  const std::string path = dir.path() + "/S2/rbdae/epochs.csv";
  std::string sealed = sealCsv(epochsCsv(s, c.agent, results), runParamsSha256(c));
  std::string manifest = manifestJson(c, {3, 7}, 2, {"test"}, sealed);
  writeRunFolder(dir.path() + "/S2/rbdae", false, "--out", "epochs.csv", sealed, manifest);
  const auto fromFile = claims::readEpochTable(path, "S2", "rbdae");
  const auto inMemory = epochTableOf(path, "S2", "rbdae", results);
  EXPECT_EQ(inMemory.seeds, fromFile.seeds);
  EXPECT_EQ(inMemory.epochs, fromFile.epochs);
  EXPECT_EQ(inMemory.steps, fromFile.steps);
  EXPECT_EQ(inMemory.reachedGoal, fromFile.reachedGoal);
  EXPECT_EQ(inMemory.estimationError, fromFile.estimationError);  // bitwise: the CSV round-trips
  // The hash a study gives the table in memory is the file's (point.cpp).
  EXPECT_EQ(fromFile.sha256, sha256Hex(sealed));
}

TEST(StudyPoint, ClaimRowsAreReadBackAndCounted) {
  test::TempDir dir;
  const std::string path = dir.write(
      "claims.csv",
      sealCsv(std::string(claims::kClaimsHeader) + "\n" +
                  claims::test::claimsRow({{"claim", "C1"}, {"statement", "\"a, \"\"quoted\"\" one\""}}) +
                  claims::test::claimsRow({{"claim", "C2"}, {"verdict", "contradicted"}, {"effect", "-1"}}) +
                  claims::test::claimsRow({{"claim", "C4"}, {"verdict", "below_margin"}}) +
                  claims::test::claimsRow({{"claim", "C3"}, {"verdict", "inconclusive"}, {"power", "0.3"}}) +
                  claims::test::claimsRow({{"claim", "C5"}, {"verdict", "not_estimable"}, {"power", ""}}),
              std::string(64, 'a')));
  const auto rows = readClaimRows(path);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].claim, "C1");
  EXPECT_EQ(rows[0].effect, "2.5");
  EXPECT_EQ(rows[0].pAdjusted, "0.01");
  EXPECT_EQ(rows[3].power, "0.3");
  EXPECT_EQ(rows[4].power, "");
  // The five-way verdicts counted in the studies' three classes (claims::threeWayClass).
  const auto c = countVerdicts(rows);
  EXPECT_EQ(c.reproduced, 1);
  EXPECT_EQ(c.notReproduced, 2);
  EXPECT_EQ(c.inconclusive, 2);
  const std::string bad = dir.write("bad.csv", sealCsv("claim,verdict\nC1,reproduced\n", std::string(64, 'a')));
  EXPECT_TRUE(test::startsWith(test::inputErrorOf([&] { readClaimRows(bad); }), bad + ":1:"));
  // A point's table read back is checked like every other (O5): an unsealed one is refused.
  const std::string plain = dir.write("plain.csv", std::string(claims::kClaimsHeader) + "\nC1,a,reproduced,1,1,1,1,1,1,1,1\n");
  EXPECT_NE(test::inputErrorOf([&] { readClaimRows(plain); }).find("plain.csv: no seal line"), std::string::npos);
}

TEST(StudyShares, ClopperPearsonOverTriples) {
  std::vector<TripleResult> triples(10);
  for (std::size_t k = 0; k < triples.size(); ++k)
    triples[k].rows = {{"C1", k < 7 ? "reproduced" : "inconclusive", "", "", "", "", ""},
                       {"C2", "not_reproduced", "", "", "", "", ""}};
  const auto s = claimShares(triples, 0.95);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].reproduced, 7);
  EXPECT_EQ(s[0].inconclusive, 3);
  EXPECT_DOUBLE_EQ(s[0].share, 0.7);
  // 7 of 10 at 95%: [0.3475, 0.9333] (Clopper & Pearson's tables).
  EXPECT_NEAR(s[0].ciLow, 0.3475, 1e-4);
  EXPECT_NEAR(s[0].ciHigh, 0.9333, 1e-4);
  EXPECT_EQ(s[1].reproduced, 0);
  EXPECT_EQ(s[1].ciLow, 0.0);
}

}  // namespace
}  // namespace twofacets::study
