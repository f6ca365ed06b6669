// K3 (spec/algorithms.md): Dyna-Q+'s planning bonus kappa sqrt(tau), worked by hand on a maze of
// two cells, S then G: from S, N, S and W bump and E enters the goal. dynaq_plus with epsilon 0,
// one planning step, gamma 1/2, kappa 1/4, rate 1, a budget of 3 steps. The stream is one whose
// first draws (L1: one a pair; B3: R2, then R4 on a tie; K2: R4 over the one visited state, then
// R4 over the four actions) make the agent take N, plan W (never tried: a stand-in), take W (now the only best),
// plan S (a stand-in), take S, plan N (tried): so each value below is known in advance.
//   R (tau) after each step, X2 over the whole table: step 1 N 0, others 1; step 2 W 0, N 1,
//   S 2, E 2; step 3 S 0, N 2, W 1, E 3.
//   step 1: target 0 (bump, V(S) = 0); plan W: 0 + 1/2 V(S) + 1/4 sqrt(1) = 1/4
//   step 2: W is the best; target 0 + 1/2 * 1/4 = 1/8; plan S: 0 + 1/2 * 1/8 + 1/4 sqrt(2)
//   step 3: S is the best; target 1/2 Q(S, S); plan N: 0 + 1/2 V(S) + 1/4 sqrt(2), V(S) = the
//   step's target (Q(S, W) = 1/8 is smaller)
//   the record: 3 steps, goal not reached (the budget), estimation error |V*(S) - max Q(S)| =
//   1 - Q(S, N), V*(S) = 1 (one step to the goal).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "config/spec.hpp"
#include "run/reference_runner.hpp"
#include "run/runner.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

// Whether the stream's first draws are the ones the worked case needs (see above).
bool drawsTheWorkedCase(Rng r) {
  auto explore = [&] { (void)uniform01(r); };  // epsilon 0: drawn, never below
  auto plan = [&](std::uint64_t action) {
    (void)uniformBelow(r, 1);                 // the only visited state, S
    return uniformBelow(r, kActions) == action;
  };
  for (int pair = 0; pair < 2 * kActions; ++pair) (void)uniform01(r);  // L1: Q uniform in [0, 0), one draw a pair
  explore();
  if (uniformBelow(r, kActions) != 0) return false;  // four tied zeros: N
  if (!plan(2)) return false;                        // W
  explore();                                         // W alone is best: no tie draw
  if (!plan(1)) return false;                        // S
  explore();                                         // S alone is best
  return plan(0);                                    // N
}

TEST(PlanningBonus, K3_DynaQPlusOnTwoCellsByHand) {
  const test::TempDir dir;
  dir.write("tiny.maze", "SG\n");
  const std::string scenario = dir.write("tiny.toml",
                                         "[maze]\nbefore = \"tiny.maze\"\n[epoch]\ncap = 3\n"
                                         "[reward]\nmove = 0.0\nbump = 0.0\ngoal = 1.0\n"
                                         "[budget]\nsteps = 3\nchange_after = 0\n");
  const RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, scenario, "dynaq_plus",
                                 {"explore.epsilon=0", "planning.steps=1", "learning.gamma=0.5", "recency.kappa=0.25"});
  ASSERT_TRUE(c.agent.planning.untried && c.agent.recency.inPlanning && !c.agent.recency.inSelection);
  ASSERT_EQ(c.agent.recency.decay, 1.0);
  const Scenario s = buildScenario(c.scenario);
  ASSERT_EQ(s.phases.front().path.size(), 1u);
  ASSERT_EQ(s.phases.front().path.front().state, 0);
  ASSERT_EQ(s.phases.front().path.front().weight, 1.0);

  std::uint64_t seed = 0;
  while (!drawsTheWorkedCase(makeStream(1, "planning_bonus_test", "tiny", seed))) ++seed;
  const Rng rng = makeStream(1, "planning_bonus_test", "tiny", seed);

  std::vector<StepTrace> steps;
  const TraceSink sink = [&steps](const StepTrace& t) { steps.push_back(t); };
  const auto records = runSeedReference(s, c.agent, rng, &sink);

  const double qSW = 0.0 + 0.5 * 0.0 + 0.25 * std::sqrt(1.0);
  const double target2 = 0.0 + 0.5 * qSW;
  const double qSS = 0.0 + 0.5 * target2 + 0.25 * std::sqrt(2.0);
  const double target3 = 0.0 + 0.5 * qSS;
  const double qSN = 0.0 + 0.5 * target3 + 0.25 * std::sqrt(2.0);
  EXPECT_EQ(qSW, 0.25);
  EXPECT_EQ(target2, 0.125);

  ASSERT_EQ(steps.size(), 3u);
  const std::vector<std::pair<int, double>> expected{{0, 0.0}, {2, target2}, {1, target3}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(steps[i].epoch, 1);
    EXPECT_EQ(steps[i].state, 0);
    EXPECT_EQ(steps[i].kind, StepKind::Bump);
    EXPECT_EQ(steps[i].action, expected[i].first) << "step " << i + 1;
    EXPECT_DOUBLE_EQ(steps[i].target, expected[i].second) << "step " << i + 1;
  }
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].steps, 3);
  EXPECT_FALSE(records[0].reachedGoal);
  EXPECT_DOUBLE_EQ(records[0].estimationError, 1.0 - qSN);

  // runSeed dispatches here to the same composition.
  const auto viaRunSeed = runSeed(s, c.agent, rng);
  ASSERT_EQ(viaRunSeed.size(), 1u);
  EXPECT_EQ(viaRunSeed[0].estimationError, records[0].estimationError);
}

TEST(PlanningBonus, X1_TheTwoShapesOfTheBonus) {
  RecencyParams r;
  r.kappa = 0.25;
  r.weight = 0.1;
  r.shape = BonusShape::Sqrt;
  EXPECT_EQ(r.bonus(4.0), 0.5);
  EXPECT_EQ(r.bonus(0.0), 0.0);
  EXPECT_DOUBLE_EQ(r.bonus(2.0), 0.25 * std::sqrt(2.0));
  r.shape = BonusShape::Linear;
  EXPECT_DOUBLE_EQ(r.bonus(4.0), 0.4);
  r.kappa = 0;
  r.shape = BonusShape::Sqrt;
  EXPECT_FALSE(std::signbit(r.bonus(7.0)));  // +0.0: dynaq_plus at kappa 0 adds nothing (K3)
}

}  // namespace
}  // namespace twofacets
