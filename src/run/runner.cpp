#include "run/runner.hpp"

#include <cmath>
#include <filesystem>
#include <optional>

#include "core/error.hpp"
#include "detect/detector.hpp"
#include "explore/boltzmann.hpp"
#include "explore/recency.hpp"
#include "learn/q_table.hpp"
#include "learn/q_update.hpp"
#include "learn/temperature.hpp"

namespace twofacets {

const MazePhase& Scenario::phaseFor(int epoch) const {
  std::size_t i = 0;
  while (i + 1 < phases.size() && phases[i + 1].fromEpoch <= epoch) ++i;
  return phases[i];
}

Scenario buildScenario(const ScenarioParams& p) {
  Scenario s{p, {}};
  auto add = [&](const std::string& file, int from) {
    const Maze m = loadMaze(file);
    s.phases.push_back({std::filesystem::path(file).stem().string(), Environment(m),
                        optimalPathCells(m, p.path), from});
  };
  add(p.mazeBefore, 1);
  if (!p.mazeAfter.empty() && p.changeEpoch <= p.epochs) {
    add(p.mazeAfter, p.changeEpoch);
    // The tables are sized by the first maze; a change may move blocks, nothing else.
    const Maze& a = s.phases[0].env.maze();
    const Maze& b = s.phases[1].env.maze();
    if (a.rows != b.rows || a.cols != b.cols || a.start != b.start || a.goal != b.goal)
      throw InputError(p.mazeAfter + ": the changed maze must have the size, start and goal of " +
                       p.mazeBefore);
  }
  return s;
}

double estimationError(const QTable& q, const std::vector<PathCell>& path, const std::vector<double>& vstar) {
  double e = 0;
  for (const auto& c : path) e += c.weight * std::fabs(vstar[static_cast<std::size_t>(c.state)] - q.value(c.state));
  return e;
}

std::vector<EpochRecord> runSeed(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                 const TraceSink* trace) {
  const auto& sp = scenario.params;
  const int states = scenario.phases.front().env.states();
  std::vector<std::vector<double>> vstar;
  for (const auto& ph : scenario.phases) vstar.push_back(optimalValues(ph.env.maze(), sp.rewards, agent.gamma));

  QTable q = initialQ(states, agent.qInit, rng);  // L1
  std::optional<Recency> recency;
  if (agent.recency.enabled) recency.emplace(states, agent.recency.scope, agent.recency.decay);
  std::optional<Detector> detector;
  if (agent.detector.enabled) detector.emplace(q.q.size(), agent.detector);
  const auto& sched = agent.temperature;
  const double weight = agent.recency.weight;

  double t = sched.t0;
  double rate = agent.rate.initial;
  std::vector<EpochRecord> out;
  out.reserve(static_cast<std::size_t>(sp.epochs));
  int counted = 0;  // epochs that advance the maze schedule (A13)
  for (int epoch = 1; epoch <= sp.epochs; ++epoch) {
    const MazePhase& phase = scenario.phaseFor(counted + 1);
    const Environment& env = phase.env;
    if (sched.reset == TemperatureReset::Episode) t = sched.t0;  // A1
    int s = env.start();
    int steps = 0, detections = 0;
    bool reached = false;
    while (steps < sp.cap) {
      // B1 on Q' = Q + w R (X1), then X2 and B2: Fig. 7 steps 6-7.
      std::array<double, kActions> qp;
      const auto row = q.row(s);
      std::copy(row.begin(), row.end(), qp.begin());
      if (recency) {
        const auto r = recency->row(s);
        for (std::size_t a = 0; a < kActions; ++a) qp[a] += weight * r[a];
      }
      const double drawnAt = t;
      const int a = sampleBoltzmann(std::span<const double, kActions>(qp), t, rng);
      if (recency) recency->choose(s, a);
      t = nextTemperature(t, sched);
      ++steps;
      // E2, L2-L3: Fig. 7 step 8.
      const Transition tr = env.step(s, a);
      const double target = stepTarget(q, s, tr, sp.rewards, agent.gamma);
      double& qa = q.at(s, a);
      const double before = qa;
      // D1: Fig. 7 steps 8-12; the test runs on this step's temperature after its decrease.
      const bool testNow = agent.detector.when == DetectWhen::Always || atFloor(t, sched);
      const bool detected = detector && detector->observe(QTable::pair(s, a), target, before, testNow);
      qa = blend(before, target, rate);
      rate = nextRate(rate, agent.rate);  // L4
      if (detected) {                     // D5
        ++detections;
        t = sched.t0;
        if (agent.detector.resetRate) rate = agent.rate.initial;
        if (agent.detector.clear == DetectClear::Pair) detector->clear(QTable::pair(s, a));
        else if (agent.detector.clear == DetectClear::All) detector->clearAll();
      }
      if (trace) (*trace)({epoch, steps, s, a, tr.kind, drawnAt, target, detected});
      s = tr.next;
      if (tr.kind == StepKind::Goal) {
        reached = true;
        break;
      }
    }
    if (recency) recency->endEpoch();  // X3
    if (reached || sp.cappedCounts) ++counted;
    const auto phaseIndex = static_cast<std::size_t>(&phase - scenario.phases.data());
    out.push_back({epoch, static_cast<int>(phaseIndex), steps, reached,
                   estimationError(q, phase.path, vstar[phaseIndex]), detections, t, rate});
  }
  return out;
}

}  // namespace twofacets
