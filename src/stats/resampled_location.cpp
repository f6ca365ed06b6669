#include "stats/resampled_location.hpp"

#include <algorithm>
#include <stdexcept>

namespace twofacets::stats {

ResampledLocations resampledLocations(std::span<const double> values, std::span<const std::uint32_t> order,
                                      std::span<const std::uint32_t> counts, std::size_t b) {
  const std::size_t n = values.size();
  if (n == 0 || n > 0x7fffffffULL || b == 0 || order.size() != n || counts.size() != n * b)
    throw std::invalid_argument("resampled locations: sizes differ");
  const auto n32 = static_cast<std::uint32_t>(n);
  const std::uint32_t g = n32 / 4;                                // trimmed from each end (IQM)
  const std::uint32_t top = n32 - g;                              // kept positions are [g, top)
  const std::uint32_t midLow = (n32 - 1) / 2, midHigh = n32 / 2;  // the median's positions
  ResampledLocations out;
  out.mean.assign(b, 0.0);
  out.iqm.assign(b, 0.0);
  std::vector<double> lowValue(b, 0.0), highValue(b, 0.0);
  std::vector<double> filled(b, 0.0);  // resampled values below the current one, per resample
  // Positions are whole numbers below 2^32, exact in doubles: all arithmetic is in double so
  // that the inner loop, which runs over resamples with contiguous counts and no branches,
  // vectorises. Sorted value k fills positions [from, to) of resample r.
  const double gd = g, topd = top, midLowd = midLow, midHighd = midHigh;
  double* __restrict mean = out.mean.data();
  double* __restrict iqm = out.iqm.data();
  double* __restrict low = lowValue.data();
  double* __restrict high = highValue.data();
  double* __restrict before = filled.data();
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    const double x = values[i];
    const std::uint32_t* __restrict w = counts.data() + static_cast<std::size_t>(i) * b;
    for (std::size_t r = 0; r < b; ++r) {
      const double from = before[r];
      const double count = static_cast<double>(static_cast<std::int32_t>(w[r]));
      const double to = from + count;
      mean[r] += count * x;
      iqm[r] += std::max(std::min(to, topd) - std::max(from, gd), 0.0) * x;
      low[r] = (from <= midLowd && midLowd < to) ? x : low[r];
      high[r] = (from <= midHighd && midHighd < to) ? x : high[r];
      before[r] = to;
    }
  }
  out.median.resize(b);
  const double nd = static_cast<double>(n), kept = static_cast<double>(top - g);
  for (std::size_t r = 0; r < b; ++r) {
    if (filled[r] != static_cast<double>(n)) throw std::invalid_argument("resampled locations: counts do not sum to n");
    out.mean[r] /= nd;
    out.iqm[r] /= kept;
    out.median[r] = 0.5 * (lowValue[r] + highValue[r]);
  }
  return out;
}

}  // namespace twofacets::stats
