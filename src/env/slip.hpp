#pragma once
// E3 (spec/algorithms.md): the slippery maze. With probability p the action the agent chose is
// replaced, for the move only, by one drawn uniformly from the four; the agent learns about the
// action it chose (Q, the recency and the detector see that one), as it would in any maze whose
// moves are not what it asked for.
#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets {

// The action the maze executes. p == 0 draws nothing, so a deterministic scenario's runs are
// bit for bit those without the rule; p > 0 draws one R2 value a step and, when it is below p,
// one R4 value in [0, 4).
inline int slipAction(int chosen, double p, Rng& rng) noexcept {
  if (!(p > 0)) return chosen;
  if (uniform01(rng) >= p) return chosen;
  return static_cast<int>(uniformBelow(rng, kActions));
}

}  // namespace twofacets
