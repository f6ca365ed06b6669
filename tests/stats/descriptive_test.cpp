// src/stats/descriptive.hpp: mean, median, IQM, variance, quantiles, on samples worked by hand.
#include "stats/descriptive.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <stdexcept>
#include <vector>

namespace twofacets::stats {
namespace {

TEST(Descriptive, MeanAndVarianceByHand) {
  // x = (2, 4, 4, 4, 5, 5, 7, 9): sum 40, mean 5; squared deviations 9+1+1+1+0+0+4+16 = 32,
  // sample variance 32 / 7.
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(x), 5.0);
  EXPECT_DOUBLE_EQ(sampleVariance(x), 32.0 / 7.0);
}

TEST(Descriptive, MedianOfOddAndEvenSamples) {
  EXPECT_DOUBLE_EQ(median(std::vector<double>{7, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{7, 1, 3, 10}), 5.0);  // (3 + 7) / 2
  EXPECT_DOUBLE_EQ(median(std::vector<double>{4}), 4.0);
  EXPECT_DOUBLE_EQ(median(std::vector<double>{2, 2, 2, 9, 9, 9}), 5.5);
}

TEST(Descriptive, MedianInPlaceLeavesTheSameValues) {
  std::vector<double> x{5, 3, 9, 1, 7, 2};
  EXPECT_DOUBLE_EQ(medianInPlace(x), 4.0);  // (3 + 5) / 2
  std::sort(x.begin(), x.end());
  EXPECT_EQ(x, (std::vector<double>{1, 2, 3, 5, 7, 9}));
}

TEST(Descriptive, InterquartileMeanIsScipyTrimMeanQuarter) {
  // scipy.stats.trim_mean(np.arange(20), 0.25) drops int(0.25 * 20) = 5 values from each end
  // and averages 5..14: 9.5. Shuffled input must not matter.
  std::vector<double> x(20);
  std::iota(x.begin(), x.end(), 0.0);
  std::reverse(x.begin(), x.end());
  std::swap(x[3], x[17]);
  EXPECT_DOUBLE_EQ(interquartileMean(x), 9.5);
  // n = 10: floor(2.5) = 2 dropped from each end of (1, 2, 3, 4, 5, 6, 7, 8, 9, 100):
  // mean of 3..8 = 5.5, the outlier has no effect.
  EXPECT_DOUBLE_EQ(interquartileMean(std::vector<double>{100, 1, 9, 2, 8, 3, 7, 4, 6, 5}), 5.5);
  // n = 3: nothing trimmed, the IQM is the mean.
  EXPECT_DOUBLE_EQ(interquartileMean(std::vector<double>{1, 2, 6}), 3.0);
}

TEST(Descriptive, QuantileType7ByHand) {
  // numpy.percentile([1, 2, 3, 4, 7, 10, 10], q) with linear interpolation: h = 6 p.
  const std::vector<double> s{1, 2, 3, 4, 7, 10, 10};
  EXPECT_DOUBLE_EQ(quantileOfSorted(s, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantileOfSorted(s, 0.5), 4.0);           // h = 3
  EXPECT_DOUBLE_EQ(quantileOfSorted(s, 0.25), 2.5);          // h = 1.5
  EXPECT_DOUBLE_EQ(quantileOfSorted(s, 0.75), 8.5);          // h = 4.5: 7 + 0.5 * 3
  EXPECT_DOUBLE_EQ(quantileOfSorted(s, 1.0), 10.0);
}

TEST(Descriptive, RejectsTooSmallSamples) {
  const std::vector<double> none, one{1};
  EXPECT_THROW(mean(none), std::invalid_argument);
  EXPECT_THROW(median(none), std::invalid_argument);
  EXPECT_THROW(interquartileMean(none), std::invalid_argument);
  EXPECT_THROW(sampleVariance(one), std::invalid_argument);
  EXPECT_THROW(quantileOfSorted(one, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets::stats
