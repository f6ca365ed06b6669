#include "explore/boltzmann.hpp"

namespace twofacets {

std::array<double, kActions> boltzmannWeights(std::span<const double, kActions> q, double t) {
  return boltzmannWeights<kActions>(q, t);
}

std::array<double, kActions> boltzmannProbabilities(std::span<const double, kActions> q, double t) {
  return boltzmannProbabilities<kActions>(q, t);
}

int sampleBoltzmann(std::span<const double, kActions> q, double t, Rng& rng) {
  return sampleBoltzmann<kActions>(q, t, rng);
}

}  // namespace twofacets
