#pragma once
// M3a (spec/algorithms.md): the optimal values V* of a slippery maze (E3), the reference the
// estimation error of P3 is measured against when the moves slip (A21).
#include <vector>

#include "env/environment.hpp"
#include "maze/maze.hpp"

namespace twofacets {

// V* of every cell when each move is replaced with probability p by one drawn uniformly from the
// four: the fixed point of V(s) = max_a sum_b P(b | a) [r(s, b) + gamma V(s_b)], with P(b | a) =
// (1 - p) [b = a] + p / 4, V(goal) = 0 (terminal), found by policy iteration (each policy solved
// exactly), so it is exact to rounding. Goal and blocks get 0. p = 0 gives M3's values up to
// rounding; callers use optimalValues then, which is exact.
std::vector<double> slipperyOptimalValues(const Maze& m, const Rewards& r, double gamma, double p);

}  // namespace twofacets
