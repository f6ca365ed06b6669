// B3 (src/explore/epsilon_greedy.hpp): epsilon-greedy selection with random tie-breaking. The
// frequencies are tested against B3's probabilities, P(a) = (1 - epsilon) [a tied best] / |ties|
// + epsilon / 4, by chi-square on fixed streams, accepted at p >= 1e-6; the draws themselves
// against B3's text (one R2, then R4 only when exploring or tied).
#include "explore/epsilon_greedy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/chi_squared.hpp>
#include <string>
#include <vector>

namespace twofacets {
namespace {

using Row = std::array<double, kActions>;
using Counts = std::array<double, kActions>;
constexpr int kDraws = 200000;

Counts draw(const Row& q, double epsilon, const std::string& stream, int n = kDraws) {
  Rng rng = makeStream(20061218, "epsilon_greedy_test", stream, 0);
  Counts c{};
  for (int i = 0; i < n; ++i) c[static_cast<std::size_t>(chooseEpsilonGreedy(std::span<const double, kActions>(q), epsilon, rng))] += 1;
  return c;
}

// B3's probabilities for a row.
Counts probabilities(const Row& q, double epsilon) {
  const double best = *std::max_element(q.begin(), q.end());
  double ties = 0;
  for (double v : q) ties += v == best ? 1 : 0;
  Counts p{};
  for (std::size_t a = 0; a < kActions; ++a) p[a] = epsilon / 4 + (q[a] == best ? (1 - epsilon) / ties : 0.0);
  return p;
}

// The chi-square p-value of the counts against the probabilities; cells of probability 0 must
// be empty (and are not cells of the test).
double chiSquareP(const Counts& observed, const Counts& p) {
  double n = 0, chi2 = 0;
  int cells = 0;
  for (double o : observed) n += o;
  for (std::size_t a = 0; a < kActions; ++a) {
    if (p[a] == 0) {
      EXPECT_EQ(observed[a], 0) << "action " << a << " has probability 0";
      continue;
    }
    ++cells;
    const double e = n * p[a];
    chi2 += (observed[a] - e) * (observed[a] - e) / e;
  }
  if (cells < 2) return 1;
  return boost::math::cdf(boost::math::complement(boost::math::chi_squared(cells - 1), chi2));
}

// Two-sided binomial p-value of k successes in n at probability p.
double binomialP(double k, double n, double p) {
  const boost::math::binomial b(n, p);
  const double low = boost::math::cdf(b, k);
  const double high = k == 0 ? 1.0 : boost::math::cdf(boost::math::complement(b, k - 1));
  return std::min(1.0, 2 * std::min(low, high));
}

TEST(EpsilonGreedy, B3_ExplorationFrequencyIsEpsilonSpreadUniformlyOverTheFourActions) {
  // A unique best action: it is taken with 1 - epsilon + epsilon / 4, each other with epsilon / 4
  // (an exploring step may take the best action too). Reading "explore" as "a non-greedy
  // action" would give the others epsilon / 3 each: at epsilon 0.1 and 200,000 draws that is
  // 6,667 expected against 5,000, far outside any bound below.
  for (const double epsilon : {0.1, 0.5, 0.9}) {
    for (std::size_t best = 0; best < kActions; ++best) {
      Row q{0.25, -1.0, 0.0, 0.5};
      q[best] = 3.0;
      const std::string what = "epsilon " + std::to_string(epsilon) + " best " + std::to_string(best);
      const Counts c = draw(q, epsilon, what);
      EXPECT_GE(chiSquareP(c, probabilities(q, epsilon)), 1e-6) << what;
      EXPECT_GE(binomialP(kDraws - c[best], kDraws, 0.75 * epsilon), 1e-6) << what;
    }
  }
}

TEST(EpsilonGreedy, B3_TiesAmongTheBestAreBrokenUniformly) {
  const std::vector<Row> rows{{2, 2, 2, 2}, {0, 3, 3, -1}, {5, -1, 5, 5}, {-1, 4, -1, 4}, {-0.0, 0.0, -1, -1}};
  for (const double epsilon : {0.0, 0.3}) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const std::string what = "epsilon " + std::to_string(epsilon) + " row " + std::to_string(r);
      EXPECT_GE(chiSquareP(draw(rows[r], epsilon, what), probabilities(rows[r], epsilon)), 1e-6) << what;
    }
  }
}

TEST(EpsilonGreedy, B3_TiesAreNotBrokenByTheFirstIndex) {
  // Under "the first best action" the first tied index would take every greedy draw. The bounds
  // are 10 or more standard deviations from B3's expectation (0.25 and 0.475 of the draws), so a
  // correct rule fails them with probability far below 1e-6.
  const Row q{1, 1, 1, 1};
  const Counts c = draw(q, 0.0, "first-index");
  EXPECT_LT(c[0], 0.26 * kDraws);
  for (std::size_t a = 1; a < kActions; ++a) EXPECT_GT(c[a], 0.24 * kDraws) << "action " << a;
  const Row later{0, 2, -3, 2};  // the later of two tied actions, with exploration
  const Counts d = draw(later, 0.1, "first-index-later");
  EXPECT_GT(d[3], 0.45 * kDraws);
  EXPECT_LT(d[1], 0.50 * kDraws);
}

TEST(EpsilonGreedy, B3_OneDrawWithAUniqueBestAndNoExploration) {
  Rng rng = makeStream(1, "epsilon_greedy_test", "draws-unique", 0);
  const Row q{0, 0, 0.5, 0};
  for (int i = 0; i < 1000; ++i) {
    Rng copy = rng;
    (void)uniform01(copy);
    ASSERT_EQ(chooseEpsilonGreedy(std::span<const double, kActions>(q), 0.0, rng), 2);
    ASSERT_TRUE(rng == copy) << "draw " << i;
  }
}

TEST(EpsilonGreedy, B3_TheDrawsAreR2ThenR4OverTheFourOrOverTheTiesInOrder) {
  Rng rng = makeStream(1, "epsilon_greedy_test", "draws-order", 0);
  const Row q{5, -1, 5, 5};  // ties N, W, E in that order
  const std::array<int, 3> ties{0, 2, 3};
  int explored = 0;
  for (int i = 0; i < 5000; ++i) {
    Rng copy = rng;
    const bool explore = uniform01(copy) < 0.25;
    const int expected = explore ? static_cast<int>(uniformBelow(copy, kActions)) : ties[uniformBelow(copy, 3)];
    explored += explore ? 1 : 0;
    ASSERT_EQ(chooseEpsilonGreedy(std::span<const double, kActions>(q), 0.25, rng), expected) << "draw " << i;
    ASSERT_TRUE(rng == copy) << "draw " << i;
  }
  EXPECT_GT(explored, 0);
  EXPECT_LT(explored, 5000);
}

TEST(EpsilonGreedy, B3_EpsilonOneIsUniformAndEpsilonZeroIsGreedy) {
  const Row q{0, 7, 1, 2};
  EXPECT_GE(chiSquareP(draw(q, 1.0, "always-explore"), Counts{0.25, 0.25, 0.25, 0.25}), 1e-6);
  const Counts greedy = draw(q, 0.0, "never-explore", 10000);
  EXPECT_EQ(greedy[1], 10000);
}

}  // namespace
}  // namespace twofacets
