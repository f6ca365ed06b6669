#pragma once
// The one-sided Wald z test of an estimate with a known (estimated) standard error against a
// null value, and the matching confidence bound: used for the restricted mean survival time
// (kaplan_meier.hpp) and its difference between two independent groups.
#include "stats/direction.hpp"
#include "stats/kaplan_meier.hpp"

namespace twofacets::stats {

struct ZTestResult {
  double estimate = 0.0;
  double se = 0.0;
  double z = 0.0;  // (estimate - null) / se, +-infinity (or 0) when se = 0
  double p = 1.0;  // one-sided: 1 - Phi(z) for greater, Phi(z) for less; with se = 0 the sign decides (0 or 1)
};

// H1: the estimand > nullValue (greater) or < nullValue (less).
ZTestResult zTest(double estimate, double se, double nullValue, Direction direction);

// The one-sided (1 - a) bound in `side` (lower for greater, upper for less): estimate -+ z_{1-a} se.
double zConfidenceBound(const ZTestResult& r, double a, Direction side);

// The RMST against a value (one group) and the difference of two independent groups' RMSTs
// (their variances add): Royston & Parmar (2013), section "Test based on RMST".
ZTestResult rmstTest(const RestrictedMean& x, double nullValue, Direction direction);
ZTestResult rmstDifferenceTest(const RestrictedMean& x, const RestrictedMean& y, double nullDifference,
                               Direction direction);

}  // namespace twofacets::stats
