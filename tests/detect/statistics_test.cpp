// D2-D4 (src/detect/statistics.hpp): the pooled t statistic, its critical value, and the
// Figure 7 statistic as printed.
#include "detect/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace twofacets {
namespace {

constexpr double kZHalf005 = -1.959963984540054;  // Phi^-1(0.025)

TEST(Statistics, D2_PooledTOfAHandComputedSample) {
  // memory (1, 2, 3, 4): mean 2.5, sum of squares 5. window (6, 8, 10): mean 8, sum of
  // squares 8. df = 5, s_p^2 = 13 / 5 = 2.6, t = 5.5 / sqrt(2.6 (1/3 + 1/4)) = 4.46599...
  const std::vector<double> memory{1, 2, 3, 4}, window{6, 8, 10};
  const PooledT t = pooledT(memory, window);
  EXPECT_EQ(t.df, 5);
  EXPECT_DOUBLE_EQ(t.pooledVariance, 2.6);
  EXPECT_DOUBLE_EQ(t.t, 5.5 / std::sqrt(2.6 * (1.0 / 3 + 1.0 / 4)));
  EXPECT_NEAR(t.t, 4.46599, 1e-5);
}

TEST(Statistics, D2_SignFollowsTheWindow) {
  const std::vector<double> memory{6, 8, 10}, window{1, 2, 3, 4};
  const PooledT t = pooledT(memory, window);
  EXPECT_LT(t.t, 0);
  EXPECT_DOUBLE_EQ(t.t, -5.5 / std::sqrt(2.6 * (1.0 / 4 + 1.0 / 3)));
}

TEST(Statistics, D2_IdenticalObservationsHaveExactlyZeroVariance) {
  // The shift by memory[0] makes repeated values cancel exactly, whatever their magnitude.
  const double v = 9.970029990000001;
  const std::vector<double> same(10, v), window(3, v);
  const PooledT t = pooledT(same, window);
  EXPECT_EQ(t.pooledVariance, 0.0);
  EXPECT_EQ(t.t, 0.0);
  EXPECT_EQ(t.df, 11);
}

TEST(Statistics, D2_ZeroVarianceWithDifferentMeansIsInfinite) {
  const std::vector<double> memory(10, 9.99), up(3, 10.0), down(3, -2.0);
  EXPECT_EQ(pooledT(memory, up).t, std::numeric_limits<double>::infinity());
  EXPECT_EQ(pooledT(memory, down).t, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(pooledT(memory, up).pooledVariance, 0.0);
}

TEST(Statistics, D3_CriticalValues) {
  // Two-sided t quantiles: t_{11, 0.975} = 2.200985..., t_{5, 0.975} = 2.570582...,
  // t_{1, 0.975} = 12.7062...
  EXPECT_NEAR(tCritical(0.05, 11), 2.200985160, 1e-9);
  EXPECT_NEAR(tCritical(0.05, 5), 2.570581835636314, 1e-12);
  EXPECT_NEAR(tCritical(0.05, 1), 12.70620473617471, 1e-10);
  EXPECT_NEAR(tCritical(0.01, 11), 3.105806516, 1e-8);
}

TEST(Statistics, D3_CalibratedDecision) {
  const PooledT t = pooledT(std::vector<double>{1, 2, 3, 4}, std::vector<double>{6, 8, 10});
  EXPECT_TRUE(calibratedRejects(t, tCritical(0.05, 5), ZeroVariance::Limit));   // 4.47 > 2.57
  EXPECT_FALSE(calibratedRejects(t, tCritical(0.001, 5), ZeroVariance::Limit));  // < 6.87
  const PooledT neg{-3.0, 1.0, 5};
  EXPECT_TRUE(calibratedRejects(neg, 2.5, ZeroVariance::Never));  // two-sided
  EXPECT_FALSE(calibratedRejects(PooledT{2.5, 1.0, 5}, 2.5, ZeroVariance::Limit));  // strict
}

TEST(Statistics, A9_ZeroVarianceReadings) {
  const std::vector<double> memory(10, 1.0), changed(3, 5.0), same(3, 1.0);
  const double crit = tCritical(0.05, 11);
  EXPECT_TRUE(calibratedRejects(pooledT(memory, changed), crit, ZeroVariance::Limit));
  EXPECT_FALSE(calibratedRejects(pooledT(memory, changed), crit, ZeroVariance::Never));
  EXPECT_FALSE(calibratedRejects(pooledT(memory, same), crit, ZeroVariance::Limit));
  EXPECT_FALSE(calibratedRejects(pooledT(memory, same), crit, ZeroVariance::Never));
  EXPECT_EQ(parseZeroVariance("limit"), ZeroVariance::Limit);
  EXPECT_EQ(parseZeroVariance("never"), ZeroVariance::Never);
  EXPECT_EQ(toString(ZeroVariance::Never), "never");
  EXPECT_THROW((void)parseZeroVariance("zero"), std::invalid_argument);
}

TEST(Statistics, D4_NormalQuantile) {
  EXPECT_NEAR(normalQuantileHalfAlpha(0.05), kZHalf005, 1e-14);
  EXPECT_NEAR(normalQuantileHalfAlpha(0.01), -2.5758293035489, 1e-12);
  EXPECT_LT(normalQuantileHalfAlpha(0.5), 0);
}

TEST(Statistics, D4_AsPrintedOnOneTwoThreeDoesNotReject) {
  // X = 6, Var* = 14, Var = 14 / 2 = 7, threshold = (sqrt(3) * -1.96 * 7)^2 = 564.69...
  const std::vector<double> y{1, 2, 3};
  const PrintedTest r = printedTest(y, normalQuantileHalfAlpha(0.05));
  EXPECT_EQ(r.x, 6.0);
  EXPECT_EQ(r.variance, 7.0);
  EXPECT_DOUBLE_EQ(r.threshold, std::pow(std::sqrt(3.0) * kZHalf005 * 7.0, 2));
  EXPECT_NEAR(r.threshold, 564.69, 0.01);
  EXPECT_FALSE(r.rejects);
}

TEST(Statistics, D4_AsPrintedOnSmallConstantErrorsRejects) {
  // X = 0.3, Var* = 0.03, Var = 0.015, threshold = (sqrt(3) * -1.96 * 0.015)^2 = 0.00259...
  const std::vector<double> y{0.1, 0.1, 0.1};
  const PrintedTest r = printedTest(y, normalQuantileHalfAlpha(0.05));
  EXPECT_DOUBLE_EQ(r.x, 0.3);
  EXPECT_DOUBLE_EQ(r.variance, 0.015);
  EXPECT_NEAR(r.threshold, 0.0025929847, 1e-10);
  EXPECT_TRUE(r.rejects);
}

TEST(Statistics, D4_AsPrintedUsesAbsoluteX) {
  const std::vector<double> y{-0.1, -0.1, -0.1};
  EXPECT_TRUE(printedTest(y, kZHalf005).rejects);
}

TEST(Statistics, D4_AsPrintedAllZeroDoesNotReject) {
  const std::vector<double> y{0, 0, 0};
  const PrintedTest r = printedTest(y, kZHalf005);
  EXPECT_EQ(r.threshold, 0.0);
  EXPECT_FALSE(r.rejects);  // |0| > 0 is false
}

TEST(Statistics, D4_AsPrintedNeedsTwoObservations) {
  const std::vector<double> one{100.0};
  const PrintedTest r = printedTest(one, kZHalf005);
  EXPECT_EQ(r.x, 100.0);
  EXPECT_TRUE(std::isinf(r.threshold));
  EXPECT_FALSE(r.rejects);
  EXPECT_FALSE(printedTest(std::vector<double>{}, kZHalf005).rejects);
}

}  // namespace
}  // namespace twofacets
