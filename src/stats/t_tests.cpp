#include "stats/t_tests.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "stats/descriptive.hpp"

namespace twofacets::stats {
namespace {

// A zero standard error: the sign of the difference decides, without a distribution.
TTestResult degenerate(double difference, double df, Direction direction, double estimate) {
  const double inf = std::numeric_limits<double>::infinity();
  const double t = difference > 0 ? inf : (difference < 0 ? -inf : 0.0);
  const bool inDirection = directionSign(direction) * difference > 0;
  return {t, df, inDirection ? 0.0 : 1.0, estimate, 0.0};
}

}  // namespace

double studentTTail(double t, double df, Direction direction) {
  if (std::isinf(df)) {  // the limit (df overflowed from vanishing variances): the normal
    const boost::math::normal z;
    return direction == Direction::greater ? boost::math::cdf(boost::math::complement(z, t)) : boost::math::cdf(z, t);
  }
  const boost::math::students_t dist(df);
  return direction == Direction::greater ? boost::math::cdf(boost::math::complement(dist, t))
                                         : boost::math::cdf(dist, t);
}

TTestResult welchTest(std::span<const double> x, std::span<const double> y, Direction direction) {
  return welchTest(x, y, 0.0, direction);
}

TTestResult welchTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                      Direction direction) {
  if (x.size() < 2 || y.size() < 2) throw std::invalid_argument("Welch's t test needs two values per group");
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double a = sampleVariance(x) / nx, b = sampleVariance(y) / ny;
  const double estimate = mean(x) - mean(y);
  const double difference = estimate - nullDifference;
  const double se2 = a + b;
  if (se2 == 0.0) return degenerate(difference, nx + ny - 2.0, direction, estimate);
  const double t = difference / std::sqrt(se2);
  const double denominator = a * a / (nx - 1.0) + b * b / (ny - 1.0);
  const double df = denominator > 0.0 ? se2 * se2 / denominator : std::numeric_limits<double>::infinity();
  return {t, df, studentTTail(t, df, direction), estimate, std::sqrt(se2)};
}

TTestResult oneSampleTTest(std::span<const double> x, double mu0, Direction direction) {
  if (x.size() < 2) throw std::invalid_argument("the one-sample t test needs two values");
  const double n = static_cast<double>(x.size());
  const double estimate = mean(x);
  const double difference = estimate - mu0;
  const double se2 = sampleVariance(x) / n;
  if (se2 == 0.0) return degenerate(difference, n - 1.0, direction, estimate);
  const double t = difference / std::sqrt(se2);
  return {t, n - 1.0, studentTTail(t, n - 1.0, direction), estimate, std::sqrt(se2)};
}

TTestResult pairedTTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                        Direction direction) {
  if (x.size() != y.size()) throw std::invalid_argument("the paired t test needs pairs (two samples of one size)");
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = x[i] - y[i];
  return oneSampleTTest(d, nullDifference, direction);
}

double tConfidenceBound(const TTestResult& r, double a, Direction side) {
  if (!(a > 0.0 && a < 1.0)) throw std::invalid_argument("a confidence bound needs a level in (0, 1)");
  if (r.se == 0.0) return r.estimate;
  double q = 0.0;
  if (std::isinf(r.df)) {
    q = boost::math::quantile(boost::math::complement(boost::math::normal(), a));
  } else {
    q = boost::math::quantile(boost::math::complement(boost::math::students_t(r.df), a));
  }
  return r.estimate - directionSign(side) * q * r.se;
}

}  // namespace twofacets::stats
