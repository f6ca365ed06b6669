#include "run/runner.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "maze/slip_values.hpp"
#include "run/reference_runner.hpp"
#include "run/seed_loop.hpp"

namespace twofacets {

const MazePhase& Scenario::phaseFor(int epoch) const {
  std::size_t i = 0;
  while (i + 1 < phases.size() && phases[i + 1].fromEpoch <= epoch) ++i;
  return phases[i];
}

const MazePhase& Scenario::phaseAtStep(long long taken) const {
  std::size_t i = 0;
  while (i + 1 < phases.size() && phases[i + 1].fromStep <= taken) ++i;
  return phases[i];
}

Scenario buildScenario(const ScenarioParams& p) {
  Scenario s{p, {}};
  auto add = [&](const std::string& file, int from, long long fromStep) {
    const Maze m = loadMaze(file);
    s.phases.push_back({std::filesystem::path(file).stem().string(), Environment(m),
                        optimalPathCells(m, p.path), from, fromStep});
  };
  add(p.mazeBefore, 1, 0);
  // P5: under the time-step budget the change is found by steps taken, never by epoch.
  if (p.timeBudget() && !p.mazeAfter.empty()) add(p.mazeAfter, std::numeric_limits<int>::max(), p.changeAfterSteps);
  else if (!p.mazeAfter.empty() && p.changeEpoch <= p.epochs) add(p.mazeAfter, p.changeEpoch, 0);
  if (s.phases.size() > 1) {
    // The tables are sized by the first maze; a change may move blocks, nothing else.
    const Maze& a = s.phases[0].env.maze();
    const Maze& b = s.phases[1].env.maze();
    if (a.rows != b.rows || a.cols != b.cols || a.start != b.start || a.goal != b.goal)
      throw InputError(p.mazeAfter + ": the changed maze must have the size, start and goal of " +
                       p.mazeBefore);
  }
  return s;
}

std::vector<double> phaseOptimalValues(const MazePhase& phase, const ScenarioParams& p, double gamma) {
  if (p.slip > 0 && p.slipValues == SlipValues::Slippery)
    return slipperyOptimalValues(phase.env.maze(), p.rewards, gamma, p.slip);
  return optimalValues(phase.env.maze(), p.rewards, gamma);
}

double estimationError(const QTable& q, const std::vector<PathCell>& path, const std::vector<double>& vstar) {
  double e = 0;
  for (const auto& c : path) e += c.weight * std::fabs(vstar[static_cast<std::size_t>(c.state)] - q.value(c.state));
  return e;
}

double estimationError(const std::vector<double>& v, const std::vector<PathCell>& path,
                       const std::vector<double>& vstar) {
  double e = 0;
  for (const auto& c : path) {
    const auto s = static_cast<std::size_t>(c.state);
    e += c.weight * std::fabs(vstar[s] - v[s]);
  }
  return e;
}

namespace {

using loop::DetectorMode;
using loop::RecencyMode;
using loop::SeedLoop;
using loop::StepState;

// Calls f with the SeedLoop type the agent's parameters select (trace or not).
template <bool kTrace, class F>
auto withLoop(const AgentParams& agent, F&& f) {
  auto detectorOf = [&]<RecencyMode kRecency>() {
    if (!agent.detector.enabled) return f.template operator()<SeedLoop<kRecency, DetectorMode::Off, kTrace>>();
    if (agent.detector.test == DetectorTest::AsPrinted)
      return f.template operator()<SeedLoop<kRecency, DetectorMode::AsPrinted, kTrace>>();
    return f.template operator()<SeedLoop<kRecency, DetectorMode::Calibrated, kTrace>>();
  };
  if (!agent.recency.enabled) return detectorOf.template operator()<RecencyMode::Off>();
  if (agent.recency.scope == RecencyScope::State) return detectorOf.template operator()<RecencyMode::State>();
  return detectorOf.template operator()<RecencyMode::Global>();
}

}  // namespace

std::vector<EpochRecord> runSeed(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                 const TraceSink* trace) {
  if (needsComposedLoop(agent, scenario.params)) return runSeedReference(scenario, agent, rng, trace);
  auto one = [&]<class Loop>() {
    Loop run(scenario, agent, rng, trace);
    StepState h = run.start();
    do {
      while (!run.step(h)) {
      }
    } while (!run.done(h));  // checked once an epoch
    return run.take();
  };
  if (trace != nullptr) return withLoop<true>(agent, one);
  return withLoop<false>(agent, one);
}

std::vector<EpochRecord> runSeedProbed(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                       const ChoiceSink& probe) {
  if (needsComposedLoop(agent, scenario.params))
    throw InputError("the mechanism probe (Y3) runs the paper's agents only; agent '" + agent.name + "' on scenario '" +
                     scenario.params.name + "' needs the composed loop");
  return withLoop<true>(agent, [&]<class Loop>() {
    Loop run(scenario, agent, rng, nullptr);
    run.probeChoices(&probe);
    StepState h = run.start();
    do {
      while (!run.step(h)) {
      }
    } while (!run.done(h));
    return run.take();
  });
}

}  // namespace twofacets
