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

}  // namespace twofacets::stats
