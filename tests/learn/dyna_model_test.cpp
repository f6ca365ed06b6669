// K1-K2 (src/learn/dyna_model.hpp): Dyna's learnt model and its planning sample. The draws are
// checked against K2's text on cloned streams; the frequencies (a visited state uniformly, not
// in proportion to its tried pairs; then an action uniformly) by chi-square on fixed streams,
// accepted at p >= 1e-6.
#include "learn/dyna_model.hpp"

#include <gtest/gtest.h>

#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <map>
#include <vector>

namespace twofacets {
namespace {

constexpr int kStates = 9;

double chiSquareP(const std::vector<double>& observed) {  // against the uniform
  double n = 0, chi2 = 0;
  for (double o : observed) n += o;
  const double e = n / static_cast<double>(observed.size());
  for (double o : observed) chi2 += (o - e) * (o - e) / e;
  return boost::math::cdf(boost::math::complement(boost::math::chi_squared(static_cast<double>(observed.size() - 1)), chi2));
}

// A transition no real step of the test maze would give, so that a sample can be traced to the
// record that made it: next = 10 s + a.
Transition marked(int s, int a) { return {10 * s + a, a == 3 ? StepKind::Goal : StepKind::Move}; }

// State 7 first (one action), then 0 (all four, tried 3, 1, 0, 2) and 3 (two, tried 2 then 0).
struct Fixture {
  DynaModel model{100};
  std::map<int, std::vector<int>> tried{{7, {1}}, {0, {3, 1, 0, 2}}, {3, {2, 0}}};
  std::vector<int> visited{7, 0, 3};
  Fixture() {
    model.record(7, 1, marked(7, 1));
    model.record(0, 3, marked(0, 3));
    model.record(0, 1, {0, StepKind::Bump});  // replaced below
    model.record(3, 2, marked(3, 2));
    model.record(0, 1, marked(0, 1));
    model.record(0, 0, marked(0, 0));
    model.record(3, 0, marked(3, 0));
    model.record(0, 2, marked(0, 2));
    model.record(7, 1, marked(7, 1));  // a repeat changes no order
  }
};

TEST(DynaModel, K1_EmptyUntilAPairIsRecorded) {
  DynaModel m(kStates);
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.visitedStates(), 0);
  for (int s = 0; s < kStates; ++s)
    for (int a = 0; a < kActions; ++a) EXPECT_FALSE(m.tried(s, a));
  m.record(4, 2, {5, StepKind::Move});
  EXPECT_FALSE(m.empty());
  EXPECT_EQ(m.visitedStates(), 1);
  EXPECT_TRUE(m.tried(4, 2));
  EXPECT_FALSE(m.tried(4, 1));
  EXPECT_FALSE(m.tried(5, 2));
}

TEST(DynaModel, K1_ALaterStepOfThePairReplacesItsTransition) {
  DynaModel m(kStates);
  m.record(2, 1, {5, StepKind::Move});
  m.record(2, 1, {2, StepKind::Bump});  // the maze changed: the cell below is now a block
  Rng rng = makeStream(1, "dyna_model_test", "replace", 0);
  for (bool untried : {false, true}) {
    for (int i = 0; i < 200; ++i) {
      const ModelSample x = m.sample(untried, rng);
      ASSERT_EQ(x.state, 2);
      if (x.action != 1) {
        ASSERT_TRUE(untried);
        continue;
      }
      EXPECT_EQ(x.transition.next, 2);
      EXPECT_EQ(x.transition.kind, StepKind::Bump);
      EXPECT_FALSE(x.untried);
    }
  }
  EXPECT_EQ(m.visitedStates(), 1);
}

TEST(DynaModel, K2_WithoutUntriedEverySampleIsATriedPairWithItsLastTransition) {
  const Fixture f;
  Rng rng = makeStream(1, "dyna_model_test", "tried-only", 0);
  for (int i = 0; i < 20000; ++i) {
    const ModelSample x = f.model.sample(false, rng);
    ASSERT_TRUE(f.model.tried(x.state, x.action)) << x.state << " " << x.action;
    ASSERT_FALSE(x.untried);
    const Transition t = marked(x.state, x.action);
    ASSERT_EQ(x.transition.next, t.next);
    ASSERT_EQ(x.transition.kind, t.kind);
  }
}

TEST(DynaModel, K2_WithUntriedTheNeverTriedActionsAreStandInsBackToTheState) {
  const Fixture f;
  Rng rng = makeStream(1, "dyna_model_test", "untried", 0);
  int standIns = 0;
  for (int i = 0; i < 20000; ++i) {
    const ModelSample x = f.model.sample(true, rng);
    if (f.model.tried(x.state, x.action)) {
      ASSERT_FALSE(x.untried);
      ASSERT_EQ(x.transition.next, marked(x.state, x.action).next);
      continue;
    }
    ++standIns;
    ASSERT_TRUE(x.untried);
    ASSERT_EQ(x.transition.next, x.state);
    ASSERT_EQ(x.transition.kind, StepKind::Move);
  }
  EXPECT_GT(standIns, 0);
  // A stand-in never enters the model.
  EXPECT_EQ(f.model.visitedStates(), 3);
  EXPECT_FALSE(f.model.tried(7, 0));
  EXPECT_FALSE(f.model.tried(3, 3));
}

TEST(DynaModel, K2_TheDrawsIndexTheStatesInTheOrderFirstVisitedAndTheActionsInTheOrderFirstTried) {
  const Fixture f;
  for (const bool untried : {false, true}) {
    Rng rng = makeStream(1, "dyna_model_test", untried ? "order-untried" : "order", 0);
    for (int i = 0; i < 5000; ++i) {
      Rng copy = rng;
      const int s = f.visited[uniformBelow(copy, f.visited.size())];
      const auto& actions = f.tried.at(s);
      const int a = untried ? static_cast<int>(uniformBelow(copy, kActions)) : actions[uniformBelow(copy, actions.size())];
      const ModelSample x = f.model.sample(untried, rng);
      ASSERT_EQ(x.state, s) << "sample " << i;
      ASSERT_EQ(x.action, a) << "sample " << i;
      ASSERT_TRUE(rng == copy) << "sample " << i << ": two draws, R4 then R4";
    }
  }
}

TEST(DynaModel, K2_StatesAreUniformOverTheVisitedOnesNotOverTheTriedPairs) {
  // 7 pairs over 3 states: sampling a pair uniformly would give state 0 4/7 of the samples
  // (34,286 of 60,000 instead of 20,000).
  const Fixture f;
  constexpr int kSamples = 60000;
  for (const bool untried : {false, true}) {
    Rng rng = makeStream(20061218, "dyna_model_test", untried ? "uniform-untried" : "uniform", 0);
    std::map<int, double> perState;
    std::map<int, std::array<double, kActions>> perAction;
    for (int i = 0; i < kSamples; ++i) {
      const ModelSample x = f.model.sample(untried, rng);
      perState[x.state] += 1;
      perAction[x.state][static_cast<std::size_t>(x.action)] += 1;
    }
    ASSERT_EQ(perState.size(), 3u);
    EXPECT_GE(chiSquareP({perState[7], perState[0], perState[3]}), 1e-6) << "untried " << untried;
    for (const auto& [s, actions] : f.tried) {
      std::vector<double> cells;
      for (int a = 0; a < kActions; ++a) {
        const double n = perAction[s][static_cast<std::size_t>(a)];
        const bool possible = untried || f.model.tried(s, a);
        if (possible) {
          cells.push_back(n);
        } else {
          EXPECT_EQ(n, 0) << "state " << s << " action " << a;
        }
      }
      ASSERT_EQ(cells.size(), untried ? 4u : actions.size());
      if (cells.size() == 1) continue;  // state 7's one action: nothing to compare
      EXPECT_GE(chiSquareP(cells), 1e-6) << "state " << s << " untried " << untried;
    }
  }
}

}  // namespace
}  // namespace twofacets
