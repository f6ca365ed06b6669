#include "detect/statistics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace twofacets {

ZeroVariance parseZeroVariance(std::string_view s) {
  if (s == "limit") return ZeroVariance::Limit;
  if (s == "never") return ZeroVariance::Never;
  throw std::invalid_argument("expected limit or never");
}

std::string_view toString(ZeroVariance z) { return z == ZeroVariance::Limit ? "limit" : "never"; }

PooledT pooledT(std::span<const double> memory, std::span<const double> window) {
  // Each group is shifted by its own first value, so a group of identical observations has
  // exactly zero deviations (and zero variance) whatever rounding its mean would suffer.
  struct Moments {
    double first, meanShift, sumSquares;
  };
  auto moments = [](std::span<const double> x) {
    Moments r{x[0], 0, 0};
    for (double v : x) r.meanShift += v - r.first;
    r.meanShift /= static_cast<double>(x.size());
    for (double v : x) {
      const double d = (v - r.first) - r.meanShift;
      r.sumSquares += d * d;
    }
    return r;
  };
  const Moments mm = moments(memory), mw = moments(window);
  const int k = static_cast<int>(window.size()), m = static_cast<int>(memory.size());
  const int df = k + m - 2;
  const double sp2 = (mm.sumSquares + mw.sumSquares) / df;
  const double diff = (mw.first - mm.first) + (mw.meanShift - mm.meanShift);
  double t;
  if (sp2 > 0) {
    t = diff / std::sqrt(sp2 * (1.0 / k + 1.0 / m));
  } else {
    t = diff == 0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
  }
  return {t, sp2, df};
}

double tCritical(double alpha, int df) {
  const boost::math::students_t dist(df);
  return boost::math::quantile(boost::math::complement(dist, alpha / 2));
}

bool calibratedRejects(const PooledT& t, double critical, ZeroVariance zero) {
  if (!(t.pooledVariance > 0) && zero == ZeroVariance::Never) return false;
  return std::fabs(t.t) > critical;
}

double normalQuantileHalfAlpha(double alpha) {
  return boost::math::quantile(boost::math::normal(), alpha / 2);
}

PrintedTest printedTest(std::span<const double> y, double zHalfAlpha) {
  PrintedTest r{0, 0, 0, false};
  double varStar = 0;
  for (double v : y) {
    r.x += v;
    varStar += v * v;
  }
  const auto n = static_cast<double>(y.size());
  if (y.size() <= 1) {
    r.variance = std::numeric_limits<double>::infinity();
    r.threshold = std::numeric_limits<double>::infinity();
    return r;
  }
  r.variance = varStar / (n - 1);
  const double root = std::sqrt(n) * zHalfAlpha * r.variance;
  r.threshold = root * root;
  r.rejects = std::fabs(r.x) > r.threshold;
  return r;
}

}  // namespace twofacets
