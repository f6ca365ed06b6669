// G4-G6 (maze/generate.hpp): every generated triple of every side of the scale study satisfies
// S1's and S2's constraints (checkS1, checkS2) and the generator's rules, and, checked here
// with a BFS and a path count of this file's own, the paper's wording: no shortest path of M1
// is open in M2, and M3 opens exactly one block through which every new shortest path goes.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "maze/constraints.hpp"
#include "maze/generate.hpp"
#include "maze/optimal.hpp"

namespace twofacets {
namespace {

constexpr std::array<int, 4> kDr{-1, 1, 0, 0}, kDc{0, 0, -1, 1};

std::vector<int> bfs(const Maze& m, int from) {
  std::vector<int> d(static_cast<std::size_t>(m.size()), -1);
  std::deque<int> q{from};
  d[static_cast<std::size_t>(from)] = 0;
  while (!q.empty()) {
    const int s = q.front();
    q.pop_front();
    for (int a = 0; a < 4; ++a) {
      const int r = m.row(s) + kDr[static_cast<std::size_t>(a)], c = m.col(s) + kDc[static_cast<std::size_t>(a)];
      if (!m.inside(r, c) || !m.isFree(m.index(r, c)) || d[static_cast<std::size_t>(m.index(r, c))] >= 0) continue;
      d[static_cast<std::size_t>(m.index(r, c))] = d[static_cast<std::size_t>(s)] + 1;
      q.push_back(m.index(r, c));
    }
  }
  return d;
}

// The number of M1's shortest paths (as a double: they can be astronomically many) whose every
// cell is free in `other`, counted layer by layer from the start.
double survivingPaths(const Maze& m1, const Maze& other) {
  const auto from = bfs(m1, m1.start), to = bfs(m1, m1.goal);
  const int length = from[static_cast<std::size_t>(m1.goal)];
  std::vector<double> count(static_cast<std::size_t>(m1.size()), 0.0);
  if (other.isFree(m1.start)) count[static_cast<std::size_t>(m1.start)] = 1;
  for (int layer = 0; layer < length; ++layer)
    for (int s = 0; s < m1.size(); ++s) {
      if (from[static_cast<std::size_t>(s)] != layer || count[static_cast<std::size_t>(s)] == 0) continue;
      for (int a = 0; a < 4; ++a) {
        const int r = m1.row(s) + kDr[static_cast<std::size_t>(a)], c = m1.col(s) + kDc[static_cast<std::size_t>(a)];
        if (!m1.inside(r, c)) continue;
        const int t = m1.index(r, c);
        if (from[static_cast<std::size_t>(t)] == layer + 1 && to[static_cast<std::size_t>(t)] == length - layer - 1 &&
            other.isFree(t))
          count[static_cast<std::size_t>(t)] += count[static_cast<std::size_t>(s)];
      }
    }
  return count[static_cast<std::size_t>(m1.goal)];
}

const int kSides[] = {7, 15, 31, 63};

RC_GTEST_PROP(ScaleGenerator, EveryTripleOfEverySideKeepsTheConstraints, ()) {
  const int side = kSides[*rc::gen::inRange<std::size_t>(0, 4)];
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000);
  const auto k = *rc::gen::inRange<std::uint64_t>(0, 1000);
  const double block = *rc::gen::element(0.2, 0.3);
  const MazeTriple t = generateSizedTriple(side, {block, 0.1, 100000}, seed, k);
  const Maze frame = squareFrame(side, "property");
  RC_ASSERT(checkS1(t.m1, t.m2).empty());
  RC_ASSERT(checkS2(t.m1, t.m3).empty());
  RC_ASSERT(generatorRuleViolations(frame, t).empty());
  for (const Maze* m : {&t.m1, &t.m2, &t.m3}) {
    RC_ASSERT(m->rows == side && m->cols == side && m->start == frame.start && m->goal == frame.goal);
    RC_ASSERT(bfs(*m, m->start)[static_cast<std::size_t>(m->goal)] > 0);  // solvable
  }
  // S1: the change blocks every shortest path of M1.
  RC_ASSERT(survivingPaths(t.m1, t.m1) >= 1.0);
  RC_ASSERT(survivingPaths(t.m1, t.m2) == 0.0);
  // S2: one block removed; the path strictly shorter, so every new shortest path uses that cell.
  int opened = -1, differ = 0;
  for (int s = 0; s < side * side; ++s)
    if (t.m1.isFree(s) != t.m3.isFree(s)) {
      ++differ;
      opened = s;
    }
  RC_ASSERT(differ == 1 && !t.m1.isFree(opened) && t.m3.isFree(opened));
  const int l1 = bfs(t.m1, t.m1.start)[static_cast<std::size_t>(t.m1.goal)];
  const auto f3 = bfs(t.m3, t.m3.start), g3 = bfs(t.m3, t.m3.goal);
  const int l3 = f3[static_cast<std::size_t>(t.m3.goal)];
  RC_ASSERT(l3 < l1);
  RC_ASSERT(f3[static_cast<std::size_t>(opened)] + g3[static_cast<std::size_t>(opened)] == l3);
  // G5: a function of (seed, side, k).
  RC_ASSERT(generateSizedTriple(side, {block, 0.1, 100000}, seed, k).m3 == t.m3);
}

}  // namespace
}  // namespace twofacets
