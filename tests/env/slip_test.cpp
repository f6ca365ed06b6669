// E3 (src/env/slip.hpp) and M3a (src/maze/slip_values.hpp): the slippery maze's moves and its
// optimal values. The frequency checks are chi-square tests at a fixed seed with acceptance at
// p >= 1e-6, so they never flake and still fail when a probability is wrong by a few percent.
#include "env/slip.hpp"

#include <gtest/gtest.h>

#include <array>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>

#include "maze/maze.hpp"
#include "maze/optimal.hpp"
#include "maze/slip_values.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

double chiSquareCritical(int df) {
  return boost::math::quantile(boost::math::complement(boost::math::chi_squared(df), 1e-6));
}

// Counts the executed actions of n slips of `chosen` and returns the chi-square statistic
// against the probabilities E3 states.
double chiSquare(double p, int chosen, int n, std::uint64_t seed) {
  Rng rng = makeStream(seed, "slip_test", "E3", 0);
  std::array<double, kActions> count{};
  for (int i = 0; i < n; ++i) count[static_cast<std::size_t>(slipAction(chosen, p, rng))] += 1;
  double chi = 0;
  for (int b = 0; b < kActions; ++b) {
    const double expected = n * ((b == chosen ? 1.0 - p : 0.0) + p / kActions);
    chi += (count[static_cast<std::size_t>(b)] - expected) * (count[static_cast<std::size_t>(b)] - expected) / expected;
  }
  return chi;
}

TEST(Slip, E3_ZeroDrawsNothing) {
  Rng rng = makeStream(1, "slip_test", "E3", 0);
  const Rng before = rng;
  for (int a = 0; a < kActions; ++a)
    for (int i = 0; i < 100; ++i) EXPECT_EQ(slipAction(a, 0.0, rng), a);
  EXPECT_TRUE(rng == before);
}

TEST(Slip, E3_OneOrTwoDrawsAStep) {
  Rng rng = makeStream(2, "slip_test", "E3", 0);
  int slipped = 0;
  for (int i = 0; i < 10000; ++i) {
    Rng one = rng, two = rng;
    one.discard(1);
    two.discard(2);
    Rng probe = rng;
    const bool replaced = uniform01(probe) < 0.3;
    slipAction(1, 0.3, rng);
    EXPECT_TRUE(rng == (replaced ? two : one)) << "step " << i;
    slipped += replaced ? 1 : 0;
  }
  EXPECT_GT(slipped, 0);
}

TEST(Slip, E3_FrequenciesMatchTheRule) {
  const double critical = chiSquareCritical(kActions - 1);
  for (const double p : {0.05, 0.1, 0.2, 0.5, 1.0})
    for (int chosen = 0; chosen < kActions; ++chosen)
      EXPECT_LT(chiSquare(p, chosen, 400000, 7), critical) << "p " << p << " chosen " << chosen;
}

TEST(Slip, E3_TheCheckFailsForAWrongProbability) {
  // What the test above would see if the code slipped at 0.12 where the rule says 0.1.
  Rng rng = makeStream(7, "slip_test", "E3", 0);
  std::array<double, kActions> count{};
  const int n = 400000;
  for (int i = 0; i < n; ++i) count[static_cast<std::size_t>(slipAction(0, 0.12, rng))] += 1;
  double chi = 0;
  for (int b = 0; b < kActions; ++b) {
    const double expected = n * ((b == 0 ? 0.9 : 0.0) + 0.1 / kActions);
    chi += (count[static_cast<std::size_t>(b)] - expected) * (count[static_cast<std::size_t>(b)] - expected) / expected;
  }
  EXPECT_GT(chi, chiSquareCritical(kActions - 1));
}

// The Bellman equation of M3a, evaluated at the returned values.
double residual(const Maze& m, const Rewards& r, double gamma, double p, const std::vector<double>& v) {
  double worst = 0;
  for (int s = 0; s < m.size(); ++s) {
    if (!m.isFree(s) || s == m.goal) continue;
    double best = -1e300;
    for (int a = 0; a < kActions; ++a) {
      double q = 0;
      for (int b = 0; b < kActions; ++b) {
        const int t = neighbour(m, s, b);
        const double w = (b == a ? 1.0 - p : 0.0) + p / kActions;
        if (t < 0) q += w * (r.bump + gamma * v[static_cast<std::size_t>(s)]);
        else if (t == m.goal) q += w * r.goal;
        else q += w * (r.move + gamma * v[static_cast<std::size_t>(t)]);
      }
      best = std::max(best, q);
    }
    worst = std::max(worst, std::fabs(best - v[static_cast<std::size_t>(s)]));
  }
  return worst;
}

TEST(SlipValues, M3a_SolvesTheBellmanEquationAndFallsWithP) {
  const Rewards r{0.0, -2.0, 10.0};
  for (const char* name : {"M1", "M2", "M3"}) {
    const Maze m = loadMaze(test::specPath(std::string("mazes/") + name + ".maze"));
    const auto v0 = optimalValues(m, r, 0.999);
    const auto z = slipperyOptimalValues(m, r, 0.999, 0.0);
    for (std::size_t s = 0; s < v0.size(); ++s) EXPECT_NEAR(z[s], v0[s], 1e-9) << name << " cell " << s;
    std::vector<double> previous = v0;
    for (const double p : {0.05, 0.1, 0.2, 1.0}) {
      const auto v = slipperyOptimalValues(m, r, 0.999, p);
      EXPECT_LT(residual(m, r, 0.999, p, v), 1e-9) << name << " p " << p;
      for (int s = 0; s < m.size(); ++s) {
        if (!m.isFree(s) || s == m.goal) continue;
        EXPECT_LE(v[static_cast<std::size_t>(s)], previous[static_cast<std::size_t>(s)] + 1e-9) << name << " p " << p;
      }
      previous = v;
    }
    // Slipping costs something at the start of M1-M3: a slip into a wall is a bump.
    EXPECT_LT(slipperyOptimalValues(m, r, 0.999, 0.2)[static_cast<std::size_t>(m.start)], v0[static_cast<std::size_t>(m.start)] - 1e-3);
  }
}

}  // namespace
}  // namespace twofacets
