#include "stats/proportion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>

#include "stats/t_tests.hpp"

namespace twofacets::stats {
namespace {

void requireBinomial(std::uint64_t k, std::uint64_t n, double p0) {
  if (n == 0 || k > n) throw std::invalid_argument("binomial test: need 0 <= k <= n, n >= 1");
  if (!(p0 >= 0.0 && p0 <= 1.0)) throw std::invalid_argument("binomial test: p0 must be in [0, 1]");
}

double upperTail(std::uint64_t k, std::uint64_t n, double p0) {  // P(X >= k)
  if (k == 0) return 1.0;
  if (p0 == 0.0) return 0.0;
  if (p0 == 1.0) return 1.0;
  const boost::math::binomial_distribution<double> b(static_cast<double>(n), p0);
  return boost::math::cdf(boost::math::complement(b, static_cast<double>(k - 1)));
}

double lowerTail(std::uint64_t k, std::uint64_t n, double p0) {  // P(X <= k)
  if (k == n) return 1.0;
  if (p0 == 0.0) return 1.0;
  if (p0 == 1.0) return 0.0;
  const boost::math::binomial_distribution<double> b(static_cast<double>(n), p0);
  return boost::math::cdf(b, static_cast<double>(k));
}

}  // namespace

double binomialTestOneSided(std::uint64_t k, std::uint64_t n, double p0, Direction direction) {
  requireBinomial(k, n, p0);
  return direction == Direction::greater ? upperTail(k, n, p0) : lowerTail(k, n, p0);
}

double binomialTestTwoSided(std::uint64_t k, std::uint64_t n, double p0) {
  requireBinomial(k, n, p0);
  return std::min(1.0, 2.0 * std::min(lowerTail(k, n, p0), upperTail(k, n, p0)));
}

ProportionDifferenceResult farringtonManningTest(std::uint64_t k1, std::uint64_t n1, std::uint64_t k2, std::uint64_t n2,
                                                 double delta, Direction direction) {
  if (n1 == 0 || n2 == 0 || k1 > n1 || k2 > n2) throw std::invalid_argument("Farrington-Manning: need 0 <= k <= n, n >= 1");
  if (!(delta > -1.0 && delta < 1.0)) throw std::invalid_argument("Farrington-Manning: delta must be in (-1, 1)");
  ProportionDifferenceResult r;
  const double n1d = static_cast<double>(n1), n2d = static_cast<double>(n2);
  const double p1 = static_cast<double>(k1) / n1d, p2 = static_cast<double>(k2) / n2d;
  r.difference = p1 - p2;
  if (delta == 0.0) {
    r.p1Restricted = r.p2Restricted = (static_cast<double>(k1) + static_cast<double>(k2)) / (n1d + n2d);
  } else {
    // Farrington & Manning (1990), Appendix: the restricted MLE of p1 given p1 - p2 = delta.
    const double theta = n2d / n1d;
    const double a = 1.0 + theta;
    const double b = -(1.0 + theta + p1 + theta * p2 + delta * (theta + 2.0));
    const double c = delta * delta + delta * (2.0 * p1 + theta + 1.0) + p1 + theta * p2;
    const double d = -p1 * delta * (1.0 + delta);
    const double v = b * b * b / (27.0 * a * a * a) - b * c / (6.0 * a * a) + d / (2.0 * a);
    const double uu = b * b / (9.0 * a * a) - c / (3.0 * a);
    const double u = (v >= 0.0 ? 1.0 : -1.0) * std::sqrt(std::max(uu, 0.0));
    const double cosine = u == 0.0 ? 1.0 : std::clamp(v / (u * u * u), -1.0, 1.0);
    const double w = (std::numbers::pi + std::acos(cosine)) / 3.0;
    r.p1Restricted = std::clamp(2.0 * u * std::cos(w) - b / (3.0 * a), 0.0, 1.0);
    r.p2Restricted = std::clamp(r.p1Restricted - delta, 0.0, 1.0);
  }
  const double variance = r.p1Restricted * (1.0 - r.p1Restricted) / n1d + r.p2Restricted * (1.0 - r.p2Restricted) / n2d;
  if (!(variance > 0.0)) return r;
  r.z = directionSign(direction) * (r.difference - delta) / std::sqrt(variance);
  r.p = boost::math::cdf(boost::math::complement(boost::math::normal(), r.z));
  return r;
}

ShareTestResult shareTest(std::span<const double> shares, double p0, Direction direction) {
  if (shares.empty()) throw std::invalid_argument("share test: no shares");
  for (double v : shares)
    if (!(v >= 0.0 && v <= 1.0)) throw std::invalid_argument("share test: a share outside [0, 1]");
  ShareTestResult r;
  const auto [lo, hi] = std::minmax_element(shares.begin(), shares.end());
  const auto n = static_cast<double>(shares.size());
  if (*lo == *hi) {
    r.estimate = *lo;
    r.df = n - 1.0;
    if (*lo == 0.0 || *lo == 1.0) {
      r.exactBound = true;
      const bool atZero = *lo == 0.0;
      // H1 towards the other bound cannot be supported by a point mass at this one.
      const bool towardsMass = atZero ? direction == Direction::less : direction == Direction::greater;
      if (towardsMass) {
        const double q = atZero ? 1.0 - p0 : p0;  // the chance of a seed away from the bound under H0's boundary
        r.p = (atZero ? p0 <= 0.0 : p0 >= 1.0) ? 1.0 : std::pow(std::clamp(q, 0.0, 1.0), n);
      }
      return r;
    }
    r.testable = false;
    return r;
  }
  const TTestResult t = oneSampleTTest(shares, p0, direction);
  r.estimate = t.estimate;
  r.se = t.se;
  r.df = t.df;
  r.statistic = t.t;
  r.p = t.p;
  return r;
}

double shareConfidenceBound(const ShareTestResult& r, std::size_t n, double a, Direction side) {
  if (!(a > 0.0 && a < 1.0) || n == 0) throw std::invalid_argument("a share bound needs a level in (0, 1) and n >= 1");
  if (r.exactBound) {
    const double edge = std::pow(a, 1.0 / static_cast<double>(n));  // 0 of n: the one-sided exact bound
    if (r.estimate == 0.0) return side == Direction::less ? 1.0 - edge : 0.0;
    return side == Direction::greater ? edge : 1.0;
  }
  if (!r.testable) return r.estimate;
  TTestResult t;
  t.estimate = r.estimate;
  t.se = r.se;
  t.df = r.df;
  return tConfidenceBound(t, a, side);
}

}  // namespace twofacets::stats
