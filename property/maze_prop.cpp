// M1-M6 (maze/maze.hpp, maze/optimal.hpp, maze/constraints.hpp): the file format, the exact
// optimal values, and the scenario constraints.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "config/spec.hpp"
#include "generators.hpp"
#include "maze/constraints.hpp"
#include "maze/maze.hpp"
#include "maze/optimal.hpp"

namespace twofacets {
namespace {

using prop::blocksOf;
using prop::genSolvableMaze;

const std::string kMazes = std::string(TWOFACETS_SPEC_DIR) + "/mazes/";

// The grid's own moves, written here rather than taken from env/: N, S, W, E.
constexpr std::array<int, 4> kDr{-1, 1, 0, 0}, kDc{0, 0, -1, 1};

// The cells from which the goal can be reached (a flood fill of free cells from the goal).
std::vector<bool> reachesGoal(const Maze& m) {
  std::vector<bool> seen(static_cast<std::size_t>(m.size()), false);
  std::deque<int> todo{m.goal};
  seen[static_cast<std::size_t>(m.goal)] = true;
  while (!todo.empty()) {
    const int s = todo.front();
    todo.pop_front();
    for (std::size_t a = 0; a < 4; ++a) {
      const int r = m.row(s) + kDr[a], c = m.col(s) + kDc[a];
      if (!m.inside(r, c) || !m.isFree(m.index(r, c)) || seen[static_cast<std::size_t>(m.index(r, c))]) continue;
      seen[static_cast<std::size_t>(m.index(r, c))] = true;
      todo.push_back(m.index(r, c));
    }
  }
  return seen;
}

// Value iteration with Eigen: V <- max_a (r_a + gamma P_a V) over the cells that reach the goal,
// where P_a is the deterministic successor of action a (itself for a bump, none when the move
// enters the goal, which is terminal with reward r_goal). Starting from V = 0 (below V*, since
// every such cell can collect the positive goal reward), iterated until V no longer changes.
Eigen::VectorXd valueIteration(const Maze& m, const Rewards& rw, double gamma) {
  const auto n = static_cast<Eigen::Index>(m.size());
  const auto reach = reachesGoal(m);
  std::array<Eigen::SparseMatrix<double, Eigen::RowMajor>, 4> p;
  std::array<Eigen::VectorXd, 4> r;
  for (std::size_t a = 0; a < 4; ++a) {
    std::vector<Eigen::Triplet<double>> links;
    r[a] = Eigen::VectorXd::Zero(n);
    for (int s = 0; s < m.size(); ++s) {
      if (s == m.goal || !reach[static_cast<std::size_t>(s)]) continue;
      const int row = m.row(s) + kDr[a], col = m.col(s) + kDc[a];
      if (!m.inside(row, col) || !m.isFree(m.index(row, col))) {
        r[a][s] = rw.bump;
        links.emplace_back(s, s, 1.0);
      } else if (m.index(row, col) == m.goal) {
        r[a][s] = rw.goal;
      } else {
        r[a][s] = rw.move;
        links.emplace_back(s, m.index(row, col), 1.0);
      }
    }
    p[a].resize(n, n);
    p[a].setFromTriplets(links.begin(), links.end());
  }
  Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
  for (int iteration = 0; iteration < 100000; ++iteration) {
    Eigen::VectorXd next = r[0] + gamma * (p[0] * v);
    for (std::size_t a = 1; a < 4; ++a) next = next.cwiseMax(r[a] + gamma * (p[a] * v));
    if (next == v) break;
    v = next;
  }
  return v;
}

// The pair's cells free in both mazes: a path open in both is a path of this maze.
Maze intersection(const Maze& a, const Maze& b) {
  Maze m = a;
  for (int s = 0; s < m.size(); ++s)
    if (!b.isFree(s)) m.cells[static_cast<std::size_t>(s)] = Cell::Block;
  return m;
}

// m with some cells flipped (start and goal stay free).
Maze withFlips(const Maze& m, const std::vector<int>& cells) {
  Maze out = m;
  for (int s : cells) {
    if (s == m.start || s == m.goal) continue;
    auto& cell = out.cells[static_cast<std::size_t>(s)];
    cell = cell == Cell::Free ? Cell::Block : Cell::Free;
  }
  return out;
}

// Up to maxCount cell indices of a maze of `size` cells.
rc::Gen<std::vector<int>> genCells(int size, std::size_t maxCount) {
  return rc::gen::mapcat(rc::gen::inRange<std::size_t>(0, maxCount + 1), [size](std::size_t count) {
    return rc::gen::container<std::vector<int>>(count, rc::gen::inRange(0, size));
  });
}

}  // namespace

RC_GTEST_PROP(Maze, ShowThenParseIsTheIdentity, ()) {
  const Maze m = *genSolvableMaze(12);
  RC_ASSERT(parseMaze(showMaze(m), "generated") == m);
}

RC_GTEST_PROP(Maze, TheExactOptimalValuesEqualValueIterationWithEigen, ()) {
  const Maze m = *genSolvableMaze(9);
  const RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, "S1", "q_tmin0.05", {});
  const Rewards& rw = c.scenario.rewards;
  const double gamma = c.agent.gamma;
  const auto vstar = optimalValues(m, rw, gamma);
  const Eigen::VectorXd vi = valueIteration(m, rw, gamma);
  const auto reach = reachesGoal(m);
  int compared = 0;
  for (int s = 0; s < m.size(); ++s) {
    if (s == m.goal || !reach[static_cast<std::size_t>(s)]) continue;
    ++compared;
    RC_ASSERT(std::fabs(vstar[static_cast<std::size_t>(s)] - vi[s]) <= 1e-12);
  }
  RC_ASSERT(compared >= 1);  // the start reaches the goal
}

TEST(MazeConstraints, TheSpecMazesSatisfyS1AndS2) {
  const Maze m1 = loadMaze(kMazes + "M1.maze"), m2 = loadMaze(kMazes + "M2.maze"), m3 = loadMaze(kMazes + "M3.maze");
  EXPECT_TRUE(checkS1(m1, m2).empty());
  EXPECT_TRUE(checkS2(m1, m3).empty());
}

TEST(MazeConstraints, CheckS1RejectsM2EqualToM1BecauseAShortestPathSurvives) {
  const Maze m1 = loadMaze(kMazes + "M1.maze");
  EXPECT_TRUE(someShortestPathSurvives(m1, m1));
  EXPECT_FALSE(checkS1(m1, m1).empty());
}

RC_GTEST_PROP(MazeConstraints, CheckS2RejectsM3MadeByRemovingTwoBlocksOfM1, ()) {
  const Maze m1 = loadMaze(kMazes + "M1.maze");
  const auto blocks = blocksOf(m1);
  const auto i = *rc::gen::inRange<std::size_t>(0, blocks.size());
  const auto j = *rc::gen::distinctFrom(rc::gen::inRange<std::size_t>(0, blocks.size()), i);
  RC_ASSERT(!checkS2(m1, withFlips(m1, {blocks[i], blocks[j]})).empty());
}

RC_GTEST_PROP(MazeConstraints, CheckS1RejectsAnyMazePairedWithItself, ()) {
  const Maze m = *genSolvableMaze(9);
  RC_ASSERT(!checkS1(m, m).empty());
  RC_ASSERT(!checkS2(m, m).empty());
}

RC_GTEST_PROP(MazeConstraints, AShortestPathSurvivesExactlyWhenTheMazesIntersectionIsAsShort, ()) {
  // Oracle: the cells free in both mazes form a sub-maze of `before`; some shortest path of
  // `before` avoids every block of `after` iff that sub-maze's shortest path is as short.
  const Maze before = *genSolvableMaze(9);
  const Maze after = withFlips(before, *genCells(before.size(), 6));
  const int length = shortestPathLength(before);
  const bool survives = shortestPathLength(intersection(before, after)) == length;
  RC_TAG(survives);
  RC_ASSERT(someShortestPathSurvives(before, after) == survives);
}

namespace {

// A changed maze for S1: often one with every cell of one shortest-path layer blocked (every
// shortest path cut; the result may or may not be solvable), else random flips.
Maze genS1Change(const Maze& before) {
  const int length = shortestPathLength(before);
  if (length >= 2 && *rc::gen::weightedElement<bool>({{2, true}, {1, false}})) {
    const int layer = *prop::genUniform(1, length);
    const auto fromStart = distancesFrom(before, before.start), toGoal = distancesFrom(before, before.goal);
    std::vector<int> cut;
    for (int s = 0; s < before.size(); ++s)
      if (fromStart[static_cast<std::size_t>(s)] == layer && toGoal[static_cast<std::size_t>(s)] == length - layer)
        cut.push_back(s);
    return withFlips(withFlips(before, cut), *genCells(before.size(), 2));
  }
  return withFlips(before, *genCells(before.size(), 6));
}

// A changed maze for S2: often one block whose removal shortens the path, sometimes any one
// block, else random flips.
Maze genS2Change(const Maze& before) {
  const auto blocks = blocksOf(before);
  std::vector<int> shortening;
  for (int b : blocks)
    if (shortestPathLength(withFlips(before, {b})) < shortestPathLength(before)) shortening.push_back(b);
  const int kind = *rc::gen::weightedElement<int>({{2, 0}, {1, 1}, {1, 2}});
  if (kind == 0 && !shortening.empty()) return withFlips(before, {*rc::gen::elementOf(shortening)});
  if (kind <= 1 && !blocks.empty()) return withFlips(before, {*rc::gen::elementOf(blocks)});
  return withFlips(before, *genCells(before.size(), 3));
}

}  // namespace

RC_GTEST_PROP(MazeConstraints, CheckS1AcceptsExactlyASolvableChangeThatCutsEveryShortestPath, ()) {
  const Maze before = *genSolvableMaze(9);
  const Maze after = genS1Change(before);
  const bool cuts = shortestPathLength(intersection(before, after)) != shortestPathLength(before);
  const bool accept = cuts && isSolvable(after);
  RC_TAG(accept);
  RC_ASSERT(checkS1(before, after).empty() == accept);
}

RC_GTEST_PROP(MazeConstraints, CheckS2AcceptsExactlyOneRemovedBlockThatShortensThePath, ()) {
  const Maze before = *genSolvableMaze(9);
  const Maze after = genS2Change(before);
  int differ = 0, opened = 0;
  for (int s = 0; s < before.size(); ++s) {
    differ += before.isFree(s) != after.isFree(s);
    opened += !before.isFree(s) && after.isFree(s);
  }
  const int la = shortestPathLength(after);
  const bool accept = differ == 1 && opened == 1 && la != kUnreachable && la < shortestPathLength(before);
  RC_TAG(accept);
  RC_ASSERT(checkS2(before, after).empty() == accept);
}

}  // namespace twofacets
