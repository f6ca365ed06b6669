// P1-P4 (run/runner.hpp, run/sweep.hpp): reproducibility of runs and sweeps.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "config/spec.hpp"
#include "run/runner.hpp"
#include "generators.hpp"
#include "run/sweep.hpp"

namespace twofacets {
namespace {

// A preset on a scenario, shortened: 20 epochs of at most 200 steps, the maze changing at 11.
struct RunSetup {
  RunConfig config;
  Scenario scenario;
};

const RunSetup& setup(const std::string& scenario, const std::string& preset) {
  static std::map<std::pair<std::string, std::string>, std::unique_ptr<RunSetup>> cache;
  auto& slot = cache[{scenario, preset}];
  if (!slot) {
    RunConfig c = resolveRun(TWOFACETS_SPEC_DIR, scenario, preset,
                             {"epoch.count=20", "epoch.cap=200", "maze.change_epoch=11"});
    Scenario s = buildScenario(c.scenario);
    slot = std::make_unique<RunSetup>(RunSetup{std::move(c), std::move(s)});
  }
  return *slot;
}

const RunSetup& anyRunSetup() {
  const std::string scenario = *rc::gen::element<std::string>("S1", "S2");
  const std::string preset =
      *rc::gen::element<std::string>("q_tmin0.05", "q_tmin1.5", "q_tmin2", "rbe", "dae", "rbdae");
  RC_TAG(scenario, preset);
  return setup(scenario, preset);
}

auto fields(const EpochRecord& e) {
  return std::tie(e.epoch, e.phase, e.steps, e.reachedGoal, e.estimationError, e.detections, e.temperature,
                  e.learningRate);
}
bool same(const std::vector<EpochRecord>& a, const std::vector<EpochRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (fields(a[i]) != fields(b[i])) return false;
  return true;
}
bool same(const std::vector<SeedResult>& a, const std::vector<SeedResult>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].seed != b[i].seed || !same(a[i].epochs, b[i].epochs)) return false;
  return true;
}

auto traceFields(const StepTrace& t) {
  return std::tie(t.epoch, t.step, t.state, t.action, t.kind, t.temperature, t.target, t.detected);
}

struct Traced {
  std::vector<EpochRecord> epochs;
  std::vector<StepTrace> steps;
};
Traced traced(const RunSetup& s, std::uint64_t seed) {
  Traced out;
  const TraceSink sink = [&out](const StepTrace& t) { out.steps.push_back(t); };
  out.epochs = runSeed(s.scenario, s.config.agent,
                       makeStream(s.config.rootSeed, s.scenario.params.name, s.config.agent.name, seed), &sink);
  return out;
}
bool sameTrace(const std::vector<StepTrace>& a, const std::vector<StepTrace>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (traceFields(a[i]) != traceFields(b[i])) return false;
  return true;
}

rc::Gen<std::uint64_t> genSeed() { return prop::genUniform<std::uint64_t>(0, 1u << 30); }

}  // namespace

RC_GTEST_PROP(Runner, TheSameConfigurationAndSeedGiveIdenticalResults, ()) {
  const RunSetup& s = anyRunSetup();
  const auto seed = *genSeed();
  const Traced a = traced(s, seed), b = traced(s, seed);
  RC_ASSERT(same(a.epochs, b.epochs));
  RC_ASSERT(sameTrace(a.steps, b.steps));
}

RC_GTEST_PROP(Runner, DifferentSeedsGiveDifferentTrajectories, ()) {
  const RunSetup& s = anyRunSetup();
  const auto seed = *genSeed();
  const auto other = *rc::gen::distinctFrom(genSeed(), seed);
  RC_ASSERT(!sameTrace(traced(s, seed).steps, traced(s, other).steps));
}

RC_GTEST_PROP(Sweep, ResultsDoNotDependOnTheThreadCount, ()) {
  const RunSetup& s = anyRunSetup();
  const auto first = *genSeed();
  const SeedRange range{first, first + *rc::gen::inRange<std::uint64_t>(0, 10)};
  const auto one = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, range, 1);
  const auto two = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, range, 2);
  RC_ASSERT(same(one, two));
  RC_ASSERT(one.size() == range.count());
}

RC_GTEST_PROP(Sweep, ResultsDoNotDependOnHowTheSeedRangeIsSplitIntoShards, ()) {
  // runSeeds on A-B equals runSeeds on A-C followed by C+1-B, for any C in [A, B).
  const RunSetup& s = anyRunSetup();
  const auto first = *genSeed();
  const auto last = first + *rc::gen::inRange<std::uint64_t>(1, 10);
  const auto split = *rc::gen::inRange<std::uint64_t>(first, last);
  const auto whole = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, {first, last}, 2);
  auto shards = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, {first, split}, 1);
  const auto rest = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, {split + 1, last}, 2);
  shards.insert(shards.end(), rest.begin(), rest.end());
  RC_ASSERT(same(whole, shards));
}

TEST(Sweep, SeedsZeroToNineEqualZeroToFourFollowedByFiveToNine) {
  const RunSetup& s = setup("S1", "rbdae");
  const auto whole = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, {0, 9}, 2);
  auto shards = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, {0, 4}, 2);
  const auto rest = runSeeds(s.scenario, s.config.agent, s.config.rootSeed, {5, 9}, 1);
  shards.insert(shards.end(), rest.begin(), rest.end());
  EXPECT_TRUE(same(whole, shards));
}

}  // namespace twofacets
