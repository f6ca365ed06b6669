#include "stats/holm.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace twofacets::stats {

std::vector<double> holmAdjust(std::span<const double> p) {
  const std::size_t m = p.size();
  for (double v : p)
    if (!(v >= 0.0 && v <= 1.0)) throw std::invalid_argument("Holm: p-values must be in [0, 1]");
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - j) * p[order[j]]));
    adjusted[order[j]] = running;
  }
  return adjusted;
}

std::vector<double> holmLevels(std::span<const double> p, double alpha) {
  if (!(alpha > 0.0 && alpha < 1.0)) throw std::invalid_argument("Holm: alpha must be in (0, 1)");
  const auto adjusted = holmAdjust(p);
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> level(m, 0.0);
  double stop = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    const double here = alpha / static_cast<double>(m - j);
    if (stop == 0.0 && adjusted[order[j]] <= alpha) level[order[j]] = here;
    else {
      if (stop == 0.0) stop = here;
      level[order[j]] = stop;
    }
  }
  return level;
}

}  // namespace twofacets::stats
