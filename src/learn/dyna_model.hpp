#pragma once
// K1-K2 (spec/algorithms.md): Dyna-Q's learnt model of a deterministic maze (Sutton & Barto
// 2nd ed., section 8.2): for every pair tried, the transition last seen from it. A class
// because the order of the visited states and of each state's tried actions is what the
// planning draws index, and it must stay in step with the table.
#include <array>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "env/environment.hpp"

namespace twofacets {

struct ModelSample {
  int state;
  int action;
  Transition transition;
  bool untried;  // K2's stand-in for an action never tried from a visited state: back to the state, reward 0
};

class DynaModel {
 public:
  explicit DynaModel(int states);
  // K1: after a real step from s with a; a later step of the same pair replaces the transition.
  void record(int s, int a, Transition t);
  // K2: a visited state uniformly (R4 over the states in the order first visited), then an
  // action uniformly: over all four when `untried` (the actions never tried stand in as a
  // step back to the state with reward 0), else over the state's tried actions in the order
  // first tried. Needs at least one recorded pair.
  ModelSample sample(bool untried, Rng& rng) const;
  bool empty() const { return visited_.empty(); }
  int visitedStates() const { return static_cast<int>(visited_.size()); }
  bool tried(int s, int a) const { return known_[pair(s, a)] != 0; }

 private:
  static std::size_t pair(int s, int a) { return static_cast<std::size_t>(s * kActions + a); }
  std::vector<Transition> next_;               // per pair
  std::vector<std::uint8_t> known_;            // per pair: tried at least once
  std::vector<std::array<std::int8_t, kActions>> order_;  // per state: actions in the order first tried
  std::vector<std::uint8_t> count_;            // per state: how many actions tried
  std::vector<int> visited_;                   // states with a tried action, in the order first tried
};

}  // namespace twofacets
