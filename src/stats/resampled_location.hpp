#pragma once
// Mean, median and interquartile mean of many bootstrap resamples of one sample, each resample
// held as counts (how many times each original value was drawn) instead of as values: one pass
// over the sorted sample, no copies and no selection. Used for the per-epoch curve bands, where
// the same resamples of seeds are evaluated on every epoch. Gives the values mean, median and
// interquartileMean give on the expanded resample, up to the order of floating-point summation
// (exactly equal for the median).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace twofacets::stats {

struct ResampledLocations {
  std::vector<double> mean, median, iqm;  // one entry per resample
};

// values: the sample (n values); order: a permutation with values[order[0]] <= values[order[1]]
// <= ...; counts: n x b, value-major (counts[i * b + r] is the multiplicity of values[i] in
// resample r), and every resample's counts sum to n (same-size resamples). The IQM trims
// g = floor(n / 4) values from each end, as interquartileMean does.
ResampledLocations resampledLocations(std::span<const double> values, std::span<const std::uint32_t> order,
                                      std::span<const std::uint32_t> counts, std::size_t b);

}  // namespace twofacets::stats
