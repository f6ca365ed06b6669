// src/stats/mann_whitney.hpp and wilcoxon.hpp on tiny samples counted by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stats/mann_whitney.hpp"
#include "stats/wilcoxon.hpp"

namespace twofacets::stats {
namespace {

TEST(MannWhitney, TinySampleCountedByHand) {
  // x = (3, 5, 7), y = (1, 4, 4, 6). Pairs with x > y: 3 > 1 (1); 5 > 1, 4, 4 (3);
  // 7 > all four (4): U = 8 of 12, probability of improvement 2/3. Ranks of the pooled sample
  // 1, 3, 4, 4, 5, 6, 7 are 1, 2, 3.5, 3.5, 5, 6, 7; R_x = 2 + 5 + 7 = 14 and
  // U = 14 - 3 * 4 / 2 = 8 agrees. One tie group of 2: sum(t^3 - t) = 6.
  // sigma^2 = 3 * 4 / 12 * (8 - 6 / (7 * 6)) = 7.857142857142857, mu = 6,
  // z = (8 - 6 - 0.5) / sigma = 0.5351295510095068, p = 1 - Phi(z) = 0.29628013845832555.
  const std::vector<double> x{3, 5, 7}, y{1, 4, 4, 6};
  const auto r = mannWhitneyTest(x, y, Direction::greater);
  EXPECT_DOUBLE_EQ(r.u, 8.0);
  EXPECT_DOUBLE_EQ(r.probabilityOfImprovement, 8.0 / 12.0);
  EXPECT_NEAR(r.z, 0.5351295510095068, 1e-13);
  EXPECT_NEAR(r.p, 0.29628013845832555, 1e-13);
  // less: z = (6 - 8 - 0.5) / sigma.
  const auto l = mannWhitneyTest(x, y, Direction::less);
  EXPECT_DOUBLE_EQ(l.u, 8.0);
  EXPECT_NEAR(l.z, -2.5 / std::sqrt(7.857142857142857), 1e-13);
}

TEST(MannWhitney, TiesAcrossGroupsCountHalf) {
  // x = (2, 3), y = (3, 1): 2 > 1; 3 > 1; 3 = 3 counts 1/2: U = 2.5, P = 2.5 / 4.
  const auto r = mannWhitneyTest(std::vector<double>{2, 3}, std::vector<double>{3, 1}, Direction::greater);
  EXPECT_DOUBLE_EQ(r.u, 2.5);
  EXPECT_DOUBLE_EQ(r.probabilityOfImprovement, 0.625);
}

TEST(MannWhitney, SwappingGroupsSwapsTheDirection) {
  const std::vector<double> x{1.5, 2, 9, 4, 4}, y{3, 4, 5, 6, 8, 8};
  EXPECT_DOUBLE_EQ(mannWhitneyTest(x, y, Direction::less).p, mannWhitneyTest(y, x, Direction::greater).p);
  EXPECT_DOUBLE_EQ(mannWhitneyTest(x, y, Direction::greater).u + mannWhitneyTest(y, x, Direction::greater).u,
                   30.0);  // U_x + U_y = nx ny
}

TEST(MannWhitney, AllTiedIsNoEvidence) {
  const auto r = mannWhitneyTest(std::vector<double>{5, 5}, std::vector<double>{5, 5, 5}, Direction::greater);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_DOUBLE_EQ(r.probabilityOfImprovement, 0.5);
}

TEST(Wilcoxon, TinySampleRankedByHand) {
  // x = (1.5, -0.5, 2, 3, 0, 2), mu0 = 0. The zero is dropped (Wilcoxon's method): n' = 5,
  // |d| = 1.5, 0.5, 2, 3, 2 with ranks 2, 1, 3.5, 5, 3.5; W+ = 2 + 3.5 + 5 + 3.5 = 14.
  // mu = 5 * 6 / 4 = 7.5; sigma^2 = 5 * 6 * 11 / 24 - (2^3 - 2) / 48 = 13.625;
  // z = 6.5 / sqrt(13.625) = 1.7609421998443505, p = 1 - Phi(z) = 0.039124093216547916.
  const std::vector<double> x{1.5, -0.5, 2, 3, 0, 2};
  const auto r = wilcoxonSignedRankTest(x, 0.0, Direction::greater);
  EXPECT_EQ(r.nonZero, 5u);
  EXPECT_DOUBLE_EQ(r.wPlus, 14.0);
  EXPECT_NEAR(r.z, 1.7609421998443505, 1e-13);
  EXPECT_NEAR(r.p, 0.039124093216547916, 1e-13);
  // Against mu0 = 1 every value moves; the test only sees differences.
  std::vector<double> shifted;
  for (double v : x) shifted.push_back(v + 1.0);
  EXPECT_DOUBLE_EQ(wilcoxonSignedRankTest(shifted, 1.0, Direction::greater).p, r.p);
  EXPECT_NEAR(wilcoxonSignedRankTest(x, 0.0, Direction::less).z, -r.z, 1e-15);
}

TEST(Wilcoxon, AllZeroDifferencesAreNoEvidence) {
  const auto r = wilcoxonSignedRankTest(std::vector<double>{2, 2, 2}, 2.0, Direction::less);
  EXPECT_EQ(r.nonZero, 0u);
  EXPECT_EQ(r.p, 1.0);
}

}  // namespace
}  // namespace twofacets::stats
