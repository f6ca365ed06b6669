// M5-M6 (src/maze/constraints.hpp): the constraints section 2.3 puts on (M1, M2) and (M1, M3),
// on the spec mazes and on hand-made pairs that break them.
#include "maze/constraints.hpp"

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include "maze/optimal.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

using ::testing::HasSubstr;

Maze spec(const char* name) { return loadMaze(test::specPath(std::string("mazes/") + name + ".maze")); }

Maze withCell(Maze m, int r, int c, Cell cell) {
  m.cells[static_cast<std::size_t>(m.index(r, c))] = cell;
  return m;
}

TEST(Constraints, M5_M6_SpecMazesShortestPaths) {
  EXPECT_EQ(shortestPathLength(spec("M1")), 13);
  EXPECT_EQ(shortestPathLength(spec("M2")), 15);
  EXPECT_EQ(shortestPathLength(spec("M3")), 9);
}

TEST(Constraints, M5_SpecPairM1M2Satisfies) {
  EXPECT_THAT(checkS1(spec("M1"), spec("M2")), ::testing::IsEmpty());
  EXPECT_FALSE(someShortestPathSurvives(spec("M1"), spec("M2")));
}

TEST(Constraints, M6_SpecPairM1M3Satisfies) {
  EXPECT_THAT(checkS2(spec("M1"), spec("M3")), ::testing::IsEmpty());
}

TEST(Constraints, M5_UnchangedMazeKeepsItsShortestPath) {
  const Maze m1 = spec("M1");
  EXPECT_TRUE(someShortestPathSurvives(m1, m1));
  const auto v = checkS1(m1, m1);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0], HasSubstr("still open"));
}

TEST(Constraints, M5_BlockOffThePathLeavesAShortestPath) {
  // A block added in the bottom-right corner touches no shortest path of M1.
  const Maze m1 = spec("M1");
  const Maze after = withCell(m1, 6, 6, Cell::Block);
  EXPECT_TRUE(someShortestPathSurvives(m1, after));
  const auto v = checkS1(m1, after);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0], HasSubstr("still open"));
}

TEST(Constraints, M5_BlockingOneOfTwoPathsIsNotEnough) {
  // Two shortest paths around the middle block; blocking the top one leaves the left one.
  const Maze ring = parseMaze("S..\n.#.\n..G\n", "ring");
  const Maze top = withCell(ring, 0, 1, Cell::Block);
  EXPECT_TRUE(someShortestPathSurvives(ring, top));
  EXPECT_EQ(checkS1(ring, top).size(), 1u);
  // Blocking both leaves no path at all: the changed maze is unsolvable as well.
  const Maze both = withCell(top, 1, 0, Cell::Block);
  EXPECT_FALSE(someShortestPathSurvives(ring, both));
  const auto v = checkS1(ring, both);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0], HasSubstr("not solvable"));
}

TEST(Constraints, M5_AnyNewRouteIsFineOnceEveryOldPathIsBlocked) {
  // Blocking the gap of M1 at (3,1) and opening (3,0) is M2 itself; opening (3,6) instead
  // gives another legal S1 pair: every M1 shortest path used the closed gap, and S1 says
  // nothing about the length of the new route (9 steps here).
  const Maze m1 = spec("M1");
  const Maze after = withCell(withCell(m1, 3, 1, Cell::Block), 3, 6, Cell::Free);
  EXPECT_THAT(checkS1(m1, after), ::testing::IsEmpty());
}

TEST(Constraints, M5_M6_FramesMustMatch) {
  const Maze m1 = spec("M1");
  Maze moved = m1;
  moved.start = m1.index(6, 2);
  EXPECT_THAT(checkS1(m1, moved), ::testing::Contains(HasSubstr("start")));
  EXPECT_THAT(checkS2(m1, moved), ::testing::Contains(HasSubstr("start")));
  Maze goal = m1;
  goal.goal = m1.index(0, 5);
  EXPECT_THAT(checkS1(m1, goal), ::testing::Contains(HasSubstr("goal")));
  const Maze small = parseMaze("S.G\n", "small");
  EXPECT_THAT(checkS1(m1, small), ::testing::Contains(HasSubstr("size")));
  EXPECT_THAT(checkS2(m1, small), ::testing::Contains(HasSubstr("size")));
}

TEST(Constraints, M6_TwoCellsChanged) {
  // Two blocks removed from M1's wall (3,5) and (3,4): shorter, but two cells differ.
  const Maze m1 = spec("M1");
  const Maze after = withCell(spec("M3"), 3, 4, Cell::Free);
  const auto v = checkS2(m1, after);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0], HasSubstr("2 cells differ"));
}

TEST(Constraints, M6_M2IsNotAnS2Change) {
  // M1 -> M2 changes two cells and lengthens the path: both constraints fail.
  const auto v = checkS2(spec("M1"), spec("M2"));
  EXPECT_EQ(v.size(), 2u);
}

TEST(Constraints, M6_RemovedBlockThatDoesNotShorten) {
  // Opening (3,0) in M1: one block removed, but the route through it is 15 steps, not < 13.
  const Maze m1 = spec("M1");
  const Maze after = withCell(m1, 3, 0, Cell::Free);
  EXPECT_EQ(shortestPathLength(after), 13);
  const auto v = checkS2(m1, after);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0], HasSubstr("no strictly shorter path (13 before, 13 after)"));
}

TEST(Constraints, M6_AddedBlockIsNotARemoval) {
  const Maze m1 = spec("M1");
  const Maze after = withCell(m1, 6, 6, Cell::Block);
  const auto v = checkS2(m1, after);
  EXPECT_EQ(v.size(), 2u);  // the wrong kind of change, and not shorter
  EXPECT_THAT(v, ::testing::Contains(HasSubstr("1 cells differ")));
}

TEST(Constraints, M6_NothingChanged) {
  const auto v = checkS2(spec("M1"), spec("M1"));
  EXPECT_EQ(v.size(), 2u);
  EXPECT_THAT(v, ::testing::Contains(HasSubstr("0 cells differ")));
}

}  // namespace
}  // namespace twofacets
