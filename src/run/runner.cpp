#include "run/runner.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include "core/error.hpp"
#include "detect/detector.hpp"
#include "explore/boltzmann.hpp"
#include "explore/boltzmann_screen.hpp"
#include "explore/screen_cache.hpp"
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

namespace {

// What the epoch loop is specialised on, so that switched-off parts cost nothing per step:
// RBE, DAE and RB-DAE are the same loop with the recency bonus and/or the detector on.
enum class RecencyMode { Off, Global, State };
enum class DetectorMode { Off, Calibrated, AsPrinted };

void clockFreeRow(const Recency& recency, int s, const double* q, double weight, screen::D4& out) {
  std::array<double, kActions> z;
  recency.clockFree(s, q, weight, z.data());
  std::memcpy(&out, z.data(), sizeof out);
}

template <RecencyMode kRecency, DetectorMode kDetector, bool kTrace>
std::vector<EpochRecord> runSeedLoop(const Scenario& scenario, const AgentParams& agent, Rng& rng,
                                     const TraceSink* trace) {
  constexpr bool kUseRecency = kRecency != RecencyMode::Off;
  constexpr bool kUseDetector = kDetector != DetectorMode::Off;
  constexpr RecencyScope kScope = kRecency == RecencyMode::State ? RecencyScope::State : RecencyScope::Global;
  constexpr DetectorTest kTest = kDetector == DetectorMode::AsPrinted ? DetectorTest::AsPrinted : DetectorTest::Calibrated;

  const auto& sp = scenario.params;
  const int states = scenario.phases.front().env.states();
  std::vector<std::vector<double>> vstar;
  for (const auto& ph : scenario.phases) vstar.push_back(optimalValues(ph.env.maze(), sp.rewards, agent.gamma));

  QTable q = initialQ(states, agent.qInit, rng);  // L1
  std::optional<Recency> recency;
  if constexpr (kUseRecency) recency.emplace(states, agent.recency.scope, agent.recency.decay);
  std::optional<Detector> detector;
  if constexpr (kUseDetector) detector.emplace(q.q.size(), agent.detector);
  const auto& sched = agent.temperature;
  const double weight = agent.recency.weight;
  const bool testAlways = agent.detector.when == DetectWhen::Always;
  const double gamma = agent.gamma;
  const Rewards rewards = sp.rewards;
  double* const qv = q.q.data();
  const ExpFn exp = expKernel();  // B1's exp: std::exp's bits
  // B1 without the bonus: rows recur unchanged.
  BoltzmannMemo memo(kUseRecency ? 0 : states, kUseDetector ? exp : libmExp);
  // B1 with the global bonus: each state's row screened at the end of its visit, for the next.
  constexpr bool kAhead = kRecency == RecencyMode::Global;
  ScreenCache ahead(kAhead ? states : 0);
  double qAbsMax = 0;  // the largest |Q| in the table so far
  if constexpr (kAhead)
    for (double v : q.q) qAbsMax = std::max(qAbsMax, std::fabs(v));
  double bonusBound = 0;  // |w| (max d + 2 cap) for this epoch
  [[maybe_unused]] ScreenScaleOf scaleOf;

  double t = sched.t0;
  double rate = agent.rate.initial;
  std::vector<EpochRecord> out;
  out.reserve(static_cast<std::size_t>(sp.epochs));
  int counted = 0;  // epochs that advance the maze schedule (A13)
  double uNext = uniform01(rng);  // B1's draw for the first step
  for (int epoch = 1; epoch <= sp.epochs; ++epoch) {
    const MazePhase& phase = scenario.phaseFor(counted + 1);
    const Environment& env = phase.env;
    if (sched.reset == TemperatureReset::Episode) t = sched.t0;  // A1
    int s = env.start();
    int steps = 0, detections = 0;
    if constexpr (kAhead) bonusBound = std::fabs(weight) * (recency->maxDecayed() + 2.0 * sp.cap);
    bool reached = false;
    while (steps < sp.cap) {
      // R2: this step's uniform was drawn during the previous step and the next one is drawn
      // now, ahead of the choice it feeds: the same draws in the same order (the run's last draw
      // is never used), ready when a mispredicted choice is replayed.
      const double uniform = uNext;
      uNext = uniform01(rng);
      const double* row = qv + QTable::pair(s, 0);
      // B1 on Q' = Q + w R (X1), then X2 and B2: Fig. 7 steps 6-7.
      int a;
      [[maybe_unused]] screen::D4 z;  // kAhead: the row of s, clock-free, if haveZ
      [[maybe_unused]] bool haveZ = false;
      if constexpr (kUseRecency) {
        a = -1;
        bool screened = false;  // a screen ran; if it deferred, only the literal code can decide
        if constexpr (kAhead) {
          if (const ScreenCache::Row* kept = ahead.find(s, epoch, t)) {
            z = kept->z;
            haveZ = true;
            screened = true;
            a = screenChoose(kept->cum, uniform);                        // B1, screened ahead
          } else if (atFloor(t, sched)) {  // the row will be kept at the end of this visit
            clockFreeRow(*recency, s, row, weight, z);
            haveZ = true;
            const double scale = scaleOf(t);
            if (screenAheadSafe(qAbsMax, bonusBound, scale)) {  // B1, screened now, clock-free
              screen::F4 cum;
              screenRow(z, scale, cum);
              screened = true;
              a = screenChoose(cum, uniform);
            }
          }
        }
        if (a < 0) [[unlikely]] {
          std::array<double, kActions> qp;
          recency->template addBonus<kScope>(s, row, weight, qp.data());  // X1
          if (!screened) a = screenedBoltzmann(qp.data(), t, uniform);   // B1, screened now
          if (a < 0) {
            const BoltzmannRow w = boltzmannRowFast(qp.data(), t, exp);
            a = chooseBoltzmannFromU(w, uniform * w.sum);                // B1, literal
          }
        }
        recency->template chooseCurrent<kScope>(s, a);                   // X2
      } else {
        a = memo.choose(s, row, t, uniform);  // B1
      }
      const double drawnAt = t;
      t = nextTemperature(t, sched);  // B2
      ++steps;
      // E2, L2-L3: Fig. 7 step 8.
      const Transition tr = env.step(s, a);                               // E2
      const double target = stepTargetFast(qv, tr, rewards, gamma);       // L2
      double& qa = qv[QTable::pair(s, a)];
      const double before = qa;
      bool detected = false;
      if constexpr (kUseDetector) {
        // D1: Fig. 7 steps 8-12; the test runs on this step's temperature after its decrease.
        const bool testNow = testAlways || atFloor(t, sched);
        detected = detector->template observeAs<kTest>(QTable::pair(s, a), target, before, testNow);
      }
      qa = blend(before, target, rate);  // L3
      rate = nextRate(rate, agent.rate);  // L4
      if constexpr (kUseDetector) {
        if (detected) [[unlikely]] {  // D5
          ++detections;
          t = sched.t0;
          if (agent.detector.resetRate) rate = agent.rate.initial;
          if (agent.detector.clear == DetectClear::Pair) detector->clear(QTable::pair(s, a));
          else if (agent.detector.clear == DetectClear::All) detector->clearAll();
        }
      }
      if constexpr (kAhead) {
        // The row of s is final for this visit (only Q(s, a) and the chosen pair's recency
        // changed): screen it for the next visit, if that can use it (the same temperature:
        // only at the floor is the next visit's T known now).
        qAbsMax = std::max(qAbsMax, std::fabs(qa));
        const double scale = scaleOf(t);
        if (atFloor(t, sched) && screenAheadSafe(qAbsMax, bonusBound, scale)) {
          if (haveZ) setLane(z, a, qa - weight * recency->clock());  // X2 set d = 0, stamp = clock
          else clockFreeRow(*recency, s, qv + QTable::pair(s, 0), weight, z);  // T just reached the floor
          screen::F4 cum;
          screenRow(z, scale, cum);
          ahead.keep(s, epoch, t, z, cum);
        } else {
          ahead.forget(s);
        }
      }
      if constexpr (kTrace) (*trace)({epoch, steps, s, a, tr.kind, drawnAt, target, detected});
      s = tr.next;
      if (tr.kind == StepKind::Goal) {
        reached = true;
        break;
      }
    }
    if constexpr (kUseRecency) recency->endEpoch();  // X3
    if (reached || sp.cappedCounts) ++counted;
    const auto phaseIndex = static_cast<std::size_t>(&phase - scenario.phases.data());
    out.push_back({epoch, static_cast<int>(phaseIndex), steps, reached,
                   estimationError(q, phase.path, vstar[phaseIndex]), detections, t, rate});
  }
  return out;
}

template <RecencyMode kRecency, DetectorMode kDetector>
std::vector<EpochRecord> withTrace(const Scenario& scenario, const AgentParams& agent, Rng& rng,
                                   const TraceSink* trace) {
  if (trace != nullptr) return runSeedLoop<kRecency, kDetector, true>(scenario, agent, rng, trace);
  return runSeedLoop<kRecency, kDetector, false>(scenario, agent, rng, nullptr);
}

template <RecencyMode kRecency>
std::vector<EpochRecord> withDetector(const Scenario& scenario, const AgentParams& agent, Rng& rng,
                                      const TraceSink* trace) {
  if (!agent.detector.enabled) return withTrace<kRecency, DetectorMode::Off>(scenario, agent, rng, trace);
  if (agent.detector.test == DetectorTest::AsPrinted)
    return withTrace<kRecency, DetectorMode::AsPrinted>(scenario, agent, rng, trace);
  return withTrace<kRecency, DetectorMode::Calibrated>(scenario, agent, rng, trace);
}

}  // namespace

std::vector<EpochRecord> runSeed(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                 const TraceSink* trace) {
  if (!agent.recency.enabled) return withDetector<RecencyMode::Off>(scenario, agent, rng, trace);
  if (agent.recency.scope == RecencyScope::State) return withDetector<RecencyMode::State>(scenario, agent, rng, trace);
  return withDetector<RecencyMode::Global>(scenario, agent, rng, trace);
}

}  // namespace twofacets
