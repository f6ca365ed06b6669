#pragma once
// Student-type t tests, one-sided. p-values come from boost::math::students_t.
#include <span>

#include "stats/direction.hpp"

namespace twofacets::stats {

struct TTestResult {
  double t = 0.0;   // the statistic
  double df = 0.0;  // degrees of freedom
  double p = 1.0;   // one-sided p-value in the test's direction
};

// Welch's unequal-variance t test (Welch 1947), H1: mean(x) > mean(y) (greater) or < (less).
//   t  = (mean x - mean y) / sqrt(vx / nx + vy / ny), v the sample variances;
//   df = (vx/nx + vy/ny)^2 / ((vx/nx)^2 / (nx - 1) + (vy/ny)^2 / (ny - 1))  (Welch-Satterthwaite);
//   p  = P(T_df >= t) for greater, P(T_df <= t) for less.
// Needs nx, ny >= 2. When both variances are 0 the statistic is +-infinity (or 0 for equal
// means) and p is 0 if the difference lies in the claimed direction, else 1; df is then
// reported as nx + ny - 2.
TTestResult welchTest(std::span<const double> x, std::span<const double> y, Direction direction);

// One-sample t test of H1: mean(x) > mu0 (greater) or < mu0 (less):
//   t = (mean x - mu0) / (s / sqrt n), df = n - 1. Needs n >= 2; zero variance as above.
TTestResult oneSampleTTest(std::span<const double> x, double mu0, Direction direction);

// The one-sided tail probability of a t statistic, shared by both tests.
double studentTTail(double t, double df, Direction direction);

}  // namespace twofacets::stats
