#include "run/reference_runner.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <span>

#include "detect/statistics.hpp"
#include "env/slip.hpp"
#include "explore/boltzmann.hpp"
#include "explore/epsilon_greedy.hpp"
#include "learn/dyna_model.hpp"
#include "explore/recency.hpp"
#include "learn/q_table.hpp"
#include "learn/q_update.hpp"
#include "learn/temperature.hpp"

namespace twofacets {

namespace {

// E1-E2 without the precomputed table: the neighbour in direction a, or a bump.
Transition literalStep(const Maze& maze, int s, int a) {
  const int t = neighbour(maze, s, a);
  if (t < 0) return {s, StepKind::Bump};
  return {t, t == maze.goal ? StepKind::Goal : StepKind::Move};
}

// D1-D4 on a plain per-pair history: the latest observations since the pair's last clear.
class LiteralDetector {
 public:
  LiteralDetector(const QTable& q, const DetectorParams& p)
      : p_(p),
        sample_(static_cast<std::size_t>(p.test == DetectorTest::Calibrated ? p.window + p.memory : p.window)),
        history_(p.enabled ? q.q.size() : 0) {
    if (!p.enabled) return;
    if (p.test == DetectorTest::Calibrated) critical_ = tCritical(p.alpha, p.window + p.memory - 2);  // D3
    else zHalf_ = normalQuantileHalfAlpha(p.alpha);                                                  // D4
  }

  bool observe(std::size_t pair, double target, double qBefore, bool testNow) {
    std::vector<double>& h = history_[pair];
    h.push_back(p_.test == DetectorTest::Calibrated ? target : target - qBefore);  // D1
    if (h.size() > sample_) h.erase(h.begin());  // the oldest observation is forgotten
    if (!testNow || h.size() < sample_) return false;
    const std::span<const double> all(h);  // oldest first
    if (p_.test == DetectorTest::AsPrinted) return printedTest(all, zHalf_).rejects;  // D4
    const auto m = static_cast<std::size_t>(p_.memory);
    return calibratedRejects(pooledT(all.first(m), all.subspan(m)), critical_, p_.zeroVariance);  // D2-D3
  }
  void clear(std::size_t pair) { history_[pair].clear(); }  // D5
  void clearAll() {
    for (auto& h : history_) h.clear();
  }

 private:
  DetectorParams p_;
  std::size_t sample_;
  double critical_ = 0, zHalf_ = 0;
  std::vector<std::vector<double>> history_;
};

// K2-K3: n planning updates from the model, at the current rate (L4 does not advance), each
// target the model's transition read as L2 (an untried action: reward 0 and V of the state)
// plus the planning bonus of K3.
void plan(QTable& q, const DynaModel& model, const AgentParams& agent, const Recency& recency,
          const Rewards& rewards, double rate, Rng& rng) {
  const bool bonus = agent.recency.enabled && agent.recency.inPlanning;
  for (int k = 0; k < agent.planning.steps; ++k) {
    const ModelSample m = model.sample(agent.planning.untried, rng);
    double target = m.untried ? 0.0 + agent.gamma * q.value(m.state)
                              : stepTarget(q, m.state, m.transition, rewards, agent.gamma);
    if (bonus) target += agent.recency.bonus(recency.value(m.state, m.action));
    q.at(m.state, m.action) = blend(q.at(m.state, m.action), target, rate);
  }
}

}  // namespace

std::vector<EpochRecord> runSeedReference(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                          const TraceSink* trace) {
  // P1: set-up.
  const auto& sp = scenario.params;
  const int states = scenario.phases.front().env.states();
  std::vector<std::vector<double>> vstar;
  for (const auto& ph : scenario.phases) vstar.push_back(phaseOptimalValues(ph, sp, agent.gamma));  // M3, M3a
  QTable q = initialQ(states, agent.qInit, rng);                                   // L1
  // R = 0. The clocked bookkeeping of the fast loop: the same doubles as the literal table
  // (X3), at O(1) a step instead of a pass over every pair.
  Recency recency(states, agent.recency.scope, agent.recency.decay);
  LiteralDetector detector(q, agent.detector);                                      // empty buffers
  std::optional<DynaModel> model;                                                   // K1: nothing known
  if (agent.planning.enabled) model.emplace(states);
  const bool selectionBonus = agent.recency.enabled && agent.recency.inSelection;
  const auto& sched = agent.temperature;
  double t = sched.t0;
  double rate = agent.rate.initial;
  std::vector<EpochRecord> out;
  int counted = 0;
  long long taken = 0;  // P5: time steps so far
  const bool budget = sp.timeBudget();
  for (int epoch = 1; budget ? taken < sp.budgetSteps : epoch <= sp.epochs; ++epoch) {
    const MazePhase& phase = budget ? scenario.phaseAtStep(taken) : scenario.phaseFor(counted + 1);  // P5, A13
    const Maze& maze = phase.env.maze();
    if (sched.reset == TemperatureReset::Episode) t = sched.t0;  // A1
    int s = maze.start;
    int steps = 0, detections = 0;
    bool reached = false;
    const long long cap = budget ? std::min<long long>(sp.cap, sp.budgetSteps - taken) : sp.cap;  // P5
    while (steps < cap) {
      // P2 steps 1-15.
      std::array<double, kActions> qp{};                                                   // 1
      for (int b = 0; b < kActions; ++b) {
        qp[static_cast<std::size_t>(b)] = q.at(s, b);
        if (selectionBonus) qp[static_cast<std::size_t>(b)] += agent.recency.bonus(recency.value(s, b));  // X1
      }
      const double drawnAt = t;
      const std::span<const double, kActions> row(qp);
      const int a = agent.explore.rule == SelectionRule::Boltzmann
                        ? sampleBoltzmann(row, t, rng)                                     // 2, B1
                        : chooseEpsilonGreedy(row, agent.explore.epsilon, rng);            // 2, B3
      if (agent.recency.enabled) recency.choose(s, a);                                     // 3, X2
      t = nextTemperature(t, sched);                                                       // 4, B2
      steps += 1;                                                                          // 5
      const int moved = slipAction(a, sp.slip, rng);                                      // 6, E3
      const Transition tr = literalStep(maze, s, moved);                                   // 6, E2
      const double target = stepTarget(q, s, tr, sp.rewards, agent.gamma);                // 7, L2
      const double before = q.at(s, a);                                                    // 8
      const bool testNow = agent.detector.when == DetectWhen::Always || atFloor(t, sched); // 9
      const bool detected =
          agent.detector.enabled && detector.observe(QTable::pair(s, a), target, before, testNow);  // 10, D1-D4
      q.at(s, a) = blend(before, target, rate);                                            // 11, L3
      const double planningRate = rate;
      rate = nextRate(rate, agent.rate);                                                   // 12, L4
      if (detected) {                                                                      // 13, D5
        detections += 1;
        t = sched.t0;
        if (agent.detector.resetRate) rate = agent.rate.initial;
        if (agent.detector.clear == DetectClear::Pair) detector.clear(QTable::pair(s, a));
        else if (agent.detector.clear == DetectClear::All) detector.clearAll();
      }
      if (model) {                                                                         // 13a, K1-K3
        model->record(s, a, tr);
        plan(q, *model, agent, recency, sp.rewards, planningRate, rng);
      }
      if (trace) (*trace)({epoch, steps, s, a, tr.kind, drawnAt, target, detected});
      s = tr.next;                                                                         // 14
      if (tr.kind == StepKind::Goal) {                                                     // 15
        reached = true;
        break;
      }
    }
    taken += steps;
    if (agent.recency.enabled) recency.endEpoch();  // X3
    if (reached || sp.cappedCounts) counted += 1;   // A13
    const auto phaseIndex = static_cast<std::size_t>(&phase - scenario.phases.data());
    out.push_back({epoch, static_cast<int>(phaseIndex), steps, reached,
                   estimationError(q, phase.path, vstar[phaseIndex]), detections, t, rate});  // P3
  }
  return out;
}

}  // namespace twofacets
