#include "stats/location_bootstrap.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace twofacets::stats {
namespace {

// One group, prepared once: its values sorted and, for each original index, its sorted position.
struct Prepared {
  std::span<const double> values;
  std::vector<double> sorted;
  std::vector<std::uint32_t> position;
  std::vector<std::uint32_t> counts;

  explicit Prepared(std::span<const double> v, bool forMedian) : values(v) {
    if (!forMedian) return;
    const std::size_t n = v.size();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return v[a] < v[b]; });
    sorted.resize(n);
    position.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      sorted[k] = v[order[k]];
      position[order[k]] = static_cast<std::uint32_t>(k);
    }
    counts.assign(n, 0);
  }

  // The mean of one resample, summed in draw order like mean() of the resampled vector.
  double resampledMean(Rng& rng) const {
    const std::uint64_t n = values.size();
    double s = 0.0;
    for (std::uint64_t k = 0; k < n; ++k) s += values[static_cast<std::size_t>(uniformBelow(rng, n))];
    return s / static_cast<double>(n);
  }

  // The median of one resample: the middle order statistic(s) of the drawn multiset.
  double resampledMedian(Rng& rng) {
    const std::uint64_t n = values.size();
    std::fill(counts.begin(), counts.end(), 0u);
    for (std::uint64_t k = 0; k < n; ++k) ++counts[position[static_cast<std::size_t>(uniformBelow(rng, n))]];
    const std::uint64_t midHigh = n / 2;  // 0-based position of the upper middle value
    std::uint64_t seen = 0;
    std::size_t k = 0;
    double lower = 0.0;
    const bool even = n % 2 == 0;
    for (;; ++k) {
      const std::uint64_t next = seen + counts[k];
      if (even && seen <= midHigh - 1 && midHigh - 1 < next) lower = sorted[k];
      if (midHigh < next) break;
      seen = next;
    }
    const double upper = sorted[k];
    return even ? 0.5 * (lower + upper) : upper;
  }

  double resampled(LocationStatistic s, Rng& rng) {
    return s == LocationStatistic::mean ? resampledMean(rng) : resampledMedian(rng);
  }
};

}  // namespace

std::vector<double> locationDifferenceReplicates(std::span<const std::vector<double>> groups,
                                                 LocationStatistic statistic, double reference,
                                                 std::size_t replicates, Rng& rng) {
  if (groups.size() != 1 && groups.size() != 2) throw std::invalid_argument("location bootstrap: one or two groups");
  std::vector<Prepared> prepared;
  for (const auto& g : groups) {
    if (g.empty()) throw std::invalid_argument("location bootstrap: an empty group");
    if (g.size() > 0xffffffffULL) throw std::invalid_argument("location bootstrap: group too large");
    prepared.emplace_back(g, statistic == LocationStatistic::median);
  }
  std::vector<double> out(replicates);
  for (std::size_t r = 0; r < replicates; ++r) {
    const double first = prepared[0].resampled(statistic, rng);
    out[r] = first - (prepared.size() == 2 ? prepared[1].resampled(statistic, rng) : reference);
  }
  return out;
}

}  // namespace twofacets::stats
