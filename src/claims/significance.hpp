#pragma once
// A claim's test and effect on per-seed summaries. `a` is the first agent's summaries; `b` the
// second agent's (compare) or empty (threshold, within). `reference` is the threshold for
// kind = threshold and 0 for within (unused for compare).
#include <limits>
#include <span>

#include "claims/claim.hpp"

namespace twofacets::claims {

struct TestOutcome {
  double statistic = 0.0;  // t (welch, t), U of a (mann-whitney), W+ (wilcoxon)
  double p = 1.0;          // one-sided, unadjusted
  double df = std::numeric_limits<double>::quiet_NaN();  // t tests only
  double z = std::numeric_limits<double>::quiet_NaN();   // rank tests only
  double probabilityOfImprovement = std::numeric_limits<double>::quiet_NaN();  // mann-whitney only
};

// H0: no difference (compare), or location == reference; H1 in claim.direction.
TestOutcome runClaimTest(Test test, Direction direction, std::span<const double> a,
                         std::span<const double> b, double reference);

// The effect in metric units: compare: mean(a) - mean(b) (welch) or median(a) - median(b)
// (mann-whitney); one sample: mean(a) - reference (t) or median(a) - reference (wilcoxon).
// The InPlace form may reorder a and b (nth_element); it is the bootstrap's statistic.
double claimEffect(Test test, std::span<const double> a, std::span<const double> b, double reference);
double claimEffectInPlace(Test test, std::span<double> a, std::span<double> b, double reference);

// The location the effect uses (mean or median), for centring.
double effectLocation(Test test, std::span<const double> x);

inline double claimReference(const Claim& c) { return c.kind == Kind::threshold ? c.threshold : 0.0; }

}  // namespace twofacets::claims
