// The protocol passes states and rewards right (issue 24, "Done when"): the paper's Q-learner
// written again in Python (examples/agents/boltzmann_q.py), played through the protocol, agrees
// with the built-in q_tmin0.05 within sampling error at fixed seeds. Same algorithm, different
// code and random numbers, so each per-seed window statistic of the two is a pair of samples of
// one distribution: a two-sided rank-sum test at each window must not reject at p <= 1e-6. The
// same test rejects, below 1e-6, the same learner fed each step's state or reward one step late
// (tests/data/agents/broken_*.py), so it is not a test that cannot fail.
//
// Two protocols, both cheap enough for Python's seeds:
// - S1 cut to 4 epochs (the maze changing at epoch 3) with the paper's cap: the mean steps per
//   window and the estimation error from the values the agent reports (P3). q_tmin0.05 caps
//   about 95 % of these epochs (it escapes the traps of its random initial values only after
//   thousands of steps at T = 0.05), so S1 this short checks agreement but would pass a learner
//   that learns nothing;
// - a 4 x 5 maze that changes at epoch 21, with S1's rewards and a cap of 200, where the learner
//   escapes in hundreds of steps: there its steps and its reported values tell a learner fed
//   wrong states or rewards apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>

#include "agent/external_run.hpp"
#include "run/sweep.hpp"
#include "stats/mann_whitney.hpp"
#include "test_util.hpp"

namespace twofacets::agent {
namespace {

const std::string kPython = TWOFACETS_PYTHON;
const std::string kExamples = TWOFACETS_EXAMPLES_DIR;
constexpr double kBound = 1e-6;

// One statistic of a seed's records.
struct Window {
  std::string name;
  std::function<double(const std::vector<EpochRecord>&)> of;
};

// The mean over epochs first..last of steps or of the estimation error.
Window epochMean(const char* metric, int first, int last) {
  const bool steps = std::string_view(metric) == "steps";
  return {std::string(metric) + " of epochs " + std::to_string(first) + "-" + std::to_string(last),
          [=](const std::vector<EpochRecord>& r) {
            double sum = 0;
            for (int e = first; e <= last; ++e) {
              const EpochRecord& x = r[static_cast<std::size_t>(e - 1)];
              sum += steps ? x.steps : x.estimationError;
            }
            return sum / (last - first + 1);
          }};
}

struct Protocol {
  std::string scenario;
  std::vector<std::string> sets;
  std::vector<Window> windows;
};

const Protocol& s1() {
  static const Protocol p{"S1",
                          {"epoch.count=4", "maze.change_epoch=3"},
                          {epochMean("steps", 1, 2), epochMean("steps", 3, 4), epochMean("error", 1, 2),
                           epochMean("error", 3, 4)}};
  return p;
}

// A 4 x 5 maze (tests/data/agents/small-1.maze, changing to small-2.maze at epoch 21) with S1's
// rewards and a cap of 200: here the learner escapes its traps in hundreds of steps, so its
// learning shows in 40 epochs.
const Protocol& small() {
  static const Protocol p{"S1",
                          {"maze.before=" + test::dataPath("agents/small-1.maze"),
                           "maze.after=" + test::dataPath("agents/small-2.maze"), "epoch.count=40",
                           "maze.change_epoch=21", "epoch.cap=200"},
                          {epochMean("steps", 1, 5), epochMean("steps", 6, 20), epochMean("steps", 21, 25),
                           epochMean("steps", 26, 40), epochMean("error", 1, 5), epochMean("error", 6, 20),
                           epochMean("error", 21, 25), epochMean("error", 26, 40)}};
  return p;
}

// Two-sided Mann-Whitney (the rank-sum test, with ties): these statistics are mixtures of capped
// epochs and escapes, or counts with many zeros, far from normal, so a t test's p-values would
// be wrong in their tails; ranks need no shape.
double twoSided(const std::vector<double>& x, const std::vector<double>& y) {
  const double greater = stats::mannWhitneyTest(x, y, stats::Direction::greater).p;
  const double less = stats::mannWhitneyTest(x, y, stats::Direction::less).p;
  return std::min(1.0, 2 * std::min(greater, less));
}

std::vector<SeedResult> builtIn(const Protocol& p, std::uint64_t seeds) {
  const RunConfig c = resolveRun(test::specDir(), p.scenario, "q_tmin0.05", p.sets);
  return runSeeds(buildScenario(c.scenario), c.agent, c.rootSeed, {0, seeds - 1}, 2);
}

std::vector<SeedResult> external(const Protocol& p, const std::string& command, std::uint64_t seeds) {
  test::TempDir logs;
  ExternalAgentOptions o;
  o.command = command;
  const ExternalRunConfig run = resolveExternalRun(test::specDir(), p.scenario, o, p.sets);
  return runExternalSeeds(buildScenario(run.config.scenario), run, {}, logs.path(), {0, seeds - 1}, 2).seeds;
}

struct Comparison {
  double smallest = 1;  // p
  std::string report;   // a line per window
};

Comparison compare(const Protocol& p, const std::vector<SeedResult>& agent, const std::vector<SeedResult>& reference) {
  Comparison c;
  std::ostringstream report;
  for (const Window& w : p.windows) {
    std::vector<double> x, y;
    for (const auto& s : agent) x.push_back(w.of(s.epochs));
    for (const auto& s : reference) y.push_back(w.of(s.epochs));
    const double pv = twoSided(x, y);
    c.smallest = std::min(c.smallest, pv);
    double mx = 0, my = 0;
    for (double v : x) mx += v / static_cast<double>(x.size());
    for (double v : y) my += v / static_cast<double>(y.size());
    report << (&p == &s1() ? "S1" : "small") << ", " << w.name << ": mean " << mx << " (" << x.size() << " seeds) vs " << my << " ("
           << y.size() << "), p = " << pv << "\n";
  }
  c.report = report.str();
  return c;
}

// The built-in learner's seeds, run once for every test.
class Agreement : public ::testing::Test {
 protected:
  static const std::vector<SeedResult>& reference(const Protocol& p) {
    static const auto s1Seeds = builtIn(s1(), 400);
    static const auto smallSeeds = builtIn(small(), 1000);
    return &p == &s1() ? s1Seeds : smallSeeds;
  }
  // Both protocols for `command`: the smallest p over all windows, and every window's line.
  static Comparison both(const std::string& command, std::uint64_t s1Seeds, std::uint64_t smallSeeds) {
    Comparison all;
    for (const auto& [p, n] : {std::pair{&s1(), s1Seeds}, std::pair{&small(), smallSeeds}}) {
      if (n == 0) continue;
      const Comparison c = compare(*p, external(*p, command, n), reference(*p));
      all.smallest = std::min(all.smallest, c.smallest);
      all.report += c.report;
    }
    std::cout << all.report;
    return all;
  }
};

TEST_F(Agreement, ThePythonBoltzmannLearnerAgreesWithQTmin005) {
  const Comparison c = both(kPython + " " + kExamples + "/boltzmann_q.py", 12, 60);
  EXPECT_GE(c.smallest, kBound) << c.report;
}

TEST_F(Agreement, FailsWhenStatesArePassedWrong) {
  const Comparison c = both(kPython + " " + test::dataPath("agents/broken_state.py") + " " + kExamples, 0, 40);
  EXPECT_LT(c.smallest, kBound) << c.report;
}

TEST_F(Agreement, FailsWhenRewardsArePassedWrong) {
  const Comparison c = both(kPython + " " + test::dataPath("agents/broken_reward.py") + " " + kExamples, 0, 40);
  EXPECT_LT(c.smallest, kBound) << c.report;
}

}  // namespace
}  // namespace twofacets::agent
