// P1-P3 (src/run/runner.hpp): the epoch loop. Determinism, the cap, the maze schedule
// (A13), the per-step order of Fig. 7 seen through the trace, and the estimation error.
#include "run/runner.hpp"

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include "config/spec.hpp"
#include "learn/temperature.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

using test::specDir;

struct Loaded {
  RunConfig config;
  Scenario scenario;
};

Loaded setup(const std::string& scenario, const std::string& agent, const std::vector<std::string>& sets = {}) {
  RunConfig c = resolveRun(specDir(), scenario, agent, sets);
  Scenario s = buildScenario(c.scenario);
  return {std::move(c), std::move(s)};
}

// The stream runSeeds gives a seed.
Rng streamOf(const Loaded& s, std::uint64_t seed) {
  return makeStream(s.config.rootSeed, s.scenario.params.name, s.config.agent.name, seed);
}

std::vector<EpochRecord> run(const Loaded& s, std::uint64_t seed, std::vector<StepTrace>* trace = nullptr) {
  if (!trace) return runSeed(s.scenario, s.config.agent, streamOf(s, seed));
  const TraceSink sink = [trace](const StepTrace& t) { trace->push_back(t); };
  return runSeed(s.scenario, s.config.agent, streamOf(s, seed), &sink);
}

bool same(const EpochRecord& a, const EpochRecord& b) {
  return a.epoch == b.epoch && a.phase == b.phase && a.steps == b.steps && a.reachedGoal == b.reachedGoal &&
         a.estimationError == b.estimationError && a.detections == b.detections &&
         a.temperature == b.temperature && a.learningRate == b.learningRate;
}

bool same(const std::vector<EpochRecord>& a, const std::vector<EpochRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same(a[i], b[i])) return false;
  return true;
}

TEST(Runner, P1_BuildScenarioPhases) {
  const Loaded s = setup("S1", "rbdae");
  ASSERT_EQ(s.scenario.phases.size(), 2u);
  EXPECT_EQ(s.scenario.phases[0].name, "M1");
  EXPECT_EQ(s.scenario.phases[0].fromEpoch, 1);
  EXPECT_EQ(s.scenario.phases[1].name, "M2");
  EXPECT_EQ(s.scenario.phases[1].fromEpoch, 81);
  EXPECT_EQ(&s.scenario.phaseFor(1), &s.scenario.phases[0]);
  EXPECT_EQ(&s.scenario.phaseFor(80), &s.scenario.phases[0]);
  EXPECT_EQ(&s.scenario.phaseFor(81), &s.scenario.phases[1]);
  EXPECT_EQ(&s.scenario.phaseFor(200), &s.scenario.phases[1]);
  // A change after the last epoch never happens.
  const Loaded never = setup("S1", "rbdae", {"epoch.count=80"});
  ASSERT_EQ(never.scenario.phases.size(), 1u);
  EXPECT_EQ(&never.scenario.phaseFor(80), &never.scenario.phases[0]);
}

TEST(Runner, P1_BuildScenarioRejectsABadMaze) {
  test::TempDir dir;
  const std::string bad = dir.write("bad.maze", "S.x\n..G\n");
  ScenarioParams p = setup("S1", "rbe").config.scenario;
  p.mazeAfter = bad;
  EXPECT_THAT(test::inputErrorOf([&] { (void)buildScenario(p); }), ::testing::StartsWith(bad + ":1:3: "));
}

TEST(Runner, P1_BuildScenarioRejectsMazesOfDifferentSizes) {
  // The Q-table, recency and detector are sized by the first maze and indexed by cell number:
  // a second maze of another size cannot be run, and is a user's input error.
  test::TempDir dir;
  const std::string wider = dir.write("wider.maze", "......G.\n........\n........\n#.######\n........\n........\n...S....\n");
  ScenarioParams p = setup("S1", "rbe").config.scenario;
  p.mazeAfter = wider;
  EXPECT_THROW((void)buildScenario(p), InputError);
  // The same size with the start moved.
  const std::string moved = dir.write("moved.maze", "......G\n.......\n.......\n.######\n.......\n.......\n..S....\n");
  p.mazeAfter = moved;
  EXPECT_THAT(test::inputErrorOf([&] { (void)buildScenario(p); }), ::testing::StartsWith(moved + ": "));
}

TEST(Runner, P1_SameSeedGivesIdenticalRecords) {
  for (const char* agent : {"q_tmin0.05", "rbdae"}) {
    SCOPED_TRACE(agent);
    const Loaded s = setup("S1", agent);
    const auto a = run(s, 0), b = run(s, 0);
    ASSERT_EQ(a.size(), 200u);
    EXPECT_TRUE(same(a, b));
  }
}

TEST(Runner, P1_DifferentSeedsDiffer) {
  const Loaded s = setup("S1", "rbdae");
  const auto a = run(s, 0), b = run(s, 1);
  EXPECT_FALSE(same(a, b));
  int differentSteps = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differentSteps += a[i].steps != b[i].steps;
  EXPECT_GT(differentSteps, 10);
}

TEST(Runner, P1_CappedEpochsRecordTheCap) {
  // Every shortest path of M1 is 13 steps: with a cap of 10 no epoch can reach the goal.
  const Loaded s = setup("S1", "q_tmin0.05", {"epoch.cap=10"});
  EXPECT_EQ(s.config.scenario.cap, 10);
  std::vector<StepTrace> trace;
  const auto r = run(s, 0, &trace);
  ASSERT_EQ(r.size(), 200u);
  for (const auto& e : r) {
    EXPECT_EQ(e.steps, 10) << "epoch " << e.epoch;
    EXPECT_FALSE(e.reachedGoal) << "epoch " << e.epoch;
  }
  EXPECT_EQ(trace.size(), 2000u);
  for (const auto& t : trace) EXPECT_NE(t.kind, StepKind::Goal);
}

TEST(Runner, P1_EpochsNumberedAndOnM2From81) {
  const Loaded s = setup("S1", "rbdae");
  const auto r = run(s, 0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    EXPECT_EQ(r[i].epoch, static_cast<int>(i) + 1);
    EXPECT_EQ(r[i].phase, r[i].epoch >= 81 ? 1 : 0) << "epoch " << r[i].epoch;
  }
}

TEST(Runner, A13_CappedEpochsCountByDefault) {
  // Cap 10: nothing reaches the goal, but every epoch counts, so M2 still starts at 81.
  const Loaded s = setup("S1", "q_tmin0.05", {"epoch.cap=10"});
  const auto r = run(s, 0);
  for (const auto& e : r) EXPECT_EQ(e.phase, e.epoch >= 81 ? 1 : 0) << "epoch " << e.epoch;
}

TEST(Runner, A13_UncountedCappedEpochsDelayTheChange) {
  // Cap 10 and capped epochs not counted: no epoch ever counts, the maze never changes.
  const Loaded never = setup("S1", "q_tmin0.05", {"epoch.cap=10", "epoch.capped_counts=false"});
  for (const auto& e : run(never, 0)) EXPECT_EQ(e.phase, 0) << "epoch " << e.epoch;
  // A cap some epochs hit: the change comes after the 80th goal-reaching epoch.
  // (Seed 1 of q_tmin0.05 at cap 100 hits the cap in its first 42 epochs, then learns M1.)
  const Loaded s = setup("S1", "q_tmin0.05", {"epoch.cap=100", "epoch.capped_counts=false"});
  const auto r = run(s, 1);
  int reached = 0, capped = 0, firstOnM2 = 0;
  for (const auto& e : r) {
    EXPECT_EQ(e.phase, reached >= 80 ? 1 : 0) << "epoch " << e.epoch;
    if (e.phase == 1 && firstOnM2 == 0) firstOnM2 = e.epoch;
    if (e.phase == 0 && !e.reachedGoal) ++capped;
    reached += e.reachedGoal;
  }
  EXPECT_GT(capped, 0) << "the cap must bite before the change for this test to mean anything";
  EXPECT_GT(firstOnM2, 81) << "the maze must change, later than epoch 81";
  EXPECT_EQ(firstOnM2, 81 + capped);
}

TEST(Runner, P2_TraceFollowsTheEnvironment) {
  const Loaded s = setup("S1", "rbdae");
  std::vector<StepTrace> trace;
  const auto r = run(s, 0, &trace);
  std::size_t i = 0;
  for (const auto& e : r) {
    const Environment& env = s.scenario.phases[static_cast<std::size_t>(e.phase)].env;
    int state = env.start();
    int detections = 0;
    for (int k = 1; k <= e.steps; ++k, ++i) {
      ASSERT_LT(i, trace.size());
      const StepTrace& t = trace[i];
      ASSERT_EQ(t.epoch, e.epoch);
      ASSERT_EQ(t.step, k);
      ASSERT_EQ(t.state, state);
      const Transition tr = env.step(t.state, t.action);
      ASSERT_EQ(t.kind, tr.kind);
      if (t.kind == StepKind::Goal) {
        ASSERT_EQ(t.target, 10.0);  // L2: the goal reward alone
      }
      detections += t.detected;
      state = tr.next;
    }
    EXPECT_EQ(e.reachedGoal, trace[i - 1].kind == StepKind::Goal) << "epoch " << e.epoch;
    EXPECT_EQ(e.detections, detections) << "epoch " << e.epoch;
  }
  EXPECT_EQ(i, trace.size());
}

TEST(Runner, B2_TemperatureRunsOnAcrossEpochs) {
  // A1 "run": T goes on decaying across epochs; with no detector it is max(0.05, 9 * 0.9^n)
  // after n choices, and each record holds the temperature at the end of its epoch.
  const Loaded s = setup("S1", "q_tmin0.05");
  std::vector<StepTrace> trace;
  const auto r = run(s, 0, &trace);
  double t = 9.0;
  std::size_t i = 0;
  for (const auto& e : r) {
    for (int k = 0; k < e.steps; ++k, ++i) {
      ASSERT_EQ(trace[i].temperature, t) << "step " << i;
      t = nextTemperature(t, s.config.agent.temperature);
    }
    EXPECT_EQ(e.temperature, t);
  }
  EXPECT_EQ(trace[0].temperature, 9.0);
  EXPECT_EQ(trace[1].temperature, 9.0 * 0.9);
  EXPECT_EQ(trace[50].temperature, 0.05);  // the 51st choice is drawn at the floor
}

TEST(Runner, A1_EpisodeResetStartsEveryEpochAtT0) {
  const Loaded s = setup("S1", "q_tmin1.5", {"temperature.reset=episode"});
  std::vector<StepTrace> trace;
  run(s, 0, &trace);
  for (const auto& t : trace) {
    if (t.step == 1) {
      EXPECT_EQ(t.temperature, 9.0) << "epoch " << t.epoch;
    }
  }
}

TEST(Runner, D5_DetectionResetsTheTemperature) {
  const Loaded s = setup("S1", "dae");
  std::vector<StepTrace> trace;
  run(s, 0, &trace);
  int detections = 0;
  for (std::size_t i = 0; i + 1 < trace.size(); ++i) {
    if (!trace[i].detected) continue;
    ++detections;
    // A11 "floor": the test runs only on the temperature after this step's decrease.
    EXPECT_TRUE(atFloor(nextTemperature(trace[i].temperature, s.config.agent.temperature),
                        s.config.agent.temperature));
    EXPECT_EQ(trace[i + 1].temperature, 9.0) << "step after a detection";
  }
  EXPECT_GT(detections, 0);
}

TEST(Runner, A11_AlwaysTestsAboveTheFloorToo) {
  const Loaded s = setup("S1", "dae", {"detector.when=always"});
  std::vector<StepTrace> trace;
  run(s, 0, &trace);
  bool aboveFloor = false;
  for (const auto& t : trace)
    if (t.detected && !atFloor(nextTemperature(t.temperature, s.config.agent.temperature), s.config.agent.temperature))
      aboveFloor = true;
  EXPECT_TRUE(aboveFloor);
}

TEST(Runner, L4_LearningRateDecaysToItsFloor) {
  const Loaded s = setup("S1", "q_tmin0.05", {"learning.rate_decay=0.5", "learning.rate_floor=0.25"});
  const auto r = run(s, 0);
  for (const auto& e : r) EXPECT_EQ(e.learningRate, 0.25);
  const Loaded paper = setup("S1", "q_tmin0.05");
  for (const auto& e : run(paper, 0)) EXPECT_EQ(e.learningRate, 1.0);
}

TEST(Runner, X1_RecencyChangesTheChoices) {
  // Same stream, same everything but the recency bonus: the runs part.
  const Loaded plain = setup("S1", "q_tmin0.05");
  const Loaded bonus = setup("S1", "q_tmin0.05", {"recency.enabled=true", "recency.weight=1"});
  const Rng rng = makeStream(1, "S1", "same", 0);
  EXPECT_FALSE(same(runSeed(plain.scenario, plain.config.agent, rng),
                    runSeed(bonus.scenario, bonus.config.agent, rng)));
}

TEST(Runner, P3_EstimationErrorByHand) {
  // Path cells 0 (weight 1) and 1 (weight 0.5); V* = (9.99, 10); V = max Q = (9, 12).
  QTable q{3, std::vector<double>(12, 0.0)};
  q.at(0, 2) = 9.0;
  q.at(1, 0) = 12.0;
  q.at(2, 0) = 100.0;  // not on the path
  const std::vector<PathCell> path{{0, 1.0}, {1, 0.5}};
  const std::vector<double> vstar{9.99, 10.0, 0.0};
  EXPECT_DOUBLE_EQ(estimationError(q, path, vstar), 0.99 + 0.5 * 2.0);
  EXPECT_EQ(estimationError(q, {}, vstar), 0.0);
}

TEST(Runner, P3_EstimationErrorIsZeroAtVStar) {
  const Maze m = parseMaze("S..\n.#.\n..G\n", "ring");
  const Rewards r{0.0, -2.0, 10.0};
  const auto vstar = optimalValues(m, r, 0.999);
  QTable q{m.size(), std::vector<double>(static_cast<std::size_t>(m.size() * kActions), -5.0)};
  for (int s = 0; s < m.size(); ++s) q.at(s, 1) = vstar[static_cast<std::size_t>(s)];
  for (auto reading : {PathReading::Mean, PathReading::Union, PathReading::Canonical})
    EXPECT_EQ(estimationError(q, optimalPathCells(m, reading), vstar), 0.0);
}

TEST(Runner, P3_RecordedErrorIsFiniteAndPositive) {
  const Loaded s = setup("S1", "rbe");
  for (const auto& e : run(s, 3)) {
    EXPECT_TRUE(std::isfinite(e.estimationError));
    EXPECT_GE(e.estimationError, 0.0);
  }
}

}  // namespace
}  // namespace twofacets
