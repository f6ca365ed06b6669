#pragma once
// Mid-ranks, shared by the rank tests: values are ranked 1..n in ascending order, tied values
// share the mean of the ranks they span.
#include <span>
#include <utility>
#include <vector>

namespace twofacets::stats {

struct RankSum {
  double flaggedRankSum = 0.0;  // sum of the mid-ranks of the values flagged true
  double tieTerm = 0.0;         // sum over tie groups of t^3 - t, for the variance correction
};

// Ranks `items` (value, flag) by value; reorders the vector.
RankSum rankSum(std::vector<std::pair<double, bool>>& items);

}  // namespace twofacets::stats
