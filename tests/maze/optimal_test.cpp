// M2-M4 (src/maze/optimal.hpp): distances, V* and the optimal-path cells, on small mazes
// drawn by hand.
#include "maze/optimal.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "test_util.hpp"

namespace twofacets {
namespace {

// 3x3, one block in the middle: two shortest paths of 4 steps,
// 0-1-2-5-8 (along the top) and 0-3-6-7-8 (down the left).
//   S . .      0 1 2
//   . # .      3 4 5
//   . . G      6 7 8
const char* kRing = "S..\n.#.\n..G\n";

// One corridor: a unique shortest path of 3 steps.
const char* kCorridor = "S..G\n";

const Rewards kPaper{0.0, -2.0, 10.0};  // move, bump, goal (spec/scenarios/base.toml)
constexpr double kGamma = 0.999;

std::map<int, double> weights(const std::vector<PathCell>& cells) {
  std::map<int, double> w;
  for (const auto& c : cells) {
    EXPECT_EQ(w.count(c.state), 0u) << "cell " << c.state << " listed twice";
    w[c.state] = c.weight;
  }
  return w;
}

TEST(Optimal, M2_DistancesByHand) {
  const Maze m = parseMaze(kRing, "ring");
  const std::vector<int> toGoal = distancesFrom(m, m.goal);
  const std::vector<int> expected{4, 3, 2, 3, kUnreachable, 1, 2, 1, 0};
  EXPECT_EQ(toGoal, expected);
  EXPECT_EQ(shortestPathLength(m), 4);
  EXPECT_TRUE(isSolvable(m));
  // From a block, nothing is reachable.
  const std::vector<int> fromBlock = distancesFrom(m, 4);
  for (int d : fromBlock) EXPECT_EQ(d, kUnreachable);
}

TEST(Optimal, M2_ShortestPathsOfTheSpecMazes) {
  EXPECT_EQ(shortestPathLength(loadMaze(test::specPath("mazes/M1.maze"))), 13);
  EXPECT_EQ(shortestPathLength(loadMaze(test::specPath("mazes/M2.maze"))), 15);
  EXPECT_EQ(shortestPathLength(loadMaze(test::specPath("mazes/M3.maze"))), 9);
}

TEST(Optimal, M2_UnsolvableHasNoLength) {
  Maze m = parseMaze(kCorridor, "c");
  m.cells[1] = Cell::Block;  // cut the corridor by hand (parseMaze would refuse it)
  EXPECT_EQ(shortestPathLength(m), kUnreachable);
  EXPECT_FALSE(isSolvable(m));
  EXPECT_TRUE(optimalPathCells(m, PathReading::Mean).empty());
}

TEST(Optimal, M3_ValueAtDistanceByHand) {
  // One step from the goal: the goal reward. Two steps: 0 + 0.999 * 10 = 9.99 exactly.
  EXPECT_EQ(optimalValueAtDistance(1, kPaper, kGamma), 10.0);
  EXPECT_EQ(optimalValueAtDistance(2, kPaper, kGamma), 9.99);
  EXPECT_DOUBLE_EQ(optimalValueAtDistance(3, kPaper, kGamma), 9.98001);
  EXPECT_DOUBLE_EQ(optimalValueAtDistance(4, kPaper, kGamma), 9.97002999);
  // With a move cost: -1 + 0.999 * (-1 + 0.999 * 10) = -1 + 0.999 * 8.99.
  const Rewards costly{-1.0, -2.0, 10.0};
  EXPECT_DOUBLE_EQ(optimalValueAtDistance(2, costly, kGamma), 8.99);
  EXPECT_DOUBLE_EQ(optimalValueAtDistance(3, costly, kGamma), -1.0 + 0.999 * 8.99);
}

TEST(Optimal, M3_ValuesOfAHandDrawnMaze) {
  const Maze m = parseMaze(kRing, "ring");
  const std::vector<double> v = optimalValues(m, kPaper, kGamma);
  ASSERT_EQ(v.size(), 9u);
  EXPECT_DOUBLE_EQ(v[0], 9.97002999);  // distance 4
  EXPECT_DOUBLE_EQ(v[1], 9.98001);     // distance 3
  EXPECT_DOUBLE_EQ(v[3], 9.98001);
  EXPECT_EQ(v[2], 9.99);               // distance 2
  EXPECT_EQ(v[6], 9.99);
  EXPECT_EQ(v[5], 10.0);               // next to the goal
  EXPECT_EQ(v[7], 10.0);
  EXPECT_EQ(v[8], 0.0);                // the goal is terminal
  EXPECT_EQ(v[4], 0.0);                // a block
}

TEST(Optimal, M3_CellsThatCannotReachTheGoal) {
  // The bottom row is a pocket cut off from the goal: its cells can wander at r_move forever.
  //   S . G
  //   # # #
  //   . . #
  const Maze m = parseMaze("S.G\n###\n..#\n", "pocket");
  const std::vector<double> v = optimalValues(m, kPaper, kGamma);
  EXPECT_EQ(v[6], 0.0);  // max(0, -2) / 0.001
  EXPECT_EQ(v[7], 0.0);
  const Rewards costly{-1.0, -2.0, 10.0};
  const std::vector<double> w = optimalValues(m, costly, kGamma);
  EXPECT_DOUBLE_EQ(w[6], -1.0 / (1.0 - kGamma));  // about -1000
  EXPECT_DOUBLE_EQ(w[7], -1.0 / (1.0 - kGamma));
  EXPECT_EQ(w[1], 10.0);
  EXPECT_EQ(w[0], -1.0 + kGamma * 10.0);
}

TEST(Optimal, M4_MeanWeightsSplitBetweenTwoPaths) {
  const Maze m = parseMaze(kRing, "ring");
  const auto w = weights(optimalPathCells(m, PathReading::Mean));
  // Start included, goal excluded, the block and nothing else left out.
  const std::map<int, double> expected{{0, 1.0}, {1, 0.5}, {3, 0.5}, {2, 0.5},
                                       {6, 0.5}, {5, 0.5}, {7, 0.5}};
  EXPECT_EQ(w, expected);
  double sum = 0;
  for (const auto& [s, x] : w) sum += x;
  EXPECT_EQ(sum, 4.0);  // the path length
}

TEST(Optimal, M4_MeanWeightsAreOneOnAUniquePath) {
  const Maze m = parseMaze(kCorridor, "c");
  const auto cells = optimalPathCells(m, PathReading::Mean);
  ASSERT_EQ(cells.size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(cells[static_cast<std::size_t>(s)].state, s);  // in path order
    EXPECT_EQ(cells[static_cast<std::size_t>(s)].weight, 1.0);
  }
}

TEST(Optimal, M4_MeanWeightsUnevenSplit) {
  // 2x3 open grid, S top-left, G bottom-right: 3 shortest paths of 3 steps.
  //   S . .     0 1 2
  //   . . G     3 4 5
  // paths: 0-1-2-5, 0-1-4-5, 0-3-4-5. Shares: 1: 2/3, 3: 1/3, 2: 1/3, 4: 2/3.
  const Maze m = parseMaze("S..\n..G\n", "grid");
  const auto w = weights(optimalPathCells(m, PathReading::Mean));
  ASSERT_EQ(w.size(), 5u);
  EXPECT_EQ(w.at(0), 1.0);
  EXPECT_DOUBLE_EQ(w.at(1), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(w.at(3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(w.at(2), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(w.at(4), 2.0 / 3.0);
}

TEST(Optimal, M4_MeanWeightsSumToThePathLengthOnSpecMazes) {
  for (const char* name : {"M1", "M2", "M3"}) {
    SCOPED_TRACE(name);
    const Maze m = loadMaze(test::specPath(std::string("mazes/") + name + ".maze"));
    double sum = 0;
    for (const auto& c : optimalPathCells(m, PathReading::Mean)) {
      EXPECT_GT(c.weight, 0.0);
      EXPECT_LE(c.weight, 1.0);
      EXPECT_NE(c.state, m.goal);
      sum += c.weight;
    }
    EXPECT_NEAR(sum, shortestPathLength(m), 1e-12);
  }
}

TEST(Optimal, M4_UnionIsEveryCellOnSomePath) {
  const Maze m = parseMaze(kRing, "ring");
  const auto w = weights(optimalPathCells(m, PathReading::Union));
  const std::map<int, double> expected{{0, 1.0}, {1, 1.0}, {2, 1.0}, {3, 1.0},
                                       {5, 1.0}, {6, 1.0}, {7, 1.0}};
  EXPECT_EQ(w, expected);
}

TEST(Optimal, M4_CanonicalPrefersNorthSouthWestEast) {
  // From 0: north leaves the grid, south (3) is closer: 0, 3, 6 (south), then 6 east to 7.
  const Maze m = parseMaze(kRing, "ring");
  const auto cells = optimalPathCells(m, PathReading::Canonical);
  ASSERT_EQ(cells.size(), 4u);
  const int expected[] = {0, 3, 6, 7};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(cells[i].state, expected[i]);
    EXPECT_EQ(cells[i].weight, 1.0);
  }
  // Start at the bottom: north first. 0 1 2 / 3 4 5 with G at 0, S at 5.
  const Maze up = parseMaze("G..\n..S\n", "up");
  const auto u = optimalPathCells(up, PathReading::Canonical);
  ASSERT_EQ(u.size(), 3u);
  EXPECT_EQ(u[0].state, 5);
  EXPECT_EQ(u[1].state, 2);  // north before west
  EXPECT_EQ(u[2].state, 1);
}

TEST(Optimal, M4_ReadingsAgreeOnAUniquePath) {
  const Maze m = parseMaze(kCorridor, "c");
  const auto mean = optimalPathCells(m, PathReading::Mean);
  const auto uni = optimalPathCells(m, PathReading::Union);
  const auto can = optimalPathCells(m, PathReading::Canonical);
  ASSERT_EQ(mean.size(), uni.size());
  ASSERT_EQ(mean.size(), can.size());
  EXPECT_EQ(weights(mean), weights(uni));
  EXPECT_EQ(weights(mean), weights(can));
}

TEST(Optimal, A12_PathReadingNames) {
  for (auto p : {PathReading::Mean, PathReading::Union, PathReading::Canonical})
    EXPECT_EQ(parsePathReading(toString(p)), p);
  EXPECT_EQ(toString(PathReading::Mean), "mean");
  EXPECT_THROW((void)parsePathReading("shortest"), std::invalid_argument);
}

}  // namespace
}  // namespace twofacets
