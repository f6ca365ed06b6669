#pragma once
// Holm's step-down adjustment (Holm 1979, "A simple sequentially rejective multiple test
// procedure", Scand. J. Statist. 6:65-70), controlling the family-wise error rate.
#include <span>
#include <vector>

namespace twofacets::stats {

// Adjusted p-values, in the input's order: with p sorted ascending p(1) <= ... <= p(m),
//   p~(i) = min(1, max_{j <= i} (m - j + 1) p(j)).
// Rejecting every hypothesis with p~ <= alpha is Holm's procedure at level alpha. The adjusted
// values are monotone in the raw ones and never smaller than them. Ties keep input order.
std::vector<double> holmAdjust(std::span<const double> p);

// The level at which Holm's procedure at family-wise alpha tests each hypothesis, in the input's
// order: with the p-values ranked as above, the hypothesis of rank i is tested at
// alpha / (m - i + 1) while every hypothesis before it was rejected; from the first one that is
// not rejected (rank k) the procedure stops, and every remaining hypothesis is reported at that
// stopping level alpha / (m - k + 1). So p <= level exactly when the adjusted p <= alpha, and a
// one-sided confidence bound at 1 - level lies beyond the null value exactly when Holm rejects:
// the interval printed with a verdict is at the level of the decision it goes with.
std::vector<double> holmLevels(std::span<const double> p, double alpha);

}  // namespace twofacets::stats
