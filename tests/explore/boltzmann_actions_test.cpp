// B1 generalised to any number of actions (issue 15 item 2): the templates at four actions are
// the maze's functions, bit for bit, also against the hot loop's own code; at two actions the
// probabilities are the logistic function of the value gap.
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <vector>

#include "core/rng.hpp"
#include "explore/boltzmann.hpp"

namespace twofacets {
namespace {

TEST(BoltzmannActions, FourActionsOfAnyExtentAreTheMazesChoiceBitForBit) {
  Rng rows = makeStream(1, "boltzmann-actions", "rows", 0);
  for (int i = 0; i < 20000; ++i) {
    std::array<double, 4> q{};
    for (double& x : q) x = uniformIn(rows, -3, 12) * (i % 3 == 0 ? 1e-3 : 1.0);
    const double t = i % 5 == 0 ? 0.05 : uniformIn(rows, 0.05, 9);
    const std::vector<double> dyn(q.begin(), q.end());
    Rng a = makeStream(1, "boltzmann-actions", "draw", static_cast<std::uint64_t>(i)), b = a, c = a;
    const int fixed = sampleBoltzmann(std::span<const double, kActions>(q), t, a);
    const int dynamic = sampleBoltzmann(std::span<const double>(dyn), t, b);
    const int fast = sampleBoltzmannFast(q.data(), t, c);
    ASSERT_EQ(fixed, dynamic) << i;
    ASSERT_EQ(fixed, fast) << i;
    const auto wf = boltzmannWeights(std::span<const double, kActions>(q), t);
    const auto wd = boltzmannWeights(std::span<const double>(dyn), t);
    const BoltzmannRow row = boltzmannRowFast(q.data(), t);
    for (std::size_t k = 0; k < 4; ++k) {
      ASSERT_EQ(wf[k], wd[k]);
      ASSERT_EQ(wf[k], row.w[k]);
    }
  }
}

TEST(BoltzmannActions, TwoActionsAreLogistic) {
  const std::array<double, 2> q{0.9, 0.1};
  for (const double t : {0.05, 0.5, 1.5, 9.0}) {
    const auto p = boltzmannProbabilities(std::span<const double, 2>(q), t);
    EXPECT_NEAR(p[0], 1.0 / (1.0 + std::exp(-0.8 / t)), 1e-15);
    EXPECT_NEAR(p[0] + p[1], 1.0, 1e-15);
  }
  // The draw: action 0 exactly when U S < w0 (one R2 draw per call).
  for (std::uint64_t s = 0; s < 1000; ++s) {
    Rng a = makeStream(3, "two", "actions", s), b = a;
    const double w1 = std::exp((0.1 - 0.9) / 1.5);
    const int expected = uniform01(b) * (1.0 + w1) < 1.0 ? 0 : 1;
    ASSERT_EQ(sampleBoltzmann(std::span<const double, 2>(q), 1.5, a), expected);
    ASSERT_EQ(a(), b());  // the same draws consumed
  }
}

// Frequencies at two actions, T = 1.5: p0 = 0.6318; 100,000 draws, sd 0.00153; bound 0.01 is 6.5 sd.
TEST(BoltzmannActions, TwoActionFrequenciesMatchTheProbabilities) {
  const std::array<double, 2> q{0.9, 0.1};
  Rng rng = makeStream(5, "two", "freq", 0);
  int zeros = 0;
  for (int i = 0; i < 100000; ++i) zeros += sampleBoltzmann(std::span<const double, 2>(q), 1.5, rng) == 0;
  EXPECT_NEAR(zeros / 100000.0, 1.0 / (1.0 + std::exp(-0.8 / 1.5)), 0.01);
}

}  // namespace
}  // namespace twofacets
