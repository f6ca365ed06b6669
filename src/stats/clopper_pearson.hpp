#pragma once
// The Clopper-Pearson ("exact") interval for a binomial proportion (Clopper & Pearson 1934).
#include <cstdint>

namespace twofacets::stats {

struct ProportionInterval {
  double low = 0.0;
  double high = 1.0;
  bool contains(double p) const { return low <= p && p <= high; }
};

// For k successes in n >= 1 trials at confidence c in (0, 1), a = 1 - c:
//   low  = Beta^-1(a / 2; k, n - k + 1)      (0 when k = 0),
//   high = Beta^-1(1 - a / 2; k + 1, n - k)  (1 when k = n),
// the quantiles from boost::math::beta_distribution.
ProportionInterval clopperPearson(std::uint64_t k, std::uint64_t n, double confidence);

}  // namespace twofacets::stats
