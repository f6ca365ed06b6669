#include "stats/log_rank.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <boost/math/distributions/normal.hpp>

namespace twofacets::stats {

LogRankResult logRankTest(std::span<const SurvivalObservation> x, std::span<const SurvivalObservation> y,
                          Direction direction, SurvivalWeight weight) {
  if (x.empty() || y.empty()) throw std::invalid_argument("the log-rank test needs two non-empty groups");
  struct Item {
    double time;
    bool event, inX;
  };
  std::vector<Item> items;
  items.reserve(x.size() + y.size());
  for (const auto& o : x) items.push_back({o.time, o.event, true});
  for (const auto& o : y) items.push_back({o.time, o.event, false});
  for (const auto& it : items)
    if (std::isnan(it.time)) throw std::invalid_argument("the log-rank test: a time is NaN");
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.time < b.time; });
  LogRankResult r;
  double atRisk = static_cast<double>(items.size()), atRiskX = static_cast<double>(x.size());
  for (std::size_t i = 0; i < items.size();) {
    std::size_t j = i;
    double d = 0.0, dx = 0.0, leaving = 0.0, leavingX = 0.0;
    for (; j < items.size() && items[j].time == items[i].time; ++j) {
      leaving += 1.0;
      if (items[j].inX) leavingX += 1.0;
      if (items[j].event) {
        d += 1.0;
        if (items[j].inX) dx += 1.0;
      }
    }
    if (d > 0.0) {
      const double w = weight == SurvivalWeight::gehan ? atRisk : 1.0;
      const double share = atRiskX / atRisk;
      const double e = d * share;
      r.observed += dx;
      r.expected += e;
      r.score += w * (e - dx);
      if (atRisk > 1.0) r.variance += w * w * d * share * (1.0 - share) * (atRisk - d) / (atRisk - 1.0);
    }
    atRisk -= leaving;
    atRiskX -= leavingX;
    i = j;
  }
  if (!(r.variance > 0.0)) return r;
  r.z = directionSign(direction) * r.score / std::sqrt(r.variance);
  r.p = boost::math::cdf(boost::math::complement(boost::math::normal(), r.z));
  return r;
}

}  // namespace twofacets::stats
