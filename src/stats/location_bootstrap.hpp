#pragma once
// A fast form of the stratified bootstrap for the effects the claims use: a difference of two
// groups' means or medians, or one group's mean or median minus a reference value. It draws
// exactly the indices stratifiedBootstrapReplicates draws (replicate by replicate, group by
// group, value by value, uniformBelow(n)) and returns bit-identical replicates, without copying
// values: a mean is summed in draw order, a median is read from draw counts over the sorted
// group (no selection), O(n) per replicate either way.
#include <cstddef>
#include <span>
#include <vector>

#include "core/rng.hpp"

namespace twofacets::stats {

enum class LocationStatistic { mean, median };

// groups.size() is 1 (replicate = location(group*) - reference) or 2 (replicate =
// location(group0*) - location(group1*), reference unused). Groups must be non-empty.
std::vector<double> locationDifferenceReplicates(std::span<const std::vector<double>> groups,
                                                 LocationStatistic statistic, double reference,
                                                 std::size_t replicates, Rng& rng);

}  // namespace twofacets::stats
