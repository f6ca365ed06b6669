#include "stats/z_test.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>

namespace twofacets::stats {

ZTestResult zTest(double estimate, double se, double nullValue, Direction direction) {
  if (!(se >= 0.0) || std::isnan(estimate)) throw std::invalid_argument("z test: needs a finite estimate and se >= 0");
  ZTestResult r{estimate, se, 0.0, 1.0};
  const double difference = estimate - nullValue;
  if (se == 0.0) {
    const double inf = std::numeric_limits<double>::infinity();
    r.z = difference > 0 ? inf : (difference < 0 ? -inf : 0.0);
    r.p = directionSign(direction) * difference > 0 ? 0.0 : 1.0;
    return r;
  }
  r.z = difference / se;
  const boost::math::normal n;
  r.p = direction == Direction::greater ? boost::math::cdf(boost::math::complement(n, r.z)) : boost::math::cdf(n, r.z);
  return r;
}

double zConfidenceBound(const ZTestResult& r, double a, Direction side) {
  if (!(a > 0.0 && a < 1.0)) throw std::invalid_argument("a confidence bound needs a level in (0, 1)");
  if (r.se == 0.0) return r.estimate;
  const double q = boost::math::quantile(boost::math::complement(boost::math::normal(), a));
  return r.estimate - directionSign(side) * q * r.se;
}

ZTestResult rmstTest(const RestrictedMean& x, double nullValue, Direction direction) {
  return zTest(x.value, std::sqrt(x.variance), nullValue, direction);
}

ZTestResult rmstDifferenceTest(const RestrictedMean& x, const RestrictedMean& y, double nullDifference,
                               Direction direction) {
  if (x.horizon != y.horizon) throw std::invalid_argument("RMST difference: the two horizons differ");
  return zTest(x.value - y.value, std::sqrt(x.variance + y.variance), nullDifference, direction);
}

}  // namespace twofacets::stats
