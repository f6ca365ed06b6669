#pragma once
// A claim's estimand on its per-seed summaries, and one-sided tests of where it lies: the
// building block of the verdict (verdict.hpp), its power (rule_power.hpp) and the A-vs-A check
// (aa.hpp). `a` holds the first agent's per-unit summaries, `b` the second agent's (compare
// claims, aligned unit by unit when the claim is paired) or nothing (threshold, within). The
// claim must be resolved (claim.hpp resolveStatistic).
#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "claims/claim.hpp"

namespace twofacets::claims {

// What the data say about the effect, on the effect's scale (compare: location of a minus
// location of b; threshold: location of a minus the threshold; within: the mean change).
struct Evidence {
  bool estimable = true;
  std::string reason;  // when not estimable: "no events", "zero variance", "point mass at 0.5", ...
  double estimate = std::numeric_limits<double>::quiet_NaN();
  double se = std::numeric_limits<double>::quiet_NaN();
  double df = std::numeric_limits<double>::quiet_NaN();  // infinity for a z test
  // share: every seed at 0 or at 1; rmst (one sample): no seed has the event by the horizon.
  // Decided by the exact binomial bound on the share of seeds away from that bound.
  bool exactBound = false;
  // estimand rmst: per group, the share of units with the event by the horizon and the RMST;
  // the log-rank and Gehan tests of equal curves, one-sided in the claimed direction (compare).
  double eventShareA = std::numeric_limits<double>::quiet_NaN(), eventShareB = std::numeric_limits<double>::quiet_NaN();
  double rmstA = std::numeric_limits<double>::quiet_NaN(), rmstB = std::numeric_limits<double>::quiet_NaN();
  double logRankP = std::numeric_limits<double>::quiet_NaN(), gehanP = std::numeric_limits<double>::quiet_NaN();
};

Evidence claimEvidence(const Claim& claim, std::span<const double> a, std::span<const double> b);

// The one-sided p-value of H1 "effect > value" (greater) or "effect < value" (less), value on the
// effect's scale, by the claim's test: welch / paired_t / t on the means (a threshold claim's t
// is against threshold + value), rmst by the z test of the RMST (difference), share by the share
// test (stats/proportion.hpp), the rank tests under a location shift. Data the estimand cannot
// be estimated from (claimEvidence not estimable) give p = 1: such a test never rejects.
double marginP(const Claim& claim, std::span<const double> a, std::span<const double> b, double value,
               Direction direction);

// The one-sided (1 - level) confidence bound of the effect in `side` (the lower bound for
// greater): the bound the claim's test inverts, so it lies beyond a value exactly when
// marginP(value, side) <= level. NaN for the rank tests and for data that are not estimable.
double confidenceBound(const Claim& claim, const Evidence& e, std::size_t nA, double level, Direction side);

// The three boundaries of the verdict, on the effect's scale: the margin in the claimed
// direction (sign x min_effect) and zero.
// (+ 0.0: a margin of 0 is 0, not -0, in every output.)
inline double marginValue(const Claim& c) { return stats::directionSign(c.direction) * c.minEffect + 0.0; }
inline Direction opposite(Direction d) { return d == Direction::greater ? Direction::less : Direction::greater; }

}  // namespace twofacets::claims
