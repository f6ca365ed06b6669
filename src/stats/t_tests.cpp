#include "stats/t_tests.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "stats/descriptive.hpp"

namespace twofacets::stats {
namespace {

// A zero standard error: the sign of the difference decides, without a distribution.
TTestResult degenerate(double difference, double df, Direction direction) {
  const double inf = std::numeric_limits<double>::infinity();
  const double t = difference > 0 ? inf : (difference < 0 ? -inf : 0.0);
  const bool inDirection = directionSign(direction) * difference > 0;
  return {t, df, inDirection ? 0.0 : 1.0};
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
  if (x.size() < 2 || y.size() < 2) throw std::invalid_argument("Welch's t test needs two values per group");
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double a = sampleVariance(x) / nx, b = sampleVariance(y) / ny;
  const double difference = mean(x) - mean(y);
  const double se2 = a + b;
  if (se2 == 0.0) return degenerate(difference, nx + ny - 2.0, direction);
  const double t = difference / std::sqrt(se2);
  const double denominator = a * a / (nx - 1.0) + b * b / (ny - 1.0);
  const double df = denominator > 0.0 ? se2 * se2 / denominator : std::numeric_limits<double>::infinity();
  return {t, df, studentTTail(t, df, direction)};
}

TTestResult oneSampleTTest(std::span<const double> x, double mu0, Direction direction) {
  if (x.size() < 2) throw std::invalid_argument("the one-sample t test needs two values");
  const double n = static_cast<double>(x.size());
  const double difference = mean(x) - mu0;
  const double se2 = sampleVariance(x) / n;
  if (se2 == 0.0) return degenerate(difference, n - 1.0, direction);
  const double t = difference / std::sqrt(se2);
  return {t, n - 1.0, studentTTail(t, n - 1.0, direction)};
}

}  // namespace twofacets::stats
