#pragma once
// Student-type t tests, one-sided. p-values come from boost::math::students_t.
#include <span>

#include "stats/direction.hpp"

namespace twofacets::stats {

struct TTestResult {
  double t = 0.0;   // the statistic
  double df = 0.0;  // degrees of freedom
  double p = 1.0;   // one-sided p-value in the test's direction
  double estimate = 0.0;  // the mean difference (or mean minus nothing: the mean), before the null value
  double se = 0.0;        // its standard error
};

// Welch's unequal-variance t test (Welch 1947), H1: mean(x) > mean(y) (greater) or < (less).
//   t  = (mean x - mean y) / sqrt(vx / nx + vy / ny), v the sample variances;
//   df = (vx/nx + vy/ny)^2 / ((vx/nx)^2 / (nx - 1) + (vy/ny)^2 / (ny - 1))  (Welch-Satterthwaite);
//   p  = P(T_df >= t) for greater, P(T_df <= t) for less.
// Needs nx, ny >= 2. When both variances are 0 the statistic is +-infinity (or 0 for equal
// means) and p is 0 if the difference lies in the claimed direction, else 1; df is then
// reported as nx + ny - 2.
TTestResult welchTest(std::span<const double> x, std::span<const double> y, Direction direction);
// The same against a margin: H1 mean(x) - mean(y) > nullDifference (greater) or < nullDifference
// (less), t = (mean x - mean y - nullDifference) / se; nullDifference = 0 is the test above.
TTestResult welchTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                      Direction direction);

// One-sample t test of H1: mean(x) > mu0 (greater) or < mu0 (less):
//   t = (mean x - mu0) / (s / sqrt n), df = n - 1. Needs n >= 2; zero variance as above.
TTestResult oneSampleTTest(std::span<const double> x, double mu0, Direction direction);

// The paired t test (Student 1908): the one-sample t test of the per-unit differences
// d_i = x_i - y_i against nullDifference, H1 mean(d) > nullDifference (greater) or < (less).
// x and y are paired by position (the same seed); sizes must agree. estimate = mean(d).
TTestResult pairedTTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                        Direction direction);

// The one-sided (1 - a) confidence bound of a t test's estimate in `side`: the lower bound
// estimate - t_{1-a, df} se for greater, the upper bound estimate + t_{1-a, df} se for less
// (the bound lies beyond a null value exactly when the test rejects it at level a). A zero
// standard error gives the estimate itself.
double tConfidenceBound(const TTestResult& r, double a, Direction side);

// The one-sided tail probability of a t statistic, shared by both tests.
double studentTTail(double t, double df, Direction direction);

}  // namespace twofacets::stats
