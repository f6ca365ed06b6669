#pragma once
// Survival data: the Kaplan-Meier estimator with Greenwood's variance, and the restricted mean
// survival time (RMST) with its variance. The seed is the subject: one observation per seed, a
// time and whether the event was seen by then (otherwise the seed is right-censored there, e.g.
// at the horizon of a run that never adapted).
#include <cstddef>
#include <span>
#include <vector>

namespace twofacets::stats {

struct SurvivalObservation {
  double time = 0.0;
  bool event = false;  // true: the event happened at `time`; false: censored at `time`
};

// Observations from per-seed values censored at a horizon: a value below `horizon` is an event
// at that value, a value at or above it is censored at `horizon` (the claims' adaptation epoch
// writes window end + 1 for a seed that never adapts, and that is the horizon).
std::vector<SurvivalObservation> censoredAtHorizon(std::span<const double> values, double horizon);

// The Kaplan-Meier product-limit estimate (Kaplan & Meier 1958), at the distinct event times
// t_1 < ... < t_k:
//   S(t_j) = prod_{i <= j} (1 - d_i / Y_i),   Y_i = #{time >= t_i}, d_i = #{events at t_i};
// a subject censored at t_i is still at risk at t_i (events before censorings, the usual
// convention). Greenwood's variance (Greenwood 1926):
//   Var S(t_j) = S(t_j)^2 sum_{i <= j} d_i / (Y_i (Y_i - d_i))   (0 where Y_i = d_i ends the curve at 0).
// Reference: Klein & Moeschberger (2003), Survival Analysis, 2nd ed., section 4.2.
struct KaplanMeierCurve {
  std::vector<double> time, atRisk, events, survival, variance;  // one entry per distinct event time
  std::size_t subjects = 0;
  std::size_t eventCount = 0;
  // S(t) = P(T > t): 1 before the first event time, constant between event times (right-continuous).
  double survivalAt(double t) const;
};
KaplanMeierCurve kaplanMeier(std::span<const SurvivalObservation> sample);

// The median survival time: the smallest event time with S(t) <= 0.5; NaN when the curve stays
// above 0.5 (fewer than half the subjects have the event by the last event time).
double kaplanMeierMedian(const KaplanMeierCurve& km);

struct RestrictedMean {
  double horizon = 0.0;
  double value = 0.0;     // mu(tau) = integral_0^tau S(t) dt
  double variance = 0.0;  // its estimated variance (below)
};

// The restricted mean survival time up to tau (Irwin 1949; Royston & Parmar 2013, BMC Med Res
// Methodol 13:152): mu(tau) = integral_0^tau S(t) dt over the Kaplan-Meier curve (times are
// measured from 0), with the variance of Klein & Moeschberger (2003), eq. 4.5.2:
//   Var mu(tau) = sum_{t_i <= tau} A_i^2 d_i / (Y_i (Y_i - d_i)),   A_i = integral_{t_i}^{tau} S(t) dt.
// With censoring only at tau itself, mu(tau) is the plain mean of min(time, tau) and the variance
// is that mean's plug-in variance, sum (x - mean)^2 / n^2 (a unit test checks both).
// Needs tau >= 0; events after tau do not enter.
RestrictedMean restrictedMean(const KaplanMeierCurve& km, double tau);

}  // namespace twofacets::stats
