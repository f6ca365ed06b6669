// Issue 14's learners and protocol as compositions (spec/algorithms.md B3, K1-K3, P5, O9):
// - K3's last paragraph: dynaq with planning.steps = 0 is egreedy_q exactly, and dynaq_plus with
//   kappa 0 and untried off is dynaq exactly (the bonus adds +0.0); so is action_bonus with
//   kappa 0 (its selection bonus adds +0.0 too);
// - the paper's six presets with the new keys set to values they do not use (P5: inert) give
//   their records unchanged, still take the fast loop, and equal runSeedReference;
// - P5: under the time-step budget a seed's epochs sum to the budget, only the last one is cut
//   off, and the maze changes at the first epoch boundary with at least change_after steps;
// - O9: the rows of stepsCsvLines are the records' goals counted step by step.
// "Exactly" is bit for bit: every field of every trace step and every record.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "config/spec.hpp"
#include "generators.hpp"
#include "run/reference_runner.hpp"
#include "run/runner.hpp"
#include "run/steps_output.hpp"
#include "run/sweep.hpp"

namespace twofacets {
namespace {

struct Loaded {
  RunConfig config;
  Scenario scenario;
  Loaded(const std::string& sc, const std::string& preset, const std::vector<std::string>& sets)
      : config(resolveRun(TWOFACETS_SPEC_DIR, sc, preset, sets)), scenario(buildScenario(config.scenario)) {}
};

// The shortest decimal that reads back as v, so that a --set gives exactly the generated value.
std::string decimal(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool sameRecord(const EpochRecord& a, const EpochRecord& b) {
  return a.epoch == b.epoch && a.phase == b.phase && a.steps == b.steps && a.reachedGoal == b.reachedGoal &&
         sameBits(a.estimationError, b.estimationError) && a.detections == b.detections &&
         sameBits(a.temperature, b.temperature) && sameBits(a.learningRate, b.learningRate);
}
bool sameStep(const StepTrace& a, const StepTrace& b) {
  return a.epoch == b.epoch && a.step == b.step && a.state == b.state && a.action == b.action && a.kind == b.kind &&
         sameBits(a.temperature, b.temperature) && sameBits(a.target, b.target) && a.detected == b.detected;
}
template <class T, class Eq>
bool sameAll(const std::vector<T>& a, const std::vector<T>& b, Eq eq) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!eq(a[i], b[i])) return false;
  return true;
}

struct Run {
  std::vector<EpochRecord> records;
  std::vector<StepTrace> steps;
};
using Runner = std::vector<EpochRecord> (*)(const Scenario&, const AgentParams&, Rng, const TraceSink*);
Run traced(const Loaded& s, const Rng& rng, Runner runner = &runSeed) {
  Run out;
  const TraceSink sink = [&out](const StepTrace& t) { out.steps.push_back(t); };
  out.records = runner(s.scenario, s.config.agent, rng, &sink);
  return out;
}

// Runs a and b from the same stream; true when their traces and records are identical.
bool identical(const Loaded& a, const Loaded& b, const Rng& rng) {
  const Run x = traced(a, rng), y = traced(b, rng);
  return !x.steps.empty() && sameAll(x.records, y.records, sameRecord) && sameAll(x.steps, y.steps, sameStep);
}

// S1 and S2 shortened to 30 epochs of at most 500 steps, the maze changing at 16; the textbook's
// scenarios whole.
std::vector<std::string> protocol(const std::string& sc) {
  if (sc == "S1" || sc == "S2") return {"epoch.count=30", "epoch.cap=500", "maze.change_epoch=16"};
  return {};
}

rc::Gen<std::string> genScenario() { return rc::gen::element<std::string>("S1", "S2", "blocking", "shortcut"); }
Rng genRng() {
  const auto root = *prop::genUniform<std::uint64_t>(0, std::uint64_t{1} << 40);
  const auto seed = *prop::genUniform<std::uint64_t>(0, std::uint64_t{1} << 30);
  return makeStream(root, "textbook_prop", "same-stream", seed);
}

// Random epsilon and gamma (and, when asked, planning steps) for the textbook's agents.
std::vector<std::string> genReadings(const std::string& sc, bool planningSteps) {
  std::vector<std::string> sets = protocol(sc);
  sets.push_back("explore.epsilon=" + decimal(*prop::genReal(0, 1)));
  sets.push_back("learning.gamma=" + decimal(*prop::genReal(0, 0.999)));
  if (planningSteps) sets.push_back("planning.steps=" + std::to_string(*prop::genUniform(0, 21)));
  return sets;
}

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

RC_GTEST_PROP(Textbook, DynaQWithNoPlanningStepsIsEpsilonGreedyQLearningExactly, ()) {
  const std::string sc = *genScenario();
  const auto sets = genReadings(sc, false);
  RC_TAG(sc);
  const Loaded q(sc, "egreedy_q", sets), dyna(sc, "dynaq", plus(sets, {"planning.steps=0"}));
  RC_ASSERT(dyna.config.agent.planning.enabled);
  RC_ASSERT(identical(q, dyna, genRng()));
}

RC_GTEST_PROP(Textbook, DynaQPlusWithKappaZeroAndNoUntriedActionsIsDynaQExactly, ()) {
  const std::string sc = *genScenario();
  const auto sets = genReadings(sc, true);
  RC_TAG(sc);
  const Loaded dyna(sc, "dynaq", sets), dynaPlus(sc, "dynaq_plus", plus(sets, {"recency.kappa=0", "planning.untried=false"}));
  RC_ASSERT(dynaPlus.config.agent.recency.enabled && dynaPlus.config.agent.recency.inPlanning);  // still consulted
  RC_ASSERT(identical(dyna, dynaPlus, genRng()));
}

RC_GTEST_PROP(Textbook, TheActionOnlyBonusWithKappaZeroIsDynaQExactly, ()) {
  const std::string sc = *genScenario();
  const auto sets = genReadings(sc, true);
  RC_TAG(sc);
  const Loaded dyna(sc, "dynaq", sets), bonus(sc, "action_bonus", plus(sets, {"recency.kappa=0"}));
  RC_ASSERT(bonus.config.agent.recency.enabled && bonus.config.agent.recency.inSelection);
  RC_ASSERT(identical(dyna, bonus, genRng()));
}

// The contrast that keeps the two properties above from passing vacuously: with a bonus the
// runs differ (on the blocking maze, seeds 0-9, Dyna-Q+ at the scenario's kappa and 10 times it).
TEST(Textbook, DynaQPlusWithItsKappaOrItsUntriedActionsIsNotDynaQ) {
  const Loaded dyna("blocking", "dynaq", {});
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"planning.untried=false"}, {"recency.kappa=0", "planning.untried=true"},
        {"recency.kappa=1e-3", "planning.untried=false"}}) {
    const Loaded other("blocking", "dynaq_plus", sets);
    int differ = 0;
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const Rng rng = makeStream(1, "textbook_prop", "contrast", seed);
      differ += sameAll(traced(dyna, rng).steps, traced(other, rng).steps, sameStep) ? 0 : 1;
    }
    EXPECT_EQ(differ, 10) << sets.front() << " " << sets.back();
  }
}

// P5 "a key a preset does not use is inert there", and the paper's protocol untouched: each of
// the paper's presets, with the new keys at values it does not use, gives its records bit for
// bit, still takes the fast loop, and runSeedReference gives the same.
RC_GTEST_PROP(Textbook, ThePaperPresetsIgnoreTheNewKeysAndMatchTheLiteralComposition, ()) {
  const std::string sc = *rc::gen::element<std::string>("S1", "S2");
  const std::string preset = *rc::gen::element<std::string>("q_tmin0.05", "q_tmin1.5", "q_tmin2", "rbe", "dae", "rbdae");
  RC_TAG(sc, preset);
  const std::vector<std::string> shortened{"epoch.count=20", "epoch.cap=200", "maze.change_epoch=11"};
  const Loaded plain(sc, preset, shortened);
  const Loaded inert(sc, preset,
                    plus(shortened, {"explore.epsilon=" + decimal(*prop::genReal(0, 1)),
                                     "planning.steps=" + std::to_string(*prop::genUniform(0, 100)),
                                     "planning.untried=" + std::string(*rc::gen::arbitrary<bool>() ? "true" : "false"),
                                     "recency.kappa=" + decimal(*prop::genReal(0, 10)),
                                     "recency.in_planning=false", "explore.rule=boltzmann", "planning.enabled=false",
                                     "recency.shape=linear", "recency.in_selection=true", "budget.steps=0",
                                     // (above 0 it is refused without a budget: issue 23, P5)
                                     "budget.change_after=0"}));
  RC_ASSERT(!needsComposedLoop(inert.config.agent, inert.config.scenario));
  const Rng rng = genRng();
  const Run fast = traced(plain, rng);
  RC_ASSERT(identical(plain, inert, rng));
  const Run literal = traced(inert, rng, &runSeedReference);
  RC_ASSERT(sameAll(fast.records, literal.records, sameRecord));
  RC_ASSERT(sameAll(fast.steps, literal.steps, sameStep));
}

// P5 on the textbook's scenarios, every preset (the paper's run there too), a random budget and
// change point and sometimes an epoch cap below the budget.
RC_GTEST_PROP(Textbook, UnderTheBudgetEpochsFillItAndTheMazeChangesAtTheFirstBoundaryPastChangeAfter, ()) {
  const std::string sc = *rc::gen::element<std::string>("blocking", "shortcut");
  const std::string preset = *rc::gen::element<std::string>("egreedy_q", "dynaq", "dynaq_plus", "action_bonus",
                                                            "q_tmin0.05", "rbe", "dae", "rbdae");
  const long long budget = *prop::genUniform<long long>(1, sc == "blocking" ? 3001 : 6001);
  const long long changeAfter = *prop::genUniform<long long>(0, budget + 1);
  const bool capped = *rc::gen::arbitrary<bool>();
  const long long cap = capped ? *prop::genUniform<long long>(1, 400) : budget;
  RC_TAG(sc, preset, capped);
  const Loaded s(sc, preset,
                {"budget.steps=" + std::to_string(budget), "budget.change_after=" + std::to_string(changeAfter),
                 "epoch.cap=" + std::to_string(cap), "planning.steps=5"});
  RC_ASSERT(s.scenario.phases.size() == 2u);
  const Rng rng = genRng();
  const auto records = runSeed(s.scenario, s.config.agent, rng);
  RC_ASSERT(!records.empty());
  long long taken = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const EpochRecord& e = records[i];
    const bool last = i + 1 == records.size();
    RC_ASSERT(e.epoch == static_cast<int>(i) + 1);
    RC_ASSERT(e.steps >= 1);
    RC_ASSERT(e.phase == (taken >= changeAfter ? 1 : 0));  // the maze in force from the epoch's start
    if (!last) RC_ASSERT(e.reachedGoal || e.steps == cap);  // only the budget's last epoch is cut off
    else RC_ASSERT(e.reachedGoal || e.steps == std::min(cap, budget - taken));
    taken += e.steps;
  }
  RC_ASSERT(taken == budget);
  // runSeedReference is what runSeed runs here: the same records.
  RC_ASSERT(sameAll(records, runSeedReference(s.scenario, s.config.agent, rng), sameRecord));
}

// O9: one row per time step 1..B, in order, and cumulative_reward the goals of the records whose
// last step is at or before the row's step, recounted here from the records.
RC_GTEST_PROP(Textbook, StepsCsvRowsAreTheRecordsGoalsCountedStepByStep, ()) {
  const std::string sc = *rc::gen::element<std::string>("blocking", "shortcut");
  const std::string preset = *rc::gen::element<std::string>("egreedy_q", "dynaq", "dynaq_plus", "action_bonus", "rbe");
  const long long budget = *prop::genUniform<long long>(1, 2001);
  RC_TAG(sc, preset);
  const Loaded s(sc, preset, {"budget.steps=" + std::to_string(budget), "budget.change_after=" + std::to_string(budget / 2)});
  const auto seed = *prop::genUniform<std::uint64_t>(0, std::uint64_t{1} << 30);
  const SeedResult r{seed, runSeed(s.scenario, s.config.agent, genRng())};
  std::vector<long long> goalAt;  // the step that entered the goal, per goal
  long long end = 0;
  for (const auto& e : r.epochs) {
    end += e.steps;
    if (e.reachedGoal) goalAt.push_back(end);
  }
  const std::string text = stepsCsvLines(s.scenario, s.config.agent, r);
  const std::string prefix = sc + "," + preset + "," + std::to_string(seed) + ",";
  std::size_t at = 0, goals = 0;
  long long step = 0;
  while (at < text.size()) {
    const std::size_t eol = text.find('\n', at);
    RC_ASSERT(eol != std::string::npos);
    const std::string_view row(text.data() + at, eol - at);
    at = eol + 1;
    ++step;
    while (goals < goalAt.size() && goalAt[goals] <= step) ++goals;
    RC_ASSERT(row == prefix + std::to_string(step) + "," + std::to_string(goals));
  }
  RC_ASSERT(step == budget);
  RC_ASSERT(goals == goalAt.size());
}

}  // namespace twofacets
