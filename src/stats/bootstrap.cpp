#include "stats/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stats/descriptive.hpp"

namespace twofacets::stats {

std::vector<double> stratifiedBootstrapReplicates(std::span<const std::vector<double>> groups,
                                                  const GroupsStatistic& statistic,
                                                  std::size_t replicates, Rng& rng) {
  if (groups.empty()) throw std::invalid_argument("bootstrap: no groups");
  std::vector<std::vector<double>> resampled;
  for (const auto& g : groups) {
    if (g.empty()) throw std::invalid_argument("bootstrap: an empty group");
    resampled.emplace_back(g.size());
  }
  std::vector<double> out(replicates);
  for (std::size_t r = 0; r < replicates; ++r) {
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const auto& source = groups[k];
      auto& target = resampled[k];
      const std::uint64_t n = source.size();
      for (auto& v : target) v = source[static_cast<std::size_t>(uniformBelow(rng, n))];
    }
    out[r] = statistic(resampled);
  }
  return out;
}

BootstrapInterval percentileInterval(std::vector<double>& replicates, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("bootstrap: confidence must be in (0, 1)");
  for (double v : replicates)
    if (std::isnan(v)) throw std::invalid_argument("bootstrap: a replicate is NaN");
  std::sort(replicates.begin(), replicates.end());
  return {quantileOfSorted(replicates, (1.0 - confidence) / 2.0),
          quantileOfSorted(replicates, (1.0 + confidence) / 2.0)};
}

BootstrapInterval percentileBootstrap(std::span<const double> sample, const SampleStatistic& statistic,
                                      std::size_t replicates, double confidence, Rng& rng) {
  const std::vector<std::vector<double>> groups{std::vector<double>(sample.begin(), sample.end())};
  auto values = stratifiedBootstrapReplicates(
      groups, [&](std::span<std::vector<double>> g) { return statistic(g[0]); }, replicates, rng);
  return percentileInterval(values, confidence);
}

BootstrapInterval stratifiedBootstrap(std::span<const std::vector<double>> groups,
                                      const GroupsStatistic& statistic, std::size_t replicates,
                                      double confidence, Rng& rng) {
  auto values = stratifiedBootstrapReplicates(groups, statistic, replicates, rng);
  return percentileInterval(values, confidence);
}

}  // namespace twofacets::stats
