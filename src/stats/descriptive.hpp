#pragma once
// Descriptive statistics of one sample. Every function needs a non-empty sample (except
// sampleVariance, which needs two values) and throws std::invalid_argument otherwise. Sums run
// in the sample's order, so results are bit-identical for the same input.
#include <span>

namespace twofacets::stats {

// Arithmetic mean, sum(x) / n.
double mean(std::span<const double> x);

// Median: the middle value, or the mean of the two middle values when n is even. Uses
// std::nth_element (O(n)); the InPlace form reorders its argument instead of copying it.
double median(std::span<const double> x);
double medianInPlace(std::span<double> x);

// Interquartile mean, rliable's IQM (Agarwal et al., NeurIPS 2021): the 25% trimmed mean,
// defined as scipy.stats.trim_mean(x, 0.25): drop g = floor(n / 4) values from each end of
// the sorted sample and average the n - 2g in the middle. O(n) with two nth_element calls.
double interquartileMean(std::span<const double> x);
double interquartileMeanInPlace(std::span<double> x);

// Unbiased sample variance, sum((x - mean)^2) / (n - 1), two-pass. Needs n >= 2.
double sampleVariance(std::span<const double> x);

// The p-quantile, p in [0, 1], of an ascending sorted sample by linear interpolation between
// order statistics (Hyndman & Fan 1996 type 7, the default of R and numpy.percentile):
// h = (n - 1) p, q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
double quantileOfSorted(std::span<const double> sorted, double p);

}  // namespace twofacets::stats
