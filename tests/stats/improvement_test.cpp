// src/stats/improvement.hpp: the probability of improvement and the IQM with their intervals.
#include <gtest/gtest.h>

#include <vector>

#include "core/rng.hpp"
#include "stats/descriptive.hpp"
#include "stats/improvement.hpp"
#include "stats/mann_whitney.hpp"

namespace twofacets::stats {
namespace {

TEST(Improvement, CountedByHand) {
  // The Mann-Whitney example: x = (3, 5, 7), y = (1, 4, 4, 6): U = 8 of 12.
  EXPECT_DOUBLE_EQ(probabilityOfImprovement(std::vector<double>{3, 5, 7}, std::vector<double>{1, 4, 4, 6}), 8.0 / 12.0);
  // Ties count a half: x = (2, 3), y = (3, 1): 2.5 of 4.
  EXPECT_DOUBLE_EQ(probabilityOfImprovement(std::vector<double>{2, 3}, std::vector<double>{3, 1}), 0.625);
  EXPECT_DOUBLE_EQ(probabilityOfImprovement(std::vector<double>{5, 5}, std::vector<double>{5}), 0.5);
}

TEST(Improvement, AgreesWithMannWhitneyOnRandomSamples) {
  Rng rng = makeStream(3, "stats", "poi", 0);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<double> x, y;
    for (int i = 0; i < 20 + trial; ++i) x.push_back(static_cast<double>(uniformBelow(rng, 12)));
    for (int i = 0; i < 15 + 2 * trial; ++i) y.push_back(static_cast<double>(uniformBelow(rng, 10)));
    EXPECT_NEAR(probabilityOfImprovement(x, y), mannWhitneyTest(x, y, Direction::greater).probabilityOfImprovement, 1e-15);
  }
}

TEST(Improvement, TheIntervalHoldsTheEstimateAndIsDeterministic) {
  std::vector<double> x, y;
  Rng data = makeStream(5, "stats", "poi-data", 0);
  for (int i = 0; i < 200; ++i) {
    x.push_back(static_cast<double>(uniformBelow(data, 100)) + 10.0);
    y.push_back(static_cast<double>(uniformBelow(data, 100)));
  }
  Rng a = makeStream(5, "stats", "poi", 0), b = makeStream(5, "stats", "poi", 0);
  const auto i1 = probabilityOfImprovementInterval(x, y, 2000, 0.95, a);
  const auto i2 = probabilityOfImprovementInterval(x, y, 2000, 0.95, b);
  EXPECT_EQ(i1.low, i2.low);
  EXPECT_EQ(i1.high, i2.high);
  const double p = probabilityOfImprovement(x, y);
  EXPECT_LT(i1.low, p);
  EXPECT_GT(i1.high, p);
  // The normal-theory width for a U statistic of 200 x 200 is about 2 x 1.96 x 0.028: a loose check.
  EXPECT_GT(i1.high - i1.low, 0.05);
  EXPECT_LT(i1.high - i1.low, 0.2);
  Rng c = makeStream(5, "stats", "iqm", 0);
  const auto iqm = interquartileMeanInterval(x, 2000, 0.95, c);
  EXPECT_LT(iqm.low, interquartileMean(x));
  EXPECT_GT(iqm.high, interquartileMean(x));
}

}  // namespace
}  // namespace twofacets::stats
