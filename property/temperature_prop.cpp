// B2 (learn/temperature.hpp) and D5: the temperature schedule, alone and inside the runner.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>
#include <vector>

#include "config/spec.hpp"
#include "generators.hpp"
#include "learn/temperature.hpp"
#include "io/number.hpp"
#include "run/runner.hpp"

namespace twofacets {
namespace {

using prop::genLogUniform;
using prop::genReal;

rc::Gen<TemperatureSchedule> genSchedule() {
  return rc::gen::map(
      rc::gen::tuple(genLogUniform(1e-2, 1e3), genReal(0.01, 1.0), genReal(0.0, 1.0),
                     rc::gen::element(TemperatureReset::Run, TemperatureReset::Episode)),
      [](const std::tuple<double, double, double, TemperatureReset>& t) {
        const auto& [t0, decay, floorShare, reset] = t;
        // floor in (0, t0]: a share of t0, kept away from 0
        return TemperatureSchedule{t0, decay, std::max(1e-3 * t0, floorShare * t0), reset};
      });
}

// A small DAE or RB-DAE run whose traces the temperature properties read: the spec's scenario
// and preset with a random schedule and a detector that fires often enough to matter.
struct TracedRun {
  TemperatureSchedule schedule;
  DetectWhen when;
  std::vector<StepTrace> steps;
};

TracedRun tracedRun() {
  const std::string preset = *rc::gen::element<std::string>("dae", "rbdae");
  const std::string scenario = *rc::gen::element<std::string>("S1", "S2");
  const TemperatureSchedule sched = *genSchedule();
  const double alpha = *rc::gen::element(0.01, 0.05, 0.2, 0.5);
  const int window = *rc::gen::inRange(1, 6);
  const std::string when = *rc::gen::element<std::string>("floor", "always");
  const auto seed = *prop::genUniform<std::uint64_t>(0, 1000000);
  const RunConfig c = resolveRun(
      TWOFACETS_SPEC_DIR, scenario, preset,
      {"epoch.count=12", "epoch.cap=300", "maze.change_epoch=7", "temperature.t0=" + formatDouble(sched.t0),
       "temperature.decay=" + formatDouble(sched.decay), "temperature.floor=" + formatDouble(sched.floor),
       std::string("temperature.reset=") + (sched.reset == TemperatureReset::Run ? "run" : "episode"),
       "detector.alpha=" + formatDouble(alpha), "detector.window=" + std::to_string(window),
       "detector.when=" + when});
  const Scenario s = buildScenario(c.scenario);
  TracedRun out{c.agent.temperature, c.agent.detector.when, {}};
  const TraceSink sink = [&out](const StepTrace& st) { out.steps.push_back(st); };
  runSeed(s, c.agent, makeStream(c.rootSeed, s.params.name, c.agent.name, seed), &sink);
  return out;
}

}  // namespace

RC_GTEST_PROP(TemperatureSchedule, ItDecaysByTheFactorAndNeverGoesBelowTheFloor, ()) {
  const TemperatureSchedule s = *genSchedule();
  double t = s.t0;
  for (int step = 0; step < 2000; ++step) {
    const double next = nextTemperature(t, s);
    RC_ASSERT(next >= s.floor);
    RC_ASSERT(next <= t);
    if (t * s.decay >= s.floor) RC_ASSERT(next == t * s.decay);
    else RC_ASSERT(next == s.floor);
    RC_ASSERT(atFloor(next, s) == (next <= s.floor));
    t = next;
  }
  // 2000 decays by at most 0.99 take any t0 <= 1e3 to its floor >= 1e-5.
  if (s.decay <= 0.99) RC_ASSERT(t == s.floor);
}

RC_GTEST_PROP(TemperatureSchedule, InARunEachStepsTemperatureIsTheDecayedOneOrT0AfterADetection, ()) {
  // Trace temperatures are those an action was drawn at. The next step's is t0 after a
  // detection (and at an epoch start under reset = episode), else the previous one decayed.
  const TracedRun run = tracedRun();
  RC_ASSERT(!run.steps.empty());
  RC_ASSERT(run.steps.front().temperature == run.schedule.t0);
  int detections = 0;
  for (std::size_t i = 1; i < run.steps.size(); ++i) {
    const StepTrace& prev = run.steps[i - 1];
    const StepTrace& cur = run.steps[i];
    if (prev.detected) {
      ++detections;
      // With when = floor the test ran only at the floor (after this step's decrease).
      if (run.when == DetectWhen::Floor) RC_ASSERT(atFloor(nextTemperature(prev.temperature, run.schedule), run.schedule));
    }
    if (prev.detected || (run.schedule.reset == TemperatureReset::Episode && cur.step == 1))
      RC_ASSERT(cur.temperature == run.schedule.t0);
    else
      RC_ASSERT(cur.temperature == nextTemperature(prev.temperature, run.schedule));
  }
  RC_CLASSIFY(detections > 0, "with detections");
}

TEST(TemperatureSchedule, TheSpecDaeOnS1DetectsChangesSoTheResetIsExercised) {
  // The trace property above is only as strong as the detections it sees: the paper's DAE
  // must detect at least once in a few short runs.
  const RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, "S1", "dae", {"epoch.count=20", "epoch.cap=200", "maze.change_epoch=11"});
  const Scenario s = buildScenario(c.scenario);
  int detections = 0;
  for (std::uint64_t seed = 0; seed < 5; ++seed)
    for (const auto& e : runSeed(s, c.agent, makeStream(c.rootSeed, s.params.name, c.agent.name, seed)))
      detections += e.detections;
  EXPECT_GT(detections, 0);
}

}  // namespace twofacets
