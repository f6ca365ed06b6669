#pragma once
// P1-P3 (spec/algorithms.md): one seed's run as a sequence of steps. The loop that composes the
// pieces (the learner, the exploration rule, the detector, the environment) is specialised on
// which of them are switched on, so that a switched-off part costs nothing per step: RBE, DAE
// and RB-DAE are the same loop with the recency bonus and/or the detector on.
//
// A run is an object that advances one step at a time: what changes every step is a StepState
// the caller keeps as a local, the tables and what changes once an epoch are members, and the
// epoch's end is a separate function out of the step's line (docs/performance.md, "The design").
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>
#include <vector>

#include "detect/detector.hpp"
#include "env/slip.hpp"
#include "explore/boltzmann.hpp"
#include "explore/boltzmann_screen.hpp"
#include "explore/recency.hpp"
#include "explore/screen_cache.hpp"
#include "learn/q_table.hpp"
#include "learn/q_update.hpp"
#include "learn/temperature.hpp"
#include "run/runner.hpp"

namespace twofacets::loop {

enum class RecencyMode { Off, Global, State };
enum class DetectorMode { Off, Calibrated, AsPrinted };

inline void clockFreeRow(const Recency& recency, int s, const double* q, double weight, screen::D4& out) {
  std::array<double, kActions> z;
  recency.clockFree(s, q, weight, z.data());
  std::memcpy(&out, z.data(), sizeof out);
}

// What every step reads and changes, kept by the caller as a local so that the compiler can
// hold it in registers (a member would be reloaded after every store through the tables'
// pointers). The first seven are the run's constants, copied here for the same reason.
struct StepState {
  TemperatureSchedule sched;  // B2
  LearningRate rateRule;      // L4
  int cap;                    // steps per epoch at most
  Rewards rewards;
  double gamma;
  double weight;    // X1's w
  bool testAlways;  // A11
  int epoch;       // 1-based; > epochs when the run is over
  int s;           // the current state
  int steps;       // actions taken in this epoch
  int detections;  // in this epoch
  double t;        // B2
  double rate;     // L4
  double uNext;    // R2: the next step's uniform, drawn one step ahead
  double slip;     // E3's p (0: the maze does not slip and nothing is drawn for it)
  double qAbsMax;  // the largest |Q| in the table so far (screening ahead)
  double bonusBound;  // |w| (max d + 2 cap) for this epoch (screening ahead)
  const MazePhase* phase;
  Rng rng;  // R1: the seed's stream
};

struct NoProbe {};  // Y3's probe in a build without the trace: nothing

template <RecencyMode kRecency, DetectorMode kDetector, bool kTrace>
class SeedLoop {
  static constexpr bool kUseRecency = kRecency != RecencyMode::Off;
  static constexpr bool kUseDetector = kDetector != DetectorMode::Off;
  static constexpr RecencyScope kScope = kRecency == RecencyMode::State ? RecencyScope::State : RecencyScope::Global;
  static constexpr DetectorTest kTest = kDetector == DetectorMode::AsPrinted ? DetectorTest::AsPrinted : DetectorTest::Calibrated;
  // B1 with the global bonus: each state's row screened at the end of its visit, for the next.
  static constexpr bool kAhead = kRecency == RecencyMode::Global;

 public:
  SeedLoop(const Scenario& scenario, const AgentParams& agent, Rng rng, const TraceSink* trace)
      : scenario_(scenario),
        agent_(agent),
        sp_(scenario.params),
        sched_(agent.temperature),
        rng_(rng),
        trace_(trace),
        q_(initialQ(scenario.phases.front().env.states(), agent.qInit, rng_)),  // L1
        memo_(kUseRecency ? 0 : scenario.phases.front().env.states()),
        ahead_(kAhead ? scenario.phases.front().env.states() : 0) {
    for (const auto& ph : scenario.phases) vstar_.push_back(phaseOptimalValues(ph, sp_, agent.gamma));  // M3, M3a
    const int states = scenario.phases.front().env.states();
    if constexpr (kUseRecency) recency_.emplace(states, agent.recency.scope, agent.recency.decay);
    if constexpr (kUseDetector) detector_.emplace(q_.q.size(), agent.detector);
    out_.reserve(static_cast<std::size_t>(sp_.epochs));
  }

  StepState start() {
    StepState h{};
    h.sched = sched_;
    h.rateRule = agent_.rate;
    h.cap = sp_.cap;
    h.rewards = sp_.rewards;
    h.gamma = agent_.gamma;
    h.weight = agent_.recency.weight;
    h.testAlways = agent_.detector.when == DetectWhen::Always;
    h.slip = sp_.slip;
    h.epoch = 1;
    h.t = sched_.t0;
    h.rate = agent_.rate.initial;
    if constexpr (kAhead)
      for (double v : q_.q) h.qAbsMax = std::max(h.qAbsMax, std::fabs(v));
    h.rng = rng_;
    h.uNext = uniform01(h.rng);  // B1's draw for the first step
    beginEpoch(h);
    return h;
  }
  bool done(const StepState& h) const { return h.epoch > sp_.epochs; }
  // Y3: trace builds only (kTrace); `c` sees every choice.
  void probeChoices(const ChoiceSink* c) requires kTrace { choice_ = c; }
  std::vector<EpochRecord> take() { return std::move(out_); }

  // One step of the current epoch (Fig. 7 steps 6-12); ends the epoch at the goal or the cap,
  // and then returns true.
  [[nodiscard, gnu::always_inline]] bool step(StepState& h) {
    const int s = h.s;
    double t = h.t;
    // R2: this step's uniform was drawn during the previous step and the next one is drawn
    // now, ahead of the choice it feeds: the same draws in the same order (the run's last draw
    // is never used), ready when a mispredicted choice is replayed. In a slippery maze E3's
    // draws come between this step's choice and the next one's, so the next uniform is drawn
    // after them (below).
    const double uniform = h.uNext;
    const bool slippery = h.slip > 0;
    if (!slippery) h.uNext = uniform01(h.rng);
    double* const qv = q_.q.data();
    const double weight = h.weight;
    const double* row = qv + QTable::pair(s, 0);
    // Y3: the mechanism probe's view of the choice (trace builds only; the Q row and Q' as B1
    // sees them, before X2 and the update).
    [[maybe_unused]] std::conditional_t<kTrace, ChoiceProbe, NoProbe> probe;
    if constexpr (kTrace) {
      if (choice_ != nullptr) {
        probe = {h.epoch, s, -1, t, atFloor(t, h.sched), {}, {}, &h.phase->env};
        std::memcpy(probe.q.data(), row, sizeof probe.q);
        if constexpr (kUseRecency) recency_->template addBonus<kScope>(s, row, weight, probe.drawn.data());
        else probe.drawn = probe.q;
      }
    }
    // B1 on Q' = Q + w R (X1), then X2 and B2: Fig. 7 steps 6-7.
    int a;
    [[maybe_unused]] screen::D4 z;  // kAhead: the row of s, clock-free, if haveZ
    [[maybe_unused]] bool haveZ = false;
    if constexpr (kUseRecency) {
      a = -1;
      bool screened = false;  // a screen ran; if it deferred, only the literal code can decide
      if constexpr (kAhead) {
        if (const ScreenCache::Row* kept = ahead_.find(s, h.epoch, t)) {
          z = kept->z;
          haveZ = true;
          screened = true;
          a = screenChoose<ScreenPick::Computed>(kept->cum, uniform);  // B1, screened ahead
        } else if (atFloor(t, h.sched)) {  // the row will be kept at the end of this visit
          clockFreeRow(*recency_, s, row, weight, z);
          haveZ = true;
          const double scale = scaleOf_(t);
          if (screenAheadSafe(h.qAbsMax, h.bonusBound, scale)) {  // B1, screened now, clock-free
            screen::F4 cum;
            screenRow(z, scale, cum);
            screened = true;
            a = screenChoose(cum, uniform);
          }
        }
      }
      if (a < 0) [[unlikely]] {
        std::array<double, kActions> qp;
        recency_->template addBonus<kScope>(s, row, weight, qp.data());  // X1
        if (!screened) a = screenedBoltzmann<ScreenPick::Computed>(qp.data(), t, uniform);  // B1, screened now
        if (a < 0) {
          const BoltzmannRow w = boltzmannRowFast(qp.data(), t);
          a = chooseBoltzmannFromU(w, uniform * w.sum);                 // B1, literal
        }
      }
      recency_->template chooseCurrent<kScope>(s, a);                    // X2
    } else {
      a = memo_.choose(s, row, t, uniform);  // B1
    }
    if constexpr (kTrace) {
      if (choice_ != nullptr) {
        probe.action = a;
        (*choice_)(probe);
      }
    }
    [[maybe_unused]] const double drawnAt = t;
    t = nextTemperature(t, h.sched);  // B2
    ++h.steps;
    // E2, L2-L3: Fig. 7 step 8.
    int moved = a;
    if (slippery) [[unlikely]] {
      moved = slipAction(a, h.slip, h.rng);  // E3
      h.uNext = uniform01(h.rng);
    }
    const Transition tr = h.phase->env.step(s, moved);                         // E2
    const double target = stepTargetFast(qv, tr, h.rewards, h.gamma);  // L2
    double& qa = qv[QTable::pair(s, a)];
    const double before = qa;
    bool detected = false;
    if constexpr (kUseDetector) {
      // D1: Fig. 7 steps 8-12; the test runs on this step's temperature after its decrease.
      const bool testNow = h.testAlways || atFloor(t, h.sched);
      detected = detector_->template observeAs<kTest>(QTable::pair(s, a), target, before, testNow);
    }
    qa = blend(before, target, h.rate);     // L3
    h.rate = nextRate(h.rate, h.rateRule);  // L4
    if constexpr (kUseDetector) {
      if (detected) [[unlikely]] {  // D5
        ++h.detections;
        t = h.sched.t0;
        if (agent_.detector.resetRate) h.rate = agent_.rate.initial;
        if (agent_.detector.clear == DetectClear::Pair) detector_->clear(QTable::pair(s, a));
        else if (agent_.detector.clear == DetectClear::All) detector_->clearAll();
      }
    }
    if constexpr (kAhead) {
      // The row of s is final for this visit (only Q(s, a) and the chosen pair's recency
      // changed): screen it for the next visit, if that can use it (the same temperature:
      // only at the floor is the next visit's T known now).
      h.qAbsMax = std::max(h.qAbsMax, std::fabs(qa));
      double scale;  // only at the floor: in a decay it would be a division a step for nothing
      if (atFloor(t, h.sched) && screenAheadSafe(h.qAbsMax, h.bonusBound, scale = scaleOf_(t))) {
        if (haveZ) setLane(z, a, qa - weight * recency_->clock());  // X2 set d = 0, stamp = clock
        else clockFreeRow(*recency_, s, qv + QTable::pair(s, 0), weight, z);  // T just reached the floor
        screen::F4 cum;
        screenRow(z, scale, cum);
        ahead_.keep(s, h.epoch, t, z, cum);
      } else {
        ahead_.forget(s);
      }
    }
    h.t = t;
    if constexpr (kTrace) {
      if (trace_ != nullptr) (*trace_)({h.epoch, h.steps, s, a, tr.kind, drawnAt, target, detected});
    }
    h.s = tr.next;
    const bool reached = tr.kind == StepKind::Goal;
    if (reached || h.steps >= h.cap) [[unlikely]] {
      h = endEpoch(h, reached);
      return true;
    }
    return false;
  }

 private:
  void beginEpoch(StepState& h) {
    h.phase = &scenario_.phaseFor(counted_ + 1);
    if (sched_.reset == TemperatureReset::Episode) h.t = sched_.t0;  // A1
    h.s = h.phase->env.start();
    h.steps = 0;
    h.detections = 0;
    if constexpr (kAhead) h.bonusBound = std::fabs(h.weight) * (recency_->maxDecayed() + 2.0 * sp_.cap);
  }

  // Takes and returns the state by value: a reference would let the address of the caller's
  // local escape, and the step would then keep it in memory.
  [[gnu::noinline]] StepState endEpoch(StepState h, bool reached) {
    if constexpr (kUseRecency) recency_->endEpoch();  // X3
    if (reached || sp_.cappedCounts) ++counted_;
    const auto phaseIndex = static_cast<std::size_t>(h.phase - scenario_.phases.data());
    out_.push_back({h.epoch, static_cast<int>(phaseIndex), h.steps, reached,
                    estimationError(q_, h.phase->path, vstar_[phaseIndex]), h.detections, h.t, h.rate});
    if (++h.epoch <= sp_.epochs) beginEpoch(h);
    return h;
  }

  const Scenario& scenario_;
  const AgentParams& agent_;
  const ScenarioParams& sp_;
  const TemperatureSchedule& sched_;
  Rng rng_;  // L1's draws; start() hands it to the StepState
  const TraceSink* trace_;
  // Y3, trace builds only: without the trace the loop's layout is the one it had before.
  [[no_unique_address]] std::conditional_t<kTrace, const ChoiceSink*, NoProbe> choice_{};
  std::vector<std::vector<double>> vstar_;
  QTable q_;
  std::optional<Recency> recency_;
  std::optional<Detector> detector_;
  BoltzmannMemo memo_;  // B1 without the bonus: rows recur unchanged
  ScreenCache ahead_;
  ScreenScaleOf scaleOf_;
  std::vector<EpochRecord> out_;
  int counted_ = 0;  // epochs that advance the maze schedule (A13)
};

}  // namespace twofacets::loop
