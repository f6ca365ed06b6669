#include "stats/rank_sum.hpp"

#include <algorithm>

namespace twofacets::stats {

RankSum rankSum(std::vector<std::pair<double, bool>>& items) {
  std::sort(items.begin(), items.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  RankSum r;
  const std::size_t n = items.size();
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    std::size_t flagged = 0;
    while (j < n && items[j].first == items[i].first) flagged += items[j++].second ? std::size_t{1} : std::size_t{0};
    const double t = static_cast<double>(j - i);
    const double midrank = static_cast<double>(i) + (t + 1.0) / 2.0;  // ranks i+1 .. j
    r.flaggedRankSum += midrank * static_cast<double>(flagged);
    r.tieTerm += t * t * t - t;
    i = j;
  }
  return r;
}

}  // namespace twofacets::stats
