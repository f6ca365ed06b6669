// E1-E2 (src/env/environment.hpp): the deterministic maze environment.
#include "env/environment.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace twofacets {
namespace {

// 0 S   1 .   2 #
// 3 .   4 .   5 G
const char* kSmall = "S.#\n..G\n";
constexpr int N = 0, S = 1, W = 2, E = 3;

TEST(Environment, E1_ActionOrderIsNorthSouthWestEast) {
  EXPECT_EQ(kActions, 4);
  EXPECT_EQ(kActionName[N], 'N');
  EXPECT_EQ(kActionName[S], 'S');
  EXPECT_EQ(kActionName[W], 'W');
  EXPECT_EQ(kActionName[E], 'E');
  EXPECT_EQ(kActionDr[N], -1);  // north is up: row 0 is the top line
  EXPECT_EQ(kActionDr[S], 1);
  EXPECT_EQ(kActionDc[W], -1);
  EXPECT_EQ(kActionDc[E], 1);
}

TEST(Environment, E1_NeighbourByHand) {
  const Maze m = parseMaze(kSmall, "small");
  EXPECT_EQ(neighbour(m, 0, N), -1);  // off the grid
  EXPECT_EQ(neighbour(m, 0, W), -1);  // off the grid
  EXPECT_EQ(neighbour(m, 0, S), 3);
  EXPECT_EQ(neighbour(m, 0, E), 1);
  EXPECT_EQ(neighbour(m, 1, E), -1);  // into the block
  EXPECT_EQ(neighbour(m, 4, E), 5);   // into the goal
  EXPECT_EQ(neighbour(m, 5, N), -1);  // into the block
  EXPECT_EQ(neighbour(m, 5, E), -1);  // off the grid
  EXPECT_EQ(neighbour(m, 3, S), -1);
  EXPECT_EQ(neighbour(m, 4, N), 1);
}

TEST(Environment, E1_BumpStaysMoveMoves) {
  const Environment env(parseMaze(kSmall, "small"));
  EXPECT_EQ(env.states(), 6);
  EXPECT_EQ(env.start(), 0);
  const Transition bumpEdge = env.step(0, N);
  EXPECT_EQ(bumpEdge.next, 0);
  EXPECT_EQ(bumpEdge.kind, StepKind::Bump);
  const Transition bumpBlock = env.step(1, E);
  EXPECT_EQ(bumpBlock.next, 1);
  EXPECT_EQ(bumpBlock.kind, StepKind::Bump);
  const Transition move = env.step(1, S);
  EXPECT_EQ(move.next, 4);
  EXPECT_EQ(move.kind, StepKind::Move);
  const Transition back = env.step(4, W);
  EXPECT_EQ(back.next, 3);
  EXPECT_EQ(back.kind, StepKind::Move);
}

TEST(Environment, E2_EnteringTheGoalEndsTheEpoch) {
  const Environment env(parseMaze(kSmall, "small"));
  const Transition t = env.step(4, E);
  EXPECT_EQ(t.next, 5);
  EXPECT_EQ(t.kind, StepKind::Goal);
  // Only entering the goal cell gives Goal (from the goal itself nothing is ever stepped).
  for (int s = 0; s < env.states() - 1; ++s)
    for (int a = 0; a < kActions; ++a) {
      const Transition x = env.step(s, a);
      EXPECT_EQ(x.kind == StepKind::Goal, x.next == 5) << s << " " << a;
    }
}

TEST(Environment, E1_E2_TableAgreesWithNeighbourOnSpecMazes) {
  for (const char* name : {"M1", "M2", "M3"}) {
    SCOPED_TRACE(name);
    const Maze m = loadMaze(test::specPath(std::string("mazes/") + name + ".maze"));
    const Environment env(m);
    EXPECT_EQ(env.maze(), m);
    for (int s = 0; s < m.size(); ++s)
      for (int a = 0; a < kActions; ++a) {
        const int t = neighbour(m, s, a);
        const Transition x = env.step(s, a);
        if (t < 0) {
          EXPECT_EQ(x.next, s);
          EXPECT_EQ(x.kind, StepKind::Bump);
        } else {
          EXPECT_EQ(x.next, t);
          EXPECT_EQ(x.kind, t == m.goal ? StepKind::Goal : StepKind::Move);
        }
      }
  }
}

}  // namespace
}  // namespace twofacets
