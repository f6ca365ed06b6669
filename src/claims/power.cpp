#include "claims/power.hpp"

#include <vector>

#include "claims/significance.hpp"

namespace twofacets::claims {

PowerEstimate simulatePower(const Claim& claim, std::span<const double> a, std::span<const double> b,
                            double alpha, std::size_t replicates, Rng& rng) {
  const double shift = stats::directionSign(claim.direction) * claim.minEffect;
  const double reference = claimReference(claim);
  const bool twoSample = isTwoSample(claim.test);
  std::vector<double> pool;
  const double la = effectLocation(claim.test, a);
  for (double v : a) pool.push_back(v - la);
  if (twoSample) {
    const double lb = effectLocation(claim.test, b);
    for (double v : b) pool.push_back(v - lb);
  } else {
    for (double v : a) pool.push_back(la - v);
  }
  std::vector<double> sa(a.size()), sb(twoSample ? b.size() : 0);
  const double offsetA = shift + (twoSample ? 0.0 : reference);
  PowerEstimate est;
  est.replicates = replicates;
  for (std::size_t r = 0; r < replicates; ++r) {
    for (auto& v : sa) v = pool[static_cast<std::size_t>(uniformBelow(rng, pool.size()))] + offsetA;
    for (auto& v : sb) v = pool[static_cast<std::size_t>(uniformBelow(rng, pool.size()))];
    if (runClaimTest(claim.test, claim.direction, sa, sb, reference).p <= alpha) ++est.rejections;
  }
  est.power = replicates == 0 ? 0.0 : static_cast<double>(est.rejections) / static_cast<double>(replicates);
  return est;
}

}  // namespace twofacets::claims
