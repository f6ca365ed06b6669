// src/stats/t_tests.hpp: Welch's and the one-sample t test on samples worked by hand. The
// reference p-values are closed forms of the t distribution for small integer df (df = 3, 4)
// or, for non-integer df, the regularised incomplete beta computed to 30 digits with mpmath
// (P(T > |t|) = I_{df/(df+t^2)}(df/2, 1/2) / 2).
#include "stats/t_tests.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace twofacets::stats {
namespace {

TEST(WelchTest, EqualVariancesGiveIntegerDf) {
  // x = (1, 2, 3), y = (4, 5, 6): means 2 and 5, variances 1 and 1.
  // t = -3 / sqrt(1/3 + 1/3) = -3.674234614174767; df = (2/3)^2 / (2 (1/3)^2 / 2) = 4.
  // For df = 4 the t distribution has the closed form
  // F(t) = 1/2 + 3/8 t / sqrt(1 + t^2/4) (1 - t^2 / (12 (1 + t^2/4))): p (less) = F(t) = 0.010655820564378363.
  const std::vector<double> x{1, 2, 3}, y{4, 5, 6};
  const auto r = welchTest(x, y, Direction::less);
  EXPECT_NEAR(r.t, -3.674234614174767, 1e-12);
  EXPECT_NEAR(r.df, 4.0, 1e-12);
  const double t = r.t, q = 1 + t * t / 4;
  EXPECT_NEAR(r.p, 0.5 + 0.375 * t / std::sqrt(q) * (1 - t * t / (12 * q)), 1e-13);
  EXPECT_NEAR(r.p, 0.010655820564378363, 1e-12);
  const auto g = welchTest(x, y, Direction::greater);
  EXPECT_NEAR(g.p, 1.0 - 0.010655820564378363, 1e-12);
}

TEST(WelchTest, UnequalVariancesWorkedByHand) {
  // x = (1, 2, 3, 4): mean 2.5, variance 5/3; y = (2, 4, 6, 8, 10): mean 6, variance 10.
  // se^2 = 5/12 + 2 = 29/12, t = -3.5 / sqrt(29/12) = -2.251436323159369;
  // df = (29/12)^2 / ((5/12)^2 / 3 + 2^2 / 4) = 5.520787746170678; p (less) = 0.034566796596196206.
  const std::vector<double> x{1, 2, 3, 4}, y{2, 4, 6, 8, 10};
  const auto r = welchTest(x, y, Direction::less);
  EXPECT_NEAR(r.t, -2.251436323159369, 1e-12);
  EXPECT_NEAR(r.df, 5.520787746170678, 1e-12);
  EXPECT_NEAR(r.p, 0.034566796596196206, 1e-12);
}

TEST(WelchTest, SwappingGroupsSwapsTheDirection) {
  const std::vector<double> x{1.5, 2.25, 3, 8}, y{2, 4, 6, 8, 11};
  EXPECT_DOUBLE_EQ(welchTest(x, y, Direction::less).p, welchTest(y, x, Direction::greater).p);
}

TEST(WelchTest, ZeroVarianceDecidesBySign) {
  const std::vector<double> a{3, 3, 3}, b{1, 1, 1};
  EXPECT_EQ(welchTest(a, b, Direction::greater).p, 0.0);
  EXPECT_EQ(welchTest(a, b, Direction::less).p, 1.0);
  EXPECT_EQ(welchTest(a, a, Direction::greater).p, 1.0);
  EXPECT_TRUE(std::isinf(welchTest(a, b, Direction::greater).t));
}

TEST(OneSampleTTest, WorkedByHandWithClosedFormDf3) {
  // x = (5, 7, 8, 10), mu0 = 5: mean 7.5, variance 13/3, t = 2.5 / sqrt(13/12) = 2.401922307076307,
  // df = 3. For df = 3, F(t) = 1/2 + (t / (sqrt3 (1 + t^2/3)) + atan(t / sqrt3)) / pi, so
  // p (greater) = 1 - F(t) = 0.04785446231701486.
  const std::vector<double> x{5, 7, 8, 10};
  const auto r = oneSampleTTest(x, 5.0, Direction::greater);
  EXPECT_NEAR(r.t, 2.401922307076307, 1e-12);
  EXPECT_EQ(r.df, 3.0);
  const double t = r.t, s3 = std::sqrt(3.0);
  const double closed = 1.0 - (0.5 + (t / (s3 * (1 + t * t / 3)) + std::atan(t / s3)) / std::numbers::pi);
  EXPECT_NEAR(r.p, closed, 1e-13);
  EXPECT_NEAR(r.p, 0.04785446231701486, 1e-12);
  EXPECT_NEAR(oneSampleTTest(x, 5.0, Direction::less).p, 1.0 - 0.04785446231701486, 1e-12);
}

TEST(OneSampleTTest, RejectsOneValue) {
  EXPECT_THROW(oneSampleTTest(std::vector<double>{1.0}, 0.0, Direction::greater), std::invalid_argument);
  EXPECT_THROW(welchTest(std::vector<double>{1.0}, std::vector<double>{1.0, 2.0}, Direction::greater),
               std::invalid_argument);
}

}  // namespace
}  // namespace twofacets::stats
