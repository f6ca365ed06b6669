#pragma once
// B1 (spec/algorithms.md): Boltzmann selection, P(a) = exp(Q'(a)/T) / sum_b exp(Q'(b)/T),
// computed as exp((Q'(a) - max Q')/T) so that no term overflows.
#include <array>
#include <span>

#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets {

// The unnormalised weights exp((q_a - max q)/T); the largest is exactly 1.
std::array<double, kActions> boltzmannWeights(std::span<const double, kActions> q, double t);
std::array<double, kActions> boltzmannProbabilities(std::span<const double, kActions> q, double t);

// Draws one action (one engine draw per call): u = U[0,1) * sum of weights; for each action in
// order, return it if u < its weight, else subtract its weight from u. An action of weight 0
// is never chosen.
int sampleBoltzmann(std::span<const double, kActions> q, double t, Rng& rng);

}  // namespace twofacets
