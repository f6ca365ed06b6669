#include "stats/descriptive.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace twofacets::stats {
namespace {

void requireValues(std::span<const double> x, std::size_t n, const char* what) {
  if (x.size() < n) throw std::invalid_argument(std::string(what) + ": too few values");
}

}  // namespace

double mean(std::span<const double> x) {
  requireValues(x, 1, "mean");
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double medianInPlace(std::span<double> x) {
  requireValues(x, 1, "median");
  const std::size_t n = x.size();
  const std::size_t mid = n / 2;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid), x.end());
  const double upper = x[mid];
  if (n % 2 == 1) return upper;
  // The lower middle value is the largest of the first half, which nth_element left below mid.
  const double lower = *std::max_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

double median(std::span<const double> x) {
  std::vector<double> copy(x.begin(), x.end());
  return medianInPlace(copy);
}

double interquartileMeanInPlace(std::span<double> x) {
  requireValues(x, 1, "interquartile mean");
  const std::size_t n = x.size();
  const std::size_t g = n / 4;
  if (g > 0) {
    const auto first = x.begin();
    // After these two calls x[g, n - g) holds exactly the middle order statistics.
    std::nth_element(first, first + static_cast<std::ptrdiff_t>(g), x.end());
    std::nth_element(first + static_cast<std::ptrdiff_t>(g), first + static_cast<std::ptrdiff_t>(n - g - 1),
                     x.end());
  }
  return mean(x.subspan(g, n - 2 * g));
}

double interquartileMean(std::span<const double> x) {
  std::vector<double> copy(x.begin(), x.end());
  return interquartileMeanInPlace(copy);
}

double sampleVariance(std::span<const double> x) {
  requireValues(x, 2, "sample variance");
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return ss / static_cast<double>(x.size() - 1);
}

double quantileOfSorted(std::span<const double> sorted, double p) {
  requireValues(sorted, 1, "quantile");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile: p must be in [0, 1]");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const double lowIndex = std::floor(h);
  const auto i = static_cast<std::size_t>(lowIndex);
  if (i + 1 >= sorted.size()) return sorted[sorted.size() - 1];
  return sorted[i] + (h - lowIndex) * (sorted[i + 1] - sorted[i]);
}

}  // namespace twofacets::stats
