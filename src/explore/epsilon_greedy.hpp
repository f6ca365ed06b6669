#pragma once
// B3 (spec/algorithms.md): epsilon-greedy selection with random tie-breaking, the textbook's
// rule (Sutton & Barto 2nd ed., section 8.3; the public reproduction of its Examples 8.2-8.3).
#include <array>
#include <cstdint>
#include <span>

#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets {

// One draw of R2 decides whether to explore (u < epsilon); an exploring step then takes R4 over
// all four actions, a greedy one R4 over the actions whose value equals the row's maximum
// exactly (only when there are two or more, so a row with one best action draws once).
inline int chooseEpsilonGreedy(std::span<const double, kActions> q, double epsilon, Rng& rng) {
  if (uniform01(rng) < epsilon) return static_cast<int>(uniformBelow(rng, kActions));
  double best = q[0];
  for (std::size_t a = 1; a < kActions; ++a)
    if (q[a] > best) best = q[a];
  std::array<int, kActions> ties{};
  std::uint64_t n = 0;
  for (std::size_t a = 0; a < kActions; ++a)
    if (q[a] == best) ties[n++] = static_cast<int>(a);
  return n == 1 ? ties[0] : ties[uniformBelow(rng, n)];
}

}  // namespace twofacets
