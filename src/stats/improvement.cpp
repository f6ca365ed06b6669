#include "stats/improvement.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "stats/descriptive.hpp"

namespace twofacets::stats {
namespace {

// U / (nx ny) of two sorted samples by one merge.
double sortedImprovement(std::span<const double> x, std::span<const double> y) {
  double u = 0.0;
  std::size_t below = 0, upTo = 0;  // y values < v, and <= v
  for (double v : x) {
    while (below < y.size() && y[below] < v) ++below;
    if (upTo < below) upTo = below;
    while (upTo < y.size() && y[upTo] <= v) ++upTo;
    u += static_cast<double>(below) + 0.5 * static_cast<double>(upTo - below);
  }
  return u / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

}  // namespace

double probabilityOfImprovement(std::span<const double> x, std::span<const double> y) {
  if (x.empty() || y.empty()) throw std::invalid_argument("probability of improvement: an empty sample");
  std::vector<double> sx(x.begin(), x.end()), sy(y.begin(), y.end());
  std::sort(sx.begin(), sx.end());
  std::sort(sy.begin(), sy.end());
  return sortedImprovement(sx, sy);
}

BootstrapInterval probabilityOfImprovementInterval(std::span<const double> x, std::span<const double> y,
                                                   std::size_t replicates, double confidence, Rng& rng) {
  const std::vector<std::vector<double>> groups{{x.begin(), x.end()}, {y.begin(), y.end()}};
  return stratifiedBootstrap(
      groups,
      [](std::span<std::vector<double>> g) {
        std::sort(g[0].begin(), g[0].end());
        std::sort(g[1].begin(), g[1].end());
        return sortedImprovement(g[0], g[1]);
      },
      replicates, confidence, rng);
}

BootstrapInterval interquartileMeanInterval(std::span<const double> x, std::size_t replicates, double confidence,
                                            Rng& rng) {
  return percentileBootstrap(x, [](std::span<double> s) { return interquartileMeanInPlace(s); }, replicates, confidence,
                             rng);
}

}  // namespace twofacets::stats
