#pragma once
// The shared baseline (/work/shared/bench/naive_loop.cpp) generalised from its 7x7 literal
// maze to any maze (issue 15 item 4): Boltzmann Q-learning with the paper's rules, the same
// draws, the same order of operations, and recency kept the straightforward way, by adding 1
// to every pair of the table on every step and multiplying every pair by 0.8 at every epoch
// end. So its RBE step costs a pass over 4 rows cols pairs, which is what the project's
// clocked Recency avoids. Only the maze (start, goal, blocks) and the epoch cap are
// parameters; on spec/mazes' 7x7 layout with cap 5000 it is the shared loop's algorithm.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "maze/maze.hpp"

namespace twofacets::naive {

inline long runOnMaze(const Maze& m, bool rbe, long budget, long cap) {
  const int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
  std::mt19937_64 rng(7);
  auto U = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  const auto pairs = static_cast<std::size_t>(m.size()) * 4;
  std::vector<double> Q(pairs), R(pairs, 0.0);
  for (auto& q : Q) q = U();
  auto open = [&](int r, int c) { return m.inside(r, c) && m.isFree(m.index(r, c)); };
  double T = 9;
  long steps = 0;
  while (steps < budget) {
    int r = m.row(m.start), c = m.col(m.start);
    for (long st = 0; st < cap && steps < budget; ++st) {
      const auto s = static_cast<std::size_t>(m.index(r, c));
      double qp[4], mx = -1e300, w[4], sum = 0;
      for (std::size_t a = 0; a < 4; a++) {
        qp[a] = Q[s * 4 + a] + (rbe ? 1e-3 * R[s * 4 + a] : 0);
        mx = std::max(mx, qp[a]);
      }
      for (std::size_t a = 0; a < 4; a++) {
        w[a] = std::exp((qp[a] - mx) / T);
        sum += w[a];
      }
      double u = U() * sum;
      std::size_t a = 0;
      while (a < 3 && u > w[a]) {
        u -= w[a];
        a++;
      }
      if (rbe) {
        for (auto& x : R) x += 1;
        R[s * 4 + a] = 0;
      }
      T = std::max(0.05, T * 0.9);
      ++steps;
      int nr = r + dr[a], nc = c + dc[a];
      double target;
      bool goal = false;
      if (!open(nr, nc)) {
        target = -2 + 0.999 * *std::max_element(&Q[s * 4], &Q[s * 4] + 4);
        nr = r;
        nc = c;
      } else if (m.index(nr, nc) == m.goal) {
        target = 10;
        goal = true;
      } else {
        const auto s2 = static_cast<std::size_t>(m.index(nr, nc));
        target = 0.999 * *std::max_element(&Q[s2 * 4], &Q[s2 * 4] + 4);
      }
      Q[s * 4 + a] = target;
      r = nr;
      c = nc;
      if (goal) break;
    }
    if (rbe)
      for (auto& x : R) x *= 0.8;
  }
  return steps;
}

}  // namespace twofacets::naive
