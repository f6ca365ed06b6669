#pragma once
// Generators shared by the property files, built from small named pieces. Every generator
// shrinks toward the simplest case (the low end of a range, open cells, short sequences).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <ostream>
#include <tuple>
#include <vector>

#include <rapidcheck.h>

#include "maze/maze.hpp"
#include "maze/optimal.hpp"

namespace twofacets {
// How RapidCheck prints a generated maze in a counterexample (found by argument lookup).
inline void showValue(const Maze& m, std::ostream& os) { os << "\n" << showMaze(m); }
}  // namespace twofacets

namespace twofacets::prop {

// An integer uniform in [lo, hi) whatever the test's size (rc::gen::inRange alone covers only
// a share of the range proportional to the size); shrinks toward lo.
template <class T>
rc::Gen<T> genUniform(T lo, T hi) {
  return rc::gen::resize(100, rc::gen::inRange<T>(lo, hi));
}

// A double in [lo, hi] on a grid of 2^20 + 1 points, both ends included.
inline rc::Gen<double> genReal(double lo, double hi) {
  constexpr std::int64_t kSteps = std::int64_t{1} << 20;
  return rc::gen::map(genUniform<std::int64_t>(0, kSteps + 1), [lo, hi](std::int64_t i) {
    return i == kSteps ? hi : lo + (hi - lo) * (static_cast<double>(i) / static_cast<double>(kSteps));
  });
}

// A double in [lo, hi], 0 < lo < hi, uniform in log scale.
inline rc::Gen<double> genLogUniform(double lo, double hi) {
  return rc::gen::map(genReal(std::log(lo), std::log(hi)), [lo, hi](double x) {
    return std::min(hi, std::max(lo, std::exp(x)));
  });
}

// A dyadic value j / 1024 with |j| < 2^20: sums of two such values are exact in double.
inline rc::Gen<double> genDyadic() {
  return rc::gen::map(genUniform<std::int64_t>(-(1 << 20) + 1, 1 << 20),
                      [](std::int64_t j) { return static_cast<double>(j) / 1024.0; });
}

// A solvable maze of at most maxSide x maxSide cells (at least two; shrinks to small). Blocks
// are scattered at random; if that leaves the goal unreachable, a corridor is carved from the
// start through a random waypoint to the goal (each leg monotone, so routes may be longer
// than the Manhattan distance).
inline rc::Gen<Maze> genSolvableMaze(int maxSide) {
  // Sides mostly in the upper half of the range, so that most mazes have room for detours.
  const auto side = rc::gen::weightedOneOf<int>(
      {{3, genUniform(std::max(1, maxSide / 2), maxSide + 1)}, {1, genUniform(1, maxSide + 1)}});
  const auto dims = rc::gen::suchThat(rc::gen::pair(side, side),
      [](const std::pair<int, int>& rc) { return rc.first * rc.second >= 2; });
  return rc::gen::mapcat(dims, [](const std::pair<int, int>& rowsCols) {
    const int rows = rowsCols.first, cols = rowsCols.second, n = rows * cols;
    const auto count = static_cast<std::size_t>(n);
    using Parts = std::tuple<std::vector<int>, int, int, int, int, std::vector<bool>>;
    return rc::gen::map(
        rc::gen::tuple(rc::gen::container<std::vector<int>>(count, genUniform(0, 100)), genUniform(0, 70),
                       genUniform(0, n), genUniform(1, n), genUniform(0, n),
                       rc::gen::container<std::vector<bool>>(static_cast<std::size_t>(2 * (rows + cols)),
                                                             rc::gen::arbitrary<bool>())),
        [rows, cols, n](const Parts& t) {
          const auto& [noise, density, start, goalOffset, waypoint, turns] = t;
          Maze m;
          m.rows = rows;
          m.cols = cols;
          for (int s = 0; s < n; ++s)
            m.cells.push_back(noise[static_cast<std::size_t>(s)] < density ? Cell::Block : Cell::Free);
          m.start = start;
          m.goal = (start + goalOffset) % n;
          m.cells[static_cast<std::size_t>(m.start)] = Cell::Free;
          m.cells[static_cast<std::size_t>(m.goal)] = Cell::Free;
          if (isSolvable(m)) return m;
          std::size_t i = 0;
          auto carve = [&](int from, int to) {
            int r = m.row(from), c = m.col(from);
            const int tr = m.row(to), tc = m.col(to);
            while (r != tr || c != tc) {
              const bool vertical = c == tc || (r != tr && turns[i++]);
              if (vertical) r += tr > r ? 1 : -1;
              else c += tc > c ? 1 : -1;
              m.cells[static_cast<std::size_t>(m.index(r, c))] = Cell::Free;
            }
          };
          m.cells[static_cast<std::size_t>(waypoint)] = Cell::Free;
          carve(m.start, waypoint);
          carve(waypoint, m.goal);
          return m;
        });
  });
}

// The cells of m that are blocks, in index order.
inline std::vector<int> blocksOf(const Maze& m) {
  std::vector<int> out;
  for (int s = 0; s < m.size(); ++s)
    if (!m.isFree(s)) out.push_back(s);
  return out;
}

}  // namespace twofacets::prop
