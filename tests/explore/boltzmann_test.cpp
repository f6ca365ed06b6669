// B1 (src/explore/boltzmann.hpp): Boltzmann selection P(a) = exp(Q(a)/T) / sum exp(Q(b)/T).
#include "explore/boltzmann.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

namespace twofacets {
namespace {

using Row = std::array<double, kActions>;
std::span<const double, kActions> span(const Row& r) { return std::span<const double, kActions>(r); }

TEST(Boltzmann, B1_OneZeroZeroZeroAtTemperatureOne) {
  // exp(1) / (exp(1) + 3) for the first action, 1 / (e + 3) for each other.
  const Row q{1, 0, 0, 0};
  const auto p = boltzmannProbabilities(span(q), 1.0);
  const double e = std::numbers::e;
  EXPECT_DOUBLE_EQ(p[0], e / (e + 3));
  for (std::size_t a = 1; a < 4; ++a) EXPECT_DOUBLE_EQ(p[a], 1 / (e + 3));
  EXPECT_DOUBLE_EQ(p[0] + p[1] + p[2] + p[3], 1.0);
}

TEST(Boltzmann, B1_WeightsAreShiftedByTheMaximum) {
  const Row q{1, 0, 0, 0};
  const auto w = boltzmannWeights(span(q), 1.0);
  EXPECT_EQ(w[0], 1.0);  // the largest weight is exactly 1
  EXPECT_DOUBLE_EQ(w[1], std::exp(-1.0));
  const auto w2 = boltzmannWeights(span(Row{0, 4, 2, 4}), 2.0);
  EXPECT_EQ(w2[1], 1.0);
  EXPECT_EQ(w2[3], 1.0);
  EXPECT_DOUBLE_EQ(w2[0], std::exp(-2.0));
  EXPECT_DOUBLE_EQ(w2[2], std::exp(-1.0));
}

TEST(Boltzmann, B1_TemperatureScales) {
  // Equal values are equally likely at any temperature; a gap of T*ln(2) halves a weight.
  const auto flat = boltzmannProbabilities(span(Row{5, 5, 5, 5}), 0.05);
  for (double x : flat) EXPECT_EQ(x, 0.25);
  const double t = 9.0;
  const auto p = boltzmannProbabilities(span(Row{0, -t * std::log(2.0), 0, 0}), t);
  EXPECT_NEAR(p[1], 0.5 * p[0], 1e-15);
}

TEST(Boltzmann, B1_NoOverflowAtLowTemperature) {
  // exp(1000 / 0.05) overflows; the shifted form does not.
  const Row q{1000, 999, 0, -5};
  const auto p = boltzmannProbabilities(span(q), 0.05);
  for (double x : p) EXPECT_TRUE(std::isfinite(x));
  EXPECT_DOUBLE_EQ(p[0], 1 / (1 + std::exp(-20.0)));
  EXPECT_EQ(p[2], 0.0);
  EXPECT_EQ(p[3], 0.0);
}

TEST(Boltzmann, B1_SampleIsTheInverseCdfOfOneUniform) {
  // Equal weights: action = floor(4 u) with u the stream's next uniform.
  const Row q{0.5, 0.5, 0.5, 0.5};
  Rng rng = makeStream(1, "boltzmann", "flat", 0);
  for (int i = 0; i < 2000; ++i) {
    Rng copy = rng;
    const double u = uniform01(copy) * 4.0;
    const int expected = static_cast<int>(std::floor(u));
    ASSERT_EQ(sampleBoltzmann(span(q), 1.0, rng), expected);
    ASSERT_TRUE(rng == copy) << "one engine draw per choice";
  }
}

TEST(Boltzmann, B1_SampleOnUnequalWeights) {
  // Weights (1, e^-1, e^-1, e^-1): action 0 iff u * sum < 1, and so on.
  const Row q{1, 0, 0, 0};
  const double w1 = std::exp(-1.0), sum = 1 + 3 * w1;
  Rng rng = makeStream(1, "boltzmann", "unequal", 0);
  int counts[4] = {0, 0, 0, 0};
  const int draws = 40000;
  for (int i = 0; i < draws; ++i) {
    Rng copy = rng;
    double u = uniform01(copy) * sum;
    int expected = 0;
    if (u >= 1) {
      u -= 1;
      expected = u < w1 ? 1 : (u - w1 < w1 ? 2 : 3);
    }
    const int a = sampleBoltzmann(span(q), 1.0, rng);
    ASSERT_EQ(a, expected);
    ++counts[a];
  }
  const double e = std::numbers::e;
  EXPECT_NEAR(counts[0] / static_cast<double>(draws), e / (e + 3), 0.01);
  EXPECT_NEAR(counts[3] / static_cast<double>(draws), 1 / (e + 3), 0.01);
}

TEST(Boltzmann, B1_ZeroWeightIsNeverChosen) {
  Rng rng = makeStream(1, "boltzmann", "zero", 0);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(sampleBoltzmann(span(Row{0, -1e9, -1e9, -1e9}), 1.0, rng), 0);
    ASSERT_EQ(sampleBoltzmann(span(Row{-1e9, -1e9, -1e9, 0}), 1.0, rng), 3);
    const int a = sampleBoltzmann(span(Row{-1e9, 2, -1e9, 2}), 0.05, rng);
    ASSERT_TRUE(a == 1 || a == 3) << a;
  }
}

}  // namespace
}  // namespace twofacets
