// src/claims/curves.hpp: per-epoch mean, median and IQM with bootstrap bands.
#include "claims/curves.hpp"

#include <gtest/gtest.h>

#include "claims_test_util.hpp"
#include "io/seal.hpp"
#include "stats/descriptive.hpp"

namespace twofacets::claims {
namespace {

TEST(Curves, PointValuesAndBands) {
  const auto t = readEpochTable(test::resultsPath("S1", "slow"), "S1", "slow");
  CurveOptions o;
  o.replicates = 500;
  Rng rng = makeStream(2006, "curves", "S1/slow", 0);
  const auto rows = computeCurves(t, o, rng);
  ASSERT_EQ(rows.size(), 4u * 2 * 3);
  // Epoch 1, steps: 51 + s % 5 over seeds 0..19 (each residue 4 times): mean = median = IQM = 53.
  EXPECT_EQ(rows[0].epoch, 1);
  EXPECT_EQ(rows[0].metric, Metric::steps);
  EXPECT_STREQ(rows[0].stat, "mean");
  EXPECT_DOUBLE_EQ(rows[0].value, 53.0);
  EXPECT_STREQ(rows[1].stat, "median");
  EXPECT_DOUBLE_EQ(rows[1].value, 53.0);
  EXPECT_STREQ(rows[2].stat, "iqm");
  EXPECT_DOUBLE_EQ(rows[2].value, 53.0);
  EXPECT_EQ(rows[3].metric, Metric::estimationError);
  for (const auto& r : rows) {
    EXPECT_LE(r.low, r.value + 1e-12) << r.epoch << " " << r.stat;
    EXPECT_GE(r.high, r.value - 1e-12) << r.epoch << " " << r.stat;
  }
  // The mean's band is about +-1.96 sd / sqrt(20), sd of (0..4 each 4 times) = sqrt(2.105).
  EXPECT_NEAR(rows[0].high - rows[0].low, 2 * 1.96 * std::sqrt(40.0 / 19.0 / 20.0), 0.25);
  const auto csv = curvesCsv(rows, std::string(64, 'c'));
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "epoch,metric,stat,value,low,high");
  EXPECT_NE(csv.find("\n1,steps,mean,53,"), std::string::npos);
  EXPECT_EQ(unsealCsv(csv, "curves.csv").seal.inputs, std::string(64, 'c'));
}

TEST(Curves, ThreadsDoNotChangeTheResult) {
  const auto t = readEpochTable(test::resultsPath("S1", "adapt"), "S1", "adapt");
  CurveOptions one, two;
  one.replicates = two.replicates = 300;
  two.threads = 2;
  Rng a = makeStream(2006, "curves", "S1/adapt", 0), b = makeStream(2006, "curves", "S1/adapt", 0);
  const std::string inputs(64, 'c');
  EXPECT_EQ(curvesCsv(computeCurves(t, one, a), inputs), curvesCsv(computeCurves(t, two, b), inputs));
}

TEST(Curves, FindsEveryResultsFile) {
  const auto found = findResults(test::sealedResults());
  ASSERT_EQ(found.size(), 5u);
  EXPECT_EQ(found[0], (std::pair<std::string, std::string>{"S1", "adapt"}));
  EXPECT_EQ(found[4], (std::pair<std::string, std::string>{"S1", "slow"}));
}

}  // namespace
}  // namespace twofacets::claims
