#include "stats/wilcoxon.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "stats/rank_sum.hpp"

namespace twofacets::stats {

WilcoxonResult wilcoxonSignedRankTest(std::span<const double> x, double mu0, Direction direction) {
  if (x.empty()) throw std::invalid_argument("the Wilcoxon signed-rank test needs a value");
  std::vector<std::pair<double, bool>> items;
  items.reserve(x.size());
  for (double v : x) {
    const double d = v - mu0;
    if (d != 0.0) items.emplace_back(std::fabs(d), d > 0.0);
  }
  WilcoxonResult r;
  r.nonZero = items.size();
  if (items.empty()) return r;
  const RankSum ranks = rankSum(items);
  const double n = static_cast<double>(items.size());
  r.wPlus = ranks.flaggedRankSum;
  const double mu = n * (n + 1.0) / 4.0;
  const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - ranks.tieTerm / 48.0;
  if (!(variance > 0.0)) return r;
  r.z = directionSign(direction) * (r.wPlus - mu) / std::sqrt(variance);
  r.p = boost::math::cdf(boost::math::complement(boost::math::normal(), r.z));
  return r;
}

WilcoxonResult pairedWilcoxonTest(std::span<const double> x, std::span<const double> y, double nullDifference,
                                  Direction direction) {
  if (x.size() != y.size()) throw std::invalid_argument("the paired signed-rank test needs two samples of one size");
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = x[i] - y[i];
  return wilcoxonSignedRankTest(d, nullDifference, direction);
}

}  // namespace twofacets::stats
