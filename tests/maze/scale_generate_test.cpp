// The N x N generator of the scale study (spec/algorithms.md G4-G6): the frame, the stream per
// (seed, side, triple), the constraints on every side, and the refusals.
#include <gtest/gtest.h>

#include "maze/constraints.hpp"
#include "maze/generate.hpp"
#include "maze/optimal.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

GeneratorParams defaults() { return {0.3, 0.1, 100000}; }  // spec/mazes/generator.toml's

TEST(SquareFrame, SideSevenIsTheReconstructionsFrame) {
  const Maze m1 = loadMaze(test::specPath("mazes/M1.maze"));
  const Maze f = squareFrame(7, "test");
  EXPECT_EQ(f.rows, m1.rows);
  EXPECT_EQ(f.cols, m1.cols);
  EXPECT_EQ(f.start, m1.start);
  EXPECT_EQ(f.goal, m1.goal);
}

TEST(SquareFrame, StartMidBottomGoalTopRight) {
  for (const int n : {15, 31, 63}) {
    const Maze f = squareFrame(n, "test");
    EXPECT_EQ(f.row(f.start), n - 1);
    EXPECT_EQ(f.col(f.start), n / 2);
    EXPECT_EQ(f.row(f.goal), 0);
    EXPECT_EQ(f.col(f.goal), n - 1);
    EXPECT_EQ(f.size(), n * n);
  }
}

TEST(SquareFrame, BadSidesAreOneLineErrors) {
  for (const std::int64_t n : {-1LL, 0LL, 5LL, 8LL, 64LL, 65LL, 1LL << 40}) {
    const std::string e = test::inputErrorOf([&] { (void)squareFrame(n, "--size"); });
    EXPECT_TRUE(test::startsWith(e, "--size: maze side " + std::to_string(n) + " must be odd")) << e;
    EXPECT_TRUE(test::oneLine(e));
  }
}

TEST(SizedTriples, SideSevenUsesTheRobustnessStreams) {
  for (std::uint64_t k = 0; k < 5; ++k) {
    Rng a = sizedTripleStream(3, 7, k), b = tripleStream(3, k);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(a(), b());
  }
  Rng c = sizedTripleStream(3, 15, 0), d = sizedTripleStream(3, 31, 0), e = tripleStream(3, 0);
  const auto x = c(), y = d(), z = e();
  EXPECT_NE(x, y);
  EXPECT_NE(x, z);
}

TEST(SizedTriples, EverySideSatisfiesTheConstraints) {
  for (const int n : {7, 15, 31, 63})
    for (std::uint64_t k = 0; k < (n == 63 ? 3u : 10u); ++k) {
      const MazeTriple t = generateSizedTriple(n, defaults(), 1, k);
      EXPECT_EQ(t.m1.rows, n);
      EXPECT_TRUE(checkS1(t.m1, t.m2).empty()) << n << " triple " << k;
      EXPECT_TRUE(checkS2(t.m1, t.m3).empty()) << n << " triple " << k;
      EXPECT_TRUE(generatorRuleViolations(squareFrame(n, "test"), t).empty()) << n << " triple " << k;
      EXPECT_EQ(generateSizedTriple(n, defaults(), 1, k).m2, t.m2);  // a function of (seed, side, k)
    }
}

TEST(SizedTriples, ABrokenTripleIsRefused) {
  const Maze frame = squareFrame(15, "test");
  MazeTriple t = generateSizedTriple(15, defaults(), 1, 0);
  requireGeneratorRules(frame, t, "ok");  // no throw
  MazeTriple s2 = t;
  s2.m3 = t.m1;  // nothing removed: M6 fails
  EXPECT_NE(test::inputErrorOf([&] { requireGeneratorRules(frame, s2, "triple 0"); }).find("G3"), std::string::npos);
  MazeTriple s1 = t;
  s1.m2 = t.m1;  // nothing blocked: M5 fails (and G2's rule on added blocks holds)
  const std::string e = test::inputErrorOf([&] { requireGeneratorRules(frame, s1, "triple 0"); });
  EXPECT_TRUE(test::startsWith(e, "triple 0: G2")) << e;
  EXPECT_TRUE(test::oneLine(e));
}

}  // namespace
}  // namespace twofacets
