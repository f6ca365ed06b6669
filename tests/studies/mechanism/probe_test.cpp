// The mechanism probe (spec/algorithms.md Y3): it changes no bit of a run, sees every choice, and
// measures what boltzmannWeights gives for the row B1 draws from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "config/spec.hpp"
#include "explore/boltzmann.hpp"
#include "studies/mechanism/probe.hpp"
#include "test_util.hpp"

namespace twofacets::study {
namespace {


bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameRecords(const std::vector<EpochRecord>& a, const std::vector<EpochRecord>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].epoch, b[i].epoch) << what;
    EXPECT_EQ(a[i].phase, b[i].phase) << what;
    EXPECT_EQ(a[i].steps, b[i].steps) << what << " epoch " << i + 1;
    EXPECT_EQ(a[i].reachedGoal, b[i].reachedGoal) << what;
    EXPECT_EQ(a[i].detections, b[i].detections) << what;
    EXPECT_TRUE(sameBits(a[i].estimationError, b[i].estimationError)) << what << " epoch " << i + 1;
    EXPECT_TRUE(sameBits(a[i].temperature, b[i].temperature)) << what;
    EXPECT_TRUE(sameBits(a[i].learningRate, b[i].learningRate)) << what;
  }
}

// Every agent, both scenarios, at the defaults and at a low floor (where the choices at the
// floor dominate): the probed run's records are runSeed's, bit for bit.
TEST(MechanismProbe, ChangesNoBitOfTheRun) {
  for (const char* scenario : {"S1", "S2"})
    for (const char* agent : {"q_tmin0.05", "q_tmin1.5", "q_tmin2", "rbe", "dae", "rbdae"})
      for (const char* floor : {"0.05", "0.001"}) {
        const RunConfig c = resolveRun(test::specDir(), scenario, agent,
                                       {"epoch.count=40", "maze.change_epoch=21", std::string("temperature.floor=") + floor});
        const Scenario s = buildScenario(c.scenario);
        for (std::uint64_t seed : {0u, 7u}) {
          const auto plain = runSeed(s, c.agent, makeStream(c.rootSeed, scenario, agent, seed));
          std::int64_t choices = 0;
          const ChoiceSink count = [&](const ChoiceProbe&) { ++choices; };
          const auto probed = runSeedProbed(s, c.agent, makeStream(c.rootSeed, scenario, agent, seed), count);
          const std::string what = std::string(scenario) + " " + agent + " floor " + floor;
          expectSameRecords(plain, probed, what);
          std::int64_t steps = 0;
          for (const auto& e : plain) steps += e.steps;
          EXPECT_EQ(choices, steps) << what << ": the probe sees every choice";
          // runProbedSeed, the study's entry point, too.
          expectSameRecords(plain, runProbedSeed(s, c.agent, c.rootSeed, seed).result.epochs, what);
        }
      }
}

// Without the bonus B1 draws from Q itself, and p_greedy is boltzmannWeights' share of the
// maxima; with it, Q' >= Q (R >= 0, w > 0) and p_greedy is computed on Q'.
TEST(MechanismProbe, GreedyProbabilityIsBoltzmannWeightsOfTheRow) {
  for (const char* agent : {"q_tmin0.05", "dae", "rbe"}) {
    const RunConfig c = resolveRun(test::specDir(), "S1", agent, {"epoch.count=30", "maze.change_epoch=16"});
    const Scenario s = buildScenario(c.scenario);
    const bool bonus = c.agent.recency.enabled;
    std::int64_t checked = 0, atFloor = 0;
    const ChoiceSink check = [&](const ChoiceProbe& p) {
      const ChoiceMeasure m = measureChoice(p);
      const auto w = boltzmannWeights(p.drawn, p.temperature);
      const double top = *std::max_element(p.q.begin(), p.q.end());
      double sum = 0, onTop = 0;
      for (std::size_t a = 0; a < kActions; ++a) {
        sum += w[a];
        if (p.q[a] == top) onTop += w[a];
        if (!bonus) EXPECT_TRUE(sameBits(p.drawn[a], p.q[a]));
        else EXPECT_GE(p.drawn[a], p.q[a]);
      }
      EXPECT_NEAR(m.pGreedy, onTop / sum, 1e-15);
      if (!bonus) {
        const auto prob = boltzmannProbabilities(p.q, p.temperature);
        double pTop = 0;
        for (std::size_t a = 0; a < kActions; ++a)
          if (p.q[a] == top) pTop += prob[a];
        EXPECT_NEAR(m.pGreedy, pTop, 1e-12);
      }
      EXPECT_EQ(m.greedy, p.q[static_cast<std::size_t>(p.action)] == top);
      EXPECT_EQ(p.atFloor, p.temperature <= c.agent.temperature.floor);
      atFloor += p.atFloor ? 1 : 0;
      ++checked;
    };
    (void)runSeedProbed(s, c.agent, makeStream(c.rootSeed, "S1", agent, 3), check);
    EXPECT_GT(checked, 1000) << agent;
    EXPECT_GT(atFloor, 1000) << agent;  // DAE's detections raise T again: fewer of its choices are at the floor
  }
}

// A hand-made choice: the spread is over the moves that do not bump, max - min.
TEST(MechanismProbe, SpreadIsMaxMinusMinOverTheMovesThatDoNotBump) {
  const Maze m = loadMaze(test::specPath("mazes/M1.maze"));
  const Environment env(m);
  // A state with at least one bump and at least two open moves.
  int state = -1;
  for (int s = 0; s < env.states() && state < 0; ++s) {
    if (s == m.goal || !m.isFree(s)) continue;
    int open = 0;
    for (int a = 0; a < kActions; ++a) open += env.step(s, a).kind != StepKind::Bump ? 1 : 0;
    if (open >= 2 && open < kActions) state = s;
  }
  ASSERT_GE(state, 0);
  ChoiceProbe p{1, state, 0, 0.05, true, {}, {}, &env};
  std::vector<double> open;
  for (int a = 0; a < kActions; ++a) {
    const bool bumps = env.step(state, a).kind == StepKind::Bump;
    p.q[static_cast<std::size_t>(a)] = bumps ? 100.0 + a : 9.9 + 0.01 * a * a;  // a bump's value never counts
    if (!bumps) open.push_back(p.q[static_cast<std::size_t>(a)]);
  }
  std::sort(open.rbegin(), open.rend());
  p.drawn = p.q;
  const ChoiceMeasure c = measureChoice(p);
  EXPECT_TRUE(c.hasSpread);
  EXPECT_DOUBLE_EQ(c.spread, open.front() - open.back());
  EXPECT_DOUBLE_EQ(c.gap, open[0] - open[1]);
  // A tied maximum has no gap; a state with one open move has neither.
  ChoiceProbe tied = p;
  for (int a = 0; a < kActions; ++a)
    if (env.step(state, a).kind != StepKind::Bump) tied.q[static_cast<std::size_t>(a)] = 5.0;
  EXPECT_EQ(measureChoice(tied).gap, 0.0);
  EXPECT_EQ(measureChoice(tied).spread, 0.0);
  // The maximum of Q is the bumping move with the highest action; action 0 holds it only if
  // it is that move.
  const double top = *std::max_element(p.q.begin(), p.q.end());
  EXPECT_EQ(c.greedy, p.q[0] == top);
  EXPECT_GT(c.pGreedy, 0.99);  // the bump's value 100+ is far above the others at T = 0.05
}

}  // namespace
}  // namespace twofacets::study
