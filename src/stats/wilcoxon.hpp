#pragma once
// The Wilcoxon signed-rank test (Wilcoxon 1945), one sample against a reference value,
// one-sided, by the normal approximation.
#include <cstddef>
#include <span>

#include "stats/direction.hpp"

namespace twofacets::stats {

struct WilcoxonResult {
  double wPlus = 0.0;         // sum of the mid-ranks of |d| over d > 0, d = x - mu0
  double z = 0.0;             // standard score in the test's direction
  double p = 1.0;             // one-sided p-value
  std::size_t nonZero = 0;    // differences used (zeros dropped)
};

// H1: x is located above (greater) or below (less) mu0.
// Zeros: differences d == 0 are dropped before ranking (Wilcoxon's original method, scipy's
// zero_method="wilcox"), not ranked and then dropped (Pratt 1959). Ties among |d| get
// mid-ranks. With n' non-zero differences:
//   mu = n'(n' + 1) / 4, sigma^2 = n'(n' + 1)(2n' + 1) / 24 - sum(t^3 - t) / 48,
//   z = (W+ - mu) / sigma for greater, (mu - W+) / sigma for less, p = 1 - Phi(z);
// no continuity correction (scipy.stats.wilcoxon's default, correction=False).
// If every difference is zero there is no evidence: z = 0, p = 1. Needs n >= 1.
WilcoxonResult wilcoxonSignedRankTest(std::span<const double> x, double mu0, Direction direction);

// The paired form: the test above on the per-unit differences d_i = x_i - y_i against
// nullDifference (x and y paired by position, the same seed; sizes must agree).
WilcoxonResult pairedWilcoxonTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                                  Direction direction);

}  // namespace twofacets::stats
