#pragma once
// D2-D4 (spec/algorithms.md): the change detector's statistics as free functions on samples.
#include <span>
#include <string_view>

namespace twofacets {

// A9 (spec/ambiguities.md): what a sample with zero pooled variance means.
enum class ZeroVariance {
  Limit,  // the limit of the t statistic: a change iff the means differ (|t| = inf)
  Never,  // no variance, no test: never a change
};
ZeroVariance parseZeroVariance(std::string_view s);  // throws std::invalid_argument
std::string_view toString(ZeroVariance z);

struct PooledT {
  double t;       // (mean(window) - mean(memory)) / (s_p sqrt(1/k + 1/m)); +-inf or 0 at s_p = 0
  double pooledVariance;
  int df;         // k + m - 2
};
// D2: the pooled two-sample t statistic of the window (latest k observations) against the
// memory (the m observations before them). Each group is shifted by its first value, so that
// identical observations give exactly zero variance. Requires k >= 1, m >= 1, k + m >= 3.
PooledT pooledT(std::span<const double> memory, std::span<const double> window);

// D3: the two-sided critical value t_{df, 1 - alpha/2} (Boost.Math).
double tCritical(double alpha, int df);
// D3: the calibrated decision. With zero pooled variance: Limit rejects iff the means differ.
bool calibratedRejects(const PooledT& t, double critical, ZeroVariance zero);

struct PrintedTest {
  double x;          // X = sum of Y over the window
  double variance;   // Var = Var* / (n - 1), Var* = sum of Y^2, n = window length
  double threshold;  // [sqrt(n) * Phi^-1(alpha/2) * Var]^2
  bool rejects;      // |X| > threshold
};
// D4: Figure 7's steps 8, 11 and 12 exactly as printed, on the window's Y = r + gamma V(s') - Q.
// n <= 1 never rejects (Var* / 0).
PrintedTest printedTest(std::span<const double> y, double zHalfAlpha);
// Phi^-1(alpha/2), the standard normal quantile (negative for alpha < 1).
double normalQuantileHalfAlpha(double alpha);

}  // namespace twofacets
