#include "stats/mann_whitney.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "stats/rank_sum.hpp"

namespace twofacets::stats {

MannWhitneyResult mannWhitneyTest(std::span<const double> x, std::span<const double> y,
                                  Direction direction) {
  if (x.empty() || y.empty()) throw std::invalid_argument("the Mann-Whitney test needs two non-empty groups");
  std::vector<std::pair<double, bool>> items;
  items.reserve(x.size() + y.size());
  for (double v : x) items.emplace_back(v, true);
  for (double v : y) items.emplace_back(v, false);
  const RankSum ranks = rankSum(items);
  const double nx = static_cast<double>(x.size()), ny = static_cast<double>(y.size());
  const double n = nx + ny;
  MannWhitneyResult r;
  r.u = ranks.flaggedRankSum - nx * (nx + 1.0) / 2.0;
  r.probabilityOfImprovement = r.u / (nx * ny);
  const double mu = nx * ny / 2.0;
  const double variance = n > 1.0 ? nx * ny / 12.0 * ((n + 1.0) - ranks.tieTerm / (n * (n - 1.0))) : 0.0;
  if (!(variance > 0.0)) return r;  // z = 0, p = 1
  r.z = (directionSign(direction) * (r.u - mu) - 0.5) / std::sqrt(variance);
  r.p = boost::math::cdf(boost::math::complement(boost::math::normal(), r.z));
  return r;
}

MannWhitneyResult mannWhitneyTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                                  Direction direction) {
  std::vector<double> moved(x.begin(), x.end());
  for (auto& v : moved) v -= nullDifference;
  return mannWhitneyTest(moved, y, direction);
}

}  // namespace twofacets::stats
