// The maze generator (spec/algorithms.md G1-G3): every triple satisfies the paper's constraints
// (checkS1, checkS2) and the generator's own rules, the stream fixes the triple, and the
// reconstruction in spec/mazes is a triple of the kind the generator draws.
#include <gtest/gtest.h>

#include <set>

#include "maze/constraints.hpp"
#include "maze/generate.hpp"
#include "maze/optimal.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

Maze specMaze(const std::string& name) { return loadMaze(test::specPath("mazes/" + name + ".maze")); }

// The parameters of spec/mazes/generator.toml are read by the study layer; these tests use
// their own values, which cover sparse and dense layouts.
GeneratorParams params(double block, double reopen) { return {block, reopen, 100000}; }

TEST(Generate, EveryTripleSatisfiesTheConstraintsAndTheRules) {
  const Maze frame = specMaze("M1");
  for (const auto& p : {params(0.3, 0.1), params(0.15, 0.0), params(0.45, 0.5)})
    for (std::uint64_t k = 0; k < 300; ++k) {
      Rng rng = tripleStream(7, k);
      const MazeTriple t = generateTriple(frame, p, rng);
      EXPECT_TRUE(checkS1(t.m1, t.m2).empty()) << "triple " << k << "\n" << showMaze(t.m1) << showMaze(t.m2);
      EXPECT_TRUE(checkS2(t.m1, t.m3).empty()) << "triple " << k << "\n" << showMaze(t.m1) << showMaze(t.m3);
      EXPECT_TRUE(generatorRuleViolations(frame, t).empty()) << "triple " << k;
      EXPECT_EQ(t.m1.rows, frame.rows);
      EXPECT_EQ(t.m1.start, frame.start);
      EXPECT_EQ(t.m3.goal, frame.goal);
      EXPECT_EQ(parseMaze(showMaze(t.m2), "round trip"), t.m2);  // writable in the maze format
    }
}

TEST(Generate, TheSameStreamGivesTheSameTriple) {
  const Maze frame = specMaze("M1");
  for (std::uint64_t k = 0; k < 20; ++k) {
    Rng a = tripleStream(3, k), b = tripleStream(3, k);
    const MazeTriple x = generateTriple(frame, params(0.3, 0.1), a);
    const MazeTriple y = generateTriple(frame, params(0.3, 0.1), b);
    EXPECT_EQ(x.m1, y.m1);
    EXPECT_EQ(x.m2, y.m2);
    EXPECT_EQ(x.m3, y.m3);
  }
}

TEST(Generate, DifferentSeedsAndIndicesGiveDifferentTriples) {
  const Maze frame = specMaze("M1");
  std::set<std::string> seen;
  for (std::uint64_t seed : {1u, 2u})
    for (std::uint64_t k = 0; k < 50; ++k) {
      Rng rng = tripleStream(seed, k);
      const MazeTriple t = generateTriple(frame, params(0.3, 0.1), rng);
      seen.insert(showMaze(t.m1) + showMaze(t.m2) + showMaze(t.m3));
    }
  // 100 draws from a space of billions of layouts: a repeat would mean streams are shared.
  EXPECT_EQ(seen.size(), 100u);
}

TEST(Generate, ThePapersReconstructionIsOfTheGeneratorsKind) {
  const Maze frame = specMaze("M1");
  const MazeTriple paper{specMaze("M1"), specMaze("M2"), specMaze("M3"), 1};
  EXPECT_TRUE(generatorRuleViolations(frame, paper).empty());
  // G2 can draw M2 from M1: (3,0) reopened, then (3,1), the one cell on every surviving path.
  const auto cells = survivingShortestPathCells(paper.m1, paper.m1);
  EXPECT_EQ(cells.size(), 26u);  // M1's 27 shortest-path cells without the start
  const int gap = paper.m1.index(3, 1);
  EXPECT_TRUE(std::find(cells.begin(), cells.end(), gap) != cells.end());
  EXPECT_TRUE(survivingShortestPathCells(paper.m1, paper.m2).empty());
}

TEST(Generate, TheRuleCheckRejectsTriplesTheGeneratorCannotDraw) {
  const Maze frame = specMaze("M1");
  // M3 in M2's place: a shortest path of M1 survives (S1 broken).
  const MazeTriple swapped{specMaze("M1"), specMaze("M3"), specMaze("M3"), 1};
  EXPECT_FALSE(generatorRuleViolations(frame, swapped).empty());
  // M2 in M3's place: two cells change (S2 broken).
  const MazeTriple wrongShortcut{specMaze("M1"), specMaze("M2"), specMaze("M2"), 1};
  EXPECT_FALSE(generatorRuleViolations(frame, wrongShortcut).empty());
  // M2 with an extra block off every shortest path of M1 (G2 adds blocks only on them).
  MazeTriple extra{specMaze("M1"), specMaze("M2"), specMaze("M3"), 1};
  extra.m2.cells[static_cast<std::size_t>(extra.m2.index(6, 0))] = Cell::Block;
  ASSERT_TRUE(checkS1(extra.m1, extra.m2).empty());
  EXPECT_FALSE(generatorRuleViolations(frame, extra).empty());
}

TEST(Generate, ImpossibleParametersFailLoudly) {
  const Maze frame = specMaze("M1");
  Rng rng = tripleStream(1, 0);
  // Every cell blocked: M1 is never solvable.
  const std::string msg = test::inputErrorOf([&] { generateTriple(frame, {1.0, 0.0, 50}, rng); });
  EXPECT_NE(msg.find("50 attempts"), std::string::npos) << msg;
  // No block at all: M1's path is already the shortest possible, G3 has no shortcut.
  EXPECT_FALSE(test::inputErrorOf([&] { generateTriple(frame, {0.0, 0.0, 50}, rng); }).empty());
}

}  // namespace
}  // namespace twofacets
