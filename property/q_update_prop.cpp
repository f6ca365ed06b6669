// L1-L4 (learn/q_update.hpp): the targets, the blend, the bounds they keep, and convergence.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "config/spec.hpp"
#include "env/environment.hpp"
#include "generators.hpp"
#include "learn/q_table.hpp"
#include "learn/q_update.hpp"
#include "run/runner.hpp"

namespace twofacets {
namespace {

using prop::genReal;

rc::Gen<QTable> genQTable() {
  return rc::gen::mapcat(rc::gen::inRange(1, 10), [](int states) {
    return rc::gen::map(
        rc::gen::container<std::vector<double>>(static_cast<std::size_t>(states * kActions), genReal(-100, 100)),
        [states](std::vector<double> q) { return QTable{states, std::move(q)}; });
  });
}

// Rewards in the ranges the spec accepts: move <= 0, bump <= move, goal > 0.
rc::Gen<Rewards> genRewards() {
  return rc::gen::map(rc::gen::tuple(genReal(-5, 0), genReal(0, 5), genReal(0.01, 100)),
                      [](const std::tuple<double, double, double>& t) {
                        const auto& [move, below, goal] = t;
                        return Rewards{move, move - below, goal};
                      });
}

// The value of row s computed here, not through QTable::value.
double rowMax(const QTable& q, int s) {
  double v = q.at(s, 0);
  for (int a = 1; a < kActions; ++a) v = std::max(v, q.at(s, a));
  return v;
}

struct TargetCase {
  QTable q;
  int s;
  int next;
  Rewards r;
  double gamma;
};
TargetCase targetCase() {
  QTable q = *genQTable();
  const int s = *rc::gen::inRange(0, q.states);
  const int next = *rc::gen::inRange(0, q.states);
  return {std::move(q), s, next, *genRewards(), *genReal(0, 0.999)};
}

}  // namespace

RC_GTEST_PROP(QUpdate, TheMoveTargetIsTheMoveRewardPlusGammaTimesTheValueOfTheNextState, ()) {
  const TargetCase c = targetCase();
  RC_ASSERT(stepTarget(c.q, c.s, {c.next, StepKind::Move}, c.r, c.gamma) == c.r.move + c.gamma * rowMax(c.q, c.next));
}

RC_GTEST_PROP(QUpdate, TheBumpTargetIsTheBumpRewardPlusGammaTimesTheValueOfTheSameState, ()) {
  const TargetCase c = targetCase();
  RC_ASSERT(stepTarget(c.q, c.s, {c.s, StepKind::Bump}, c.r, c.gamma) == c.r.bump + c.gamma * rowMax(c.q, c.s));
}

RC_GTEST_PROP(QUpdate, TheGoalTargetIsTheGoalRewardAlone, ()) {
  const TargetCase c = targetCase();
  RC_ASSERT(stepTarget(c.q, c.s, {c.next, StepKind::Goal}, c.r, c.gamma) == c.r.goal);
}

RC_GTEST_PROP(QUpdate, TheBlendIsTheTargetAtRateOneTheOldValueAtRateZeroAndBetweenThemOtherwise, ()) {
  const double q = *genReal(-1e4, 1e4);
  const double target = *genReal(-1e4, 1e4);
  const double rate = *genReal(0, 1);
  RC_ASSERT(blend(q, target, 1.0) == target);
  RC_ASSERT(blend(q, target, 0.0) == q);
  const double b = blend(q, target, rate);
  const double slack = 1e-12 * std::max({1.0, std::fabs(q), std::fabs(target)});
  RC_ASSERT(b >= std::min(q, target) - slack);
  RC_ASSERT(b <= std::max(q, target) + slack);
  RC_ASSERT(std::fabs(b - (q + rate * (target - q))) <= slack);
}

RC_GTEST_PROP(QUpdate, EveryQStaysWithinTheBoundsImpliedByTheRewardsAndGamma, ()) {
  // Given Q initialised in [low, high], updates by L2-L3 at any rates keep every Q in
  // [min(low, r_bump / (1 - gamma)), max(high, r_goal)] (up to rounding).
  const Maze maze = *prop::genSolvableMaze(7);
  const Environment env(maze);
  const Rewards r = *genRewards();
  const double gamma = *genReal(0, 0.999);
  const double low = *genReal(-50, 50);
  const QInit init{low, low + *genReal(0, 100)};
  const LearningRate schedule{*genReal(0.01, 1), *genReal(0.9, 1), 0};
  Rng rng = makeStream(*rc::gen::arbitrary<std::uint64_t>(), "property", "q-bounds", 0);
  QTable q = initialQ(env.states(), init, rng);
  const double lower = std::min(init.low, r.bump / (1 - gamma));
  const double upper = std::max(init.high, r.goal);
  const double slack = 1e-9 * std::max({1.0, std::fabs(lower), std::fabs(upper)});
  double rate = schedule.initial;
  int s = env.start();
  for (int step = 0; step < 3000; ++step) {
    const int a = static_cast<int>(uniformBelow(rng, kActions));
    const Transition t = env.step(s, a);
    double& qa = q.at(s, a);
    qa = blend(qa, stepTarget(q, s, t, r, gamma), rate);
    rate = nextRate(rate, schedule);
    RC_ASSERT(qa >= lower - slack);
    RC_ASSERT(qa <= upper + slack);
    s = t.kind == StepKind::Goal ? env.start() : t.next;
  }
}

RC_GTEST_PROP(QUpdate, OnAStationaryMazeTheLearntValuesOnTheOptimalPathConvergeToVStar, ()) {
  // The simple learner with a high temperature floor, 300 epochs on one generated maze: the
  // estimation error at the end of the last epoch is all but zero (with rate 1 and Q started
  // below V*, each path value becomes exactly gamma^(d-1) r_goal once updated in order). The
  // floor is 5 rather than q_tmin2's 2: at T = 2 an action whose initial Q (in [0, 1)) lies
  // about 9.5 below its learnt neighbours is drawn with odds near e^-4.7 per visit, and on a
  // rarely visited cell it can stay untried for 300 epochs (RapidCheck found a 2x4 maze).
  const Maze maze = *prop::genSolvableMaze(6);
  const RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, "S1", "q_tmin2",
                                 {"epoch.count=300", "epoch.cap=5000", "maze.change_epoch=301", "temperature.floor=5"});
  ScenarioParams p = c.scenario;
  p.mazeAfter.clear();
  const Scenario scenario{p, {MazePhase{"generated", Environment(maze), optimalPathCells(maze, p.path), 1}}};
  const auto seed = *prop::genUniform<std::uint64_t>(0, 1000000);
  const auto epochs = runSeed(scenario, c.agent, makeStream(c.rootSeed, "property", "q-converge", seed));
  RC_TAG(shortestPathLength(maze));
  RC_ASSERT(epochs.back().estimationError <= 1e-9);
}

}  // namespace twofacets
