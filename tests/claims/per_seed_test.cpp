// src/claims/per_seed.hpp: per-seed window means, changes and adaptation epochs.
#include "claims/per_seed.hpp"

#include <gtest/gtest.h>

#include "claims_test_util.hpp"

namespace twofacets::claims {
namespace {

EpochTable table(const std::string& agent) {
  return readEpochTable(test::resultsPath("S1", agent), "S1", agent);
}

Claim claimWith(Summary s, std::vector<EpochWindow> w, Metric m = Metric::steps) {
  Claim c;
  c.id = "per-seed-test";
  c.summary = s;
  c.windows = std::move(w);
  c.metric = m;
  return c;
}

TEST(PerSeed, WindowMeanAndChange) {
  const auto t = table("slow");  // steps 50 + s % 5 + e % 2
  const auto mean = perSeedSummaries(t, claimWith(Summary::mean, {{1, 4}}));
  ASSERT_EQ(mean.size(), 20u);
  EXPECT_DOUBLE_EQ(mean[0], 50.5);
  EXPECT_DOUBLE_EQ(mean[3], 53.5);
  const auto change = perSeedSummaries(t, claimWith(Summary::change, {{1, 1}, {2, 2}}));
  EXPECT_DOUBLE_EQ(change[0], -1.0);  // epoch 2 (even) minus epoch 1 (odd)
  const auto capped = perSeedSummaries(table("adapt"), claimWith(Summary::mean, {{1, 2}}, Metric::capped));
  EXPECT_DOUBLE_EQ(capped[0], 0.0);
  EXPECT_DOUBLE_EQ(capped[1], 0.5);  // odd seeds: capped in epoch 1 of 2
}

TEST(PerSeed, AdaptationEpoch) {
  // adapt: steps 15 from epoch 2 + s % 3 on (5000 or 40 before), 6 epochs.
  const auto t = table("adapt");
  Claim c = claimWith(Summary::adaptationEpoch, {{1, 6}});
  c.optimalSteps = 15;
  c.tolerance = 1.0;
  c.runLength = 2;
  auto v = perSeedSummaries(t, c);
  EXPECT_EQ(v[0], 2.0);
  EXPECT_EQ(v[1], 3.0);
  EXPECT_EQ(v[2], 4.0);
  // A run must fit in the window: with window [1, 4] and run length 2, seed 2 (on the path from
  // epoch 4) never adapts: window end + 1.
  c.windows = {{1, 4}};
  v = perSeedSummaries(t, c);
  EXPECT_EQ(v[2], 5.0);
  // A looser tolerance: 40 <= 1.5 * 15 is false, 40 <= 3 * 15 is true: adapted from epoch 1
  // for even seeds, from epoch 2 for odd seeds (capped at 5000 in epoch 1).
  c.windows = {{1, 6}};
  c.tolerance = 3.0;
  v = perSeedSummaries(t, c);
  EXPECT_EQ(v[0], 1.0);
  EXPECT_EQ(v[1], 2.0);
}

TEST(PerSeed, WindowBeyondTheFileIsAnInputError) {
  Claim c = claimWith(Summary::mean, {{81, 200}});
  const auto msg = test::inputErrorOf([&] { perSeedSummaries(table("fast"), c); });
  EXPECT_NE(msg.find("claim per-seed-test"), std::string::npos);
  EXPECT_NE(msg.find("needs epochs 81-200 but the file has 4"), std::string::npos) << msg;
}

}  // namespace
}  // namespace twofacets::claims
