#pragma once
// Tests of proportions. The seed is the unit: a per-seed share (the fraction of a window's
// epochs that were capped) is a bounded value in [0, 1], and the share of seeds with an event is
// a binomial count.
#include <cstdint>
#include <span>

#include "stats/direction.hpp"

namespace twofacets::stats {

// The exact one-sided binomial test (k successes in n trials), H1 p > p0 (greater) or p < p0
// (less): P(X >= k | n, p0) or P(X <= k | n, p0), from boost::math::binomial_distribution.
double binomialTestOneSided(std::uint64_t k, std::uint64_t n, double p0, Direction direction);

// The exact two-sided binomial test by doubling the smaller tail (the "central" test),
// min(1, 2 min(P(X <= k), P(X >= k))): it rejects at level a exactly when the Clopper-Pearson
// interval at 1 - a (clopper_pearson.hpp) excludes p0, so the two say the same thing.
double binomialTestTwoSided(std::uint64_t k, std::uint64_t n, double p0);

// Farrington & Manning's (1990, Stat Med 9:1447-1454) score test of a difference of two
// independent binomial proportions against a margin, H1 p1 - p2 > delta (greater) or < delta
// (less): z = (p1^ - p2^ - delta) / sqrt(p1~ (1 - p1~) / n1 + p2~ (1 - p2~) / n2), where
// (p1~, p2~) is the maximum-likelihood estimate under p1 - p2 = delta, the root of their cubic
// in closed form (Farrington & Manning, Appendix). delta = 0 is the pooled two-proportion z test.
// Needs n1, n2 >= 1 and delta in (-1, 1). A zero variance under H0 (both shares at the same
// bound with delta = 0) gives z = 0, p = 1.
struct ProportionDifferenceResult {
  double difference = 0.0;  // p1^ - p2^
  double p1Restricted = 0.0, p2Restricted = 0.0;
  double z = 0.0;
  double p = 1.0;
};
ProportionDifferenceResult farringtonManningTest(std::uint64_t k1, std::uint64_t n1, std::uint64_t k2, std::uint64_t n2,
                                                 double delta, Direction direction);

// The mean of per-seed shares in [0, 1] against a value, H1 mean > p0 (greater) or < p0 (less).
// The seed is the cluster of its epochs, so the variance is the between-seed one: with the shares
// not all equal, the one-sample t test on them (for equal cluster sizes the cluster-adjusted test
// of a proportion, Donner & Klar 2000, section 6.2). With every share at a bound, 0 or 1 (a point
// mass: no capped epoch in any seed, or every epoch capped in every seed), that t test has no
// variance; the exact binomial bound decides instead: if every share is 0 then no seed has a
// positive share, and under H0 mean >= p0 the probability q of a positive share is >= p0, so
// p = (1 - p0)^n (H1 less); every share 1 mirrors it, p = p0^n (H1 greater); the other direction
// gets p = 1. All shares equal to one value strictly inside (0, 1), or n < 2, cannot be tested:
// `testable` is false and p = 1.
struct ShareTestResult {
  double estimate = 0.0;  // the mean share
  double se = 0.0;        // s / sqrt(n) (0 for a point mass)
  double df = 0.0;
  double statistic = 0.0; // t, or 0 for the exact bound
  double p = 1.0;
  bool exactBound = false;  // a point mass at 0 or 1, decided by the binomial bound
  bool testable = true;
};
ShareTestResult shareTest(std::span<const double> shares, double p0, Direction direction);

// The one-sided (1 - a) confidence bound of the mean share in `side` (lower for greater, upper
// for less): the t bound, or at a point mass at 0 the exact upper bound 1 - a^(1/n) (at 1 the
// lower bound a^(1/n)), the other side being the bound itself.
double shareConfidenceBound(const ShareTestResult& r, std::size_t n, double a, Direction side);

}  // namespace twofacets::stats
