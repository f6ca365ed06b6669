// The protocol passes states and rewards right (issue 24, "Done when"): the paper's Q-learner
// written again in Python (examples/agents/boltzmann_q.py), played through the protocol, agrees
// with the built-in q_tmin0.05 within sampling error at fixed seeds. Same algorithm, different
// code and random numbers, so the per-seed window means of the two are samples of one
// distribution: Welch's two-sided test at each window must not reject at p <= 1e-6. The same
// test rejects, far below 1e-6, the same learner fed states shifted by one or each step's reward
// one step late (tests/data/agents/broken_*.py), so it is not a test that cannot fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "agent/external_run.hpp"
#include "run/sweep.hpp"
#include "stats/t_tests.hpp"
#include "test_util.hpp"

namespace twofacets::agent {
namespace {

const std::string kPython = TWOFACETS_PYTHON;
const std::string kExamples = TWOFACETS_EXAMPLES_DIR;
// S1 cut after epoch 100 (the change at 81 stays in): the broken learners' capped epochs are
// what costs, and every window below is inside.
const std::vector<std::string> kSets{"epoch.count=100"};
constexpr double kBound = 1e-6;

struct Window {
  const char* metric;  // "steps" or "error"
  int first, last;     // epochs, inclusive
};
constexpr Window kWindows[] = {{"steps", 1, 10},  {"steps", 11, 80}, {"steps", 81, 90},
                               {"steps", 91, 100}, {"error", 71, 80}, {"error", 91, 100}};

std::vector<double> windowMeans(const std::vector<SeedResult>& seeds, const Window& w) {
  std::vector<double> out;
  for (const auto& s : seeds) {
    double sum = 0;
    for (int e = w.first; e <= w.last; ++e) {
      const EpochRecord& r = s.epochs[static_cast<std::size_t>(e - 1)];
      sum += std::string_view(w.metric) == "steps" ? r.steps : r.estimationError;
    }
    out.push_back(sum / (w.last - w.first + 1));
  }
  return out;
}

double twoSidedWelch(const std::vector<double>& x, const std::vector<double>& y) {
  const double greater = stats::welchTest(x, y, stats::Direction::greater).p;
  const double less = stats::welchTest(x, y, stats::Direction::less).p;
  return std::min(1.0, 2 * std::min(greater, less));
}

std::vector<SeedResult> builtIn(std::uint64_t seeds) {
  const RunConfig c = resolveRun(test::specDir(), "S1", "q_tmin0.05", kSets);
  return runSeeds(buildScenario(c.scenario), c.agent, c.rootSeed, {0, seeds - 1}, 2);
}

std::vector<SeedResult> external(const std::string& command, std::uint64_t seeds, const test::TempDir& dir) {
  ExternalAgentOptions o;
  o.command = command;
  const ExternalRunConfig run = resolveExternalRun(test::specDir(), "S1", o, kSets);
  return runExternalSeeds(buildScenario(run.config.scenario), run, {}, dir.path(), {0, seeds - 1}, 2).seeds;
}

// The smallest p over the windows, and a line per window for the failure message.
std::pair<double, std::string> compare(const std::vector<SeedResult>& agent, const std::vector<SeedResult>& reference) {
  double smallest = 1;
  std::ostringstream report;
  for (const Window& w : kWindows) {
    const auto x = windowMeans(agent, w), y = windowMeans(reference, w);
    const double p = twoSidedWelch(x, y);
    smallest = std::min(smallest, p);
    double mx = 0, my = 0;
    for (double v : x) mx += v / static_cast<double>(x.size());
    for (double v : y) my += v / static_cast<double>(y.size());
    report << w.metric << " " << w.first << "-" << w.last << ": " << mx << " vs " << my << ", p = " << p << "\n";
  }
  return {smallest, report.str()};
}

class Agreement : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { reference_ = new std::vector<SeedResult>(builtIn(400)); }
  static void TearDownTestSuite() {
    delete reference_;
    reference_ = nullptr;
  }
  static const std::vector<SeedResult>& reference() { return *reference_; }

 private:
  static std::vector<SeedResult>* reference_;
};
std::vector<SeedResult>* Agreement::reference_ = nullptr;

TEST_F(Agreement, ThePythonBoltzmannLearnerAgreesWithQTmin005) {
  test::TempDir dir;
  const auto python = external(kPython + " " + kExamples + "/boltzmann_q.py", 40, dir);
  const auto [p, report] = compare(python, reference());
  EXPECT_GE(p, kBound) << report;
}

TEST_F(Agreement, FailsWhenStatesArePassedWrong) {
  test::TempDir dir;
  const auto broken = external(kPython + " " + test::dataPath("agents/broken_state.py") + " " + kExamples, 6, dir);
  const auto [p, report] = compare(broken, reference());
  EXPECT_LT(p, kBound) << report;
}

TEST_F(Agreement, FailsWhenRewardsArePassedWrong) {
  test::TempDir dir;
  const auto broken = external(kPython + " " + test::dataPath("agents/broken_reward.py") + " " + kExamples, 6, dir);
  const auto [p, report] = compare(broken, reference());
  EXPECT_LT(p, kBound) << report;
}

}  // namespace
}  // namespace twofacets::agent
