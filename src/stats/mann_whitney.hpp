#pragma once
// The Mann-Whitney U test (Mann & Whitney 1947; Wilcoxon rank-sum), one-sided, by the normal
// approximation with tie correction and continuity correction, as scipy.stats.mannwhitneyu
// with method="asymptotic", use_continuity=True (its default for samples this size).
#include <span>

#include "stats/direction.hpp"

namespace twofacets::stats {

struct MannWhitneyResult {
  double u = 0.0;  // U of x: #{(i, j): x_i > y_j} + 0.5 #{x_i == y_j} = R_x - nx (nx + 1) / 2
  double z = 0.0;  // the continuity-corrected standard score in the test's direction
  double p = 1.0;  // one-sided p-value
  // The probability of improvement P(X > Y) + P(X = Y) / 2 = U / (nx ny) (rliable's
  // "probability of improvement", Agarwal et al. 2021).
  double probabilityOfImprovement = 0.5;
};

// H1: x is stochastically greater (less) than y.
//   mu = nx ny / 2, sigma^2 = nx ny / 12 ((n + 1) - sum(t^3 - t) / (n (n - 1))), n = nx + ny,
//   z = (U - mu - 0.5) / sigma, p = 1 - Phi(z) for greater;
//   z = (mu - U - 0.5) / sigma, p = 1 - Phi(z) for less.
// Needs nx, ny >= 1. If every value is tied (sigma = 0) there is no evidence: z = 0, p = 1.
MannWhitneyResult mannWhitneyTest(std::span<const double> x, std::span<const double> y,
                                  Direction direction);
// Against a margin under the location-shift model: the test above on x - nullDifference
// against y, H1 "x exceeds y by more than nullDifference" (greater) or "by less" (less).
MannWhitneyResult mannWhitneyTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                                  Direction direction);

}  // namespace twofacets::stats
