#include "explore/boltzmann.hpp"

#include <algorithm>
#include <cmath>

namespace twofacets {

std::array<double, kActions> boltzmannWeights(std::span<const double, kActions> q, double t) {
  const double top = *std::max_element(q.begin(), q.end());
  std::array<double, kActions> w{};
  for (std::size_t a = 0; a < kActions; ++a) w[a] = std::exp((q[a] - top) / t);
  return w;
}

std::array<double, kActions> boltzmannProbabilities(std::span<const double, kActions> q, double t) {
  auto w = boltzmannWeights(q, t);
  double sum = 0;
  for (double x : w) sum += x;
  for (double& x : w) x /= sum;
  return w;
}

int sampleBoltzmann(std::span<const double, kActions> q, double t, Rng& rng) {
  const auto w = boltzmannWeights(q, t);
  double sum = 0;
  for (double x : w) sum += x;
  double u = uniform01(rng) * sum;
  int last = 0;
  for (int a = 0; a < kActions; ++a) {
    const double wa = w[static_cast<std::size_t>(a)];
    if (wa <= 0) continue;
    if (u < wa) return a;
    u -= wa;
    last = a;
  }
  return last;  // rounding left u at or above the last weight
}

}  // namespace twofacets
