// src/stats/resampled_location.hpp: locations of count-encoded resamples equal those of the
// expanded resamples.
#include "stats/resampled_location.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/rng.hpp"
#include "stats/descriptive.hpp"

namespace twofacets::stats {
namespace {

TEST(ResampledLocation, MatchesTheExpandedResample) {
  Rng rng = makeStream(2006, "stats_tests", "resampled-location", 0);
  for (std::size_t n : {1u, 2u, 3u, 4u, 7u, 8u, 25u, 100u}) {
    // Whole-number values (with ties) keep every sum exact, so the comparison is exact.
    std::vector<double> values(n);
    for (auto& v : values) v = static_cast<double>(uniformBelow(rng, 12));
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return values[a] < values[b]; });
    const std::size_t b = 50;
    std::vector<std::uint32_t> counts(n * b, 0);
    std::vector<std::vector<double>> expanded(b);
    for (std::size_t r = 0; r < b; ++r)
      for (std::size_t k = 0; k < n; ++k) {
        const auto i = static_cast<std::size_t>(uniformBelow(rng, n));
        ++counts[i * b + r];
        expanded[r].push_back(values[i]);
      }
    const auto loc = resampledLocations(values, order, counts, b);
    for (std::size_t r = 0; r < b; ++r) {
      EXPECT_EQ(loc.mean[r], mean(expanded[r])) << "n " << n << " r " << r;
      EXPECT_EQ(loc.median[r], median(expanded[r])) << "n " << n << " r " << r;
      EXPECT_EQ(loc.iqm[r], interquartileMean(expanded[r])) << "n " << n << " r " << r;
    }
  }
}

TEST(ResampledLocation, RejectsCountsThatDoNotSumToN) {
  const std::vector<double> values{1, 2};
  const std::vector<std::uint32_t> order{0, 1}, counts{1, 0};  // b = 1: one value drawn of two
  EXPECT_THROW(resampledLocations(values, order, counts, 1), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets::stats
