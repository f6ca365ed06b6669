// The margin-shifted and paired forms of the tests (src/stats/t_tests.hpp, mann_whitney.hpp,
// wilcoxon.hpp), worked by hand or reduced to the unshifted tests.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <boost/math/distributions/students_t.hpp>

#include "stats/descriptive.hpp"
#include "stats/mann_whitney.hpp"
#include "stats/t_tests.hpp"
#include "stats/wilcoxon.hpp"

namespace twofacets::stats {
namespace {

TEST(MarginTests, WelchAgainstAMarginWorkedByHand) {
  // x = (4, 6, 8): mean 6, var 4; y = (1, 2, 3): mean 2, var 1. se^2 = 4/3 + 1/3 = 5/3.
  // H1 mean(x) - mean(y) > 3: t = (4 - 3) / sqrt(5/3) = 0.7745966692414834;
  // df = (5/3)^2 / ((4/3)^2 / 2 + (1/3)^2 / 2) = 50/17.
  const std::vector<double> x{4, 6, 8}, y{1, 2, 3};
  const auto r = welchTest(x, y, 3.0, Direction::greater);
  EXPECT_NEAR(r.t, 0.7745966692414834, 1e-14);
  EXPECT_NEAR(r.df, 2.941176470588236, 1e-13);
  EXPECT_DOUBLE_EQ(r.estimate, 4.0);
  EXPECT_NEAR(r.se, std::sqrt(5.0 / 3.0), 1e-15);
  const boost::math::students_t dist(r.df);
  EXPECT_NEAR(r.p, boost::math::cdf(boost::math::complement(dist, r.t)), 1e-15);
  // The margin is a shift of x: the same as the unshifted test on x - 3.
  const std::vector<double> moved{1, 3, 5};
  EXPECT_NEAR(r.p, welchTest(moved, y, Direction::greater).p, 1e-15);
  // A one-sided bound at level p lies on the margin.
  EXPECT_NEAR(tConfidenceBound(r, r.p, Direction::greater), 3.0, 1e-9);
}

TEST(MarginTests, MannWhitneyAgainstAMarginIsAShift) {
  const std::vector<double> x{3, 5, 7, 10}, y{1, 4, 4, 6};
  const std::vector<double> moved{1, 3, 5, 8};
  const auto a = mannWhitneyTest(x, y, 2.0, Direction::greater), b = mannWhitneyTest(moved, y, Direction::greater);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.p, b.p);
}

TEST(PairedTests, PairedTWorkedByHand) {
  // Pairs (5, 3), (7, 4), (6, 6), (9, 5): differences 2, 3, 0, 4, mean 2.25, var 2.9166...
  // H1 mean(d) > 1: t = 1.25 / sqrt(2.9166666666666665 / 4) = 1.4638501094227998, df 3.
  const std::vector<double> x{5, 7, 6, 9}, y{3, 4, 6, 5};
  const auto r = pairedTTest(x, y, 1.0, Direction::greater);
  EXPECT_NEAR(r.t, 1.4638501094227998, 1e-14);
  EXPECT_EQ(r.df, 3.0);
  EXPECT_DOUBLE_EQ(r.estimate, 2.25);
  EXPECT_THROW(pairedTTest(x, std::vector<double>{1, 2}, 0.0, Direction::greater), std::invalid_argument);
}

TEST(PairedTests, IdenticalStreamsGiveZeroEffect) {
  const std::vector<double> x{5, 7, 6, 9, 12.5};
  const auto t = pairedTTest(x, x, 0.0, Direction::greater);
  EXPECT_EQ(t.estimate, 0.0);
  EXPECT_EQ(t.se, 0.0);
  EXPECT_EQ(t.p, 1.0);
  EXPECT_EQ(pairedTTest(x, x, 0.0, Direction::less).p, 1.0);
  const auto w = pairedWilcoxonTest(x, x, 0.0, Direction::greater);
  EXPECT_EQ(w.nonZero, 0u);
  EXPECT_EQ(w.p, 1.0);
}

TEST(PairedTests, PairedWilcoxonIsTheSignedRankTestOfTheDifferences) {
  const std::vector<double> x{5, 7, 6, 9, 1, 8}, y{3, 4, 6, 5, 2, 8.5};
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) d.push_back(x[i] - y[i]);
  const auto a = pairedWilcoxonTest(x, y, 0.5, Direction::greater);
  const auto b = wilcoxonSignedRankTest(d, 0.5, Direction::greater);
  EXPECT_EQ(a.wPlus, b.wPlus);
  EXPECT_EQ(a.p, b.p);
}

TEST(PairedTests, PairingRemovesTheSharedPart) {
  // Two agents on shared streams: a common per-seed part (large) plus a small true difference.
  // Unpaired, Welch cannot see the difference; paired, the t is large. Hand-made numbers.
  const std::vector<double> common{10, 40, 25, 70, 55, 15, 90, 35};
  std::vector<double> a, b;
  for (std::size_t i = 0; i < common.size(); ++i) {
    a.push_back(common[i] + 1.0 + (i % 2 == 0 ? 0.1 : -0.1));
    b.push_back(common[i]);
  }
  EXPECT_GT(welchTest(a, b, Direction::greater).p, 0.4);
  EXPECT_LT(pairedTTest(a, b, 0.0, Direction::greater).p, 1e-6);
}

}  // namespace
}  // namespace twofacets::stats
