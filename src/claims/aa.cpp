#include "claims/aa.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "claims/power.hpp"
#include "claims/significance.hpp"

namespace twofacets::claims {

AaOutcome aaCheck(const Claim& claim, std::span<const double> a, double alpha, std::size_t repeats, Rng& rng) {
  if (a.size() < 4 || repeats == 0) throw std::invalid_argument("A-vs-A needs 4 seeds and 1 repeat");
  AaOutcome o;
  o.nPerHalf = a.size() / 2;
  o.repeats = repeats;
  std::vector<std::size_t> order(a.size());
  std::vector<double> h1(o.nPerHalf), h2(o.nPerHalf);
  const bool twoSample = isTwoSample(claim.test);
  for (std::size_t r = 0; r < repeats; ++r) {
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (std::size_t i = order.size() - 1; i > 0; --i)
      std::swap(order[i], order[static_cast<std::size_t>(uniformBelow(rng, i + 1))]);
    for (std::size_t i = 0; i < o.nPerHalf; ++i) {
      h1[i] = a[order[i]];
      h2[i] = a[order[o.nPerHalf + i]];
    }
    double p = 1.0;
    if (twoSample) {
      p = runClaimTest(claim.test, claim.direction, h1, h2, 0.0).p;
    } else {
      for (std::size_t i = 0; i < o.nPerHalf; ++i) h1[i] -= h2[i];
      p = runClaimTest(claim.test, claim.direction, h1, {}, 0.0).p;
    }
    if (p <= alpha) ++o.rejections;
  }
  const double n = static_cast<double>(repeats);
  o.rate = static_cast<double>(o.rejections) / n;
  o.se = std::sqrt(o.rate * (1.0 - o.rate) / n);
  o.bound = alpha + 3.0 * o.se;
  o.withinBound = o.rate <= o.bound;
  o.exact = stats::clopperPearson(o.rejections, repeats, 0.95);
  return o;
}

AaOutcome knownEffectCheck(const Claim& claim, std::span<const double> population, std::size_t nA, std::size_t nB,
                           double trueEffect, double alpha, std::size_t trials, double confidence, Rng& rng) {
  if (population.empty() || nA == 0 || trials == 0) throw std::invalid_argument("a known-effect check needs data");
  const bool twoSample = isTwoSample(claim.test);
  const double offset = trueEffect + (twoSample ? 0.0 : claimReference(claim));
  std::vector<double> sa(nA), sb(twoSample ? nB : 0);
  AaOutcome o;
  o.nPerHalf = nA;
  o.repeats = trials;
  for (std::size_t r = 0; r < trials; ++r) {
    for (auto& v : sa) v = population[static_cast<std::size_t>(uniformBelow(rng, population.size()))] + offset;
    for (auto& v : sb) v = population[static_cast<std::size_t>(uniformBelow(rng, population.size()))];
    if (boundaryTest(claim, sa, sb).p <= alpha) ++o.rejections;
  }
  const double n = static_cast<double>(trials);
  o.rate = static_cast<double>(o.rejections) / n;
  o.se = std::sqrt(o.rate * (1.0 - o.rate) / n);
  o.exact = stats::clopperPearson(o.rejections, trials, confidence);
  return o;
}

}  // namespace twofacets::claims
