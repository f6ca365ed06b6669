#include "agent/episodes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "env/slip.hpp"

namespace twofacets::agent {

EpisodeTask makeEpisodeTask(const Scenario& scenario, double discount) {
  EpisodeTask t{&scenario, discount, {}};
  for (const auto& ph : scenario.phases) t.vstar.push_back(phaseOptimalValues(ph, scenario.params, discount));  // M3, M3a
  return t;
}

Hello helloFor(const EpisodeTask& task) {
  return {task.scenario->params.name, task.scenario->phases.front().env.states(), kActions, task.discount};
}

ExternalSeed runExternalSeed(const EpisodeTask& task, Policy& agent, std::uint64_t seed, Rng rng) {
  const Scenario& scenario = *task.scenario;
  const auto& sp = scenario.params;
  ExternalSeed out{{seed, {}}, {}};
  agent.start(seed, rng());  // P6: the stream's first output seeds the agent's own generator
  int counted = 0;
  long long taken = 0;  // P5: time steps so far
  const bool budget = sp.timeBudget();
  for (int epoch = 1; budget ? taken < sp.budgetSteps : epoch <= sp.epochs; ++epoch) {
    const MazePhase& phase = budget ? scenario.phaseAtStep(taken) : scenario.phaseFor(counted + 1);  // P5, A13
    const Environment& env = phase.env;
    const long long cap = budget ? std::min<long long>(sp.cap, sp.budgetSteps - taken) : sp.cap;  // P5
    int s = env.start();
    int steps = 0;
    bool reached = false;
    int a = agent.reset(epoch, s);
    EpochReport report;
    for (;;) {
      const Transition tr = env.step(s, slipAction(a, sp.slip, rng));  // E3, E2
      const double reward = stepReward(sp.rewards, tr.kind);
      steps += 1;
      s = tr.next;
      if (tr.kind == StepKind::Goal || steps >= cap) {
        reached = tr.kind == StepKind::Goal;
        report = agent.end(reward, s, reached);
        break;
      }
      a = agent.step(reward, s);
    }
    taken += steps;
    if (reached || sp.cappedCounts) counted += 1;  // A13
    const auto phaseIndex = static_cast<std::size_t>(&phase - scenario.phases.data());
    const double error = report.values.empty()
                             ? std::numeric_limits<double>::quiet_NaN()
                             : estimationError(report.values, phase.path, task.vstar[phaseIndex]);  // P3
    out.result.epochs.push_back({epoch, static_cast<int>(phaseIndex), steps, reached, error,
                          static_cast<int>(report.detections), report.temperature, report.learningRate});
    out.extras.insert(out.extras.end(), report.extras.begin(), report.extras.end());
  }
  return out;
}

}  // namespace twofacets::agent
