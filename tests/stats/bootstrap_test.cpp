// src/stats/bootstrap.hpp and location_bootstrap.hpp: percentile and stratified bootstrap.
#include "stats/bootstrap.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "stats/descriptive.hpp"
#include "stats/location_bootstrap.hpp"

namespace twofacets::stats {
namespace {

std::vector<double> normalSample(Rng& rng, std::size_t n, double mu, double sd) {
  std::vector<double> x(n);
  for (auto& v : x) v = mu + sd * standardNormal(rng);
  return x;
}

double meanOf(std::span<double> x) { return mean(x); }

TEST(Bootstrap, PercentileIntervalCoversTheMeanInAFixedSeedExample) {
  Rng data = makeStream(2006, "stats_tests", "bootstrap-data", 0);
  const auto x = normalSample(data, 200, 3.0, 2.0);
  Rng rng = makeStream(2006, "stats_tests", "bootstrap", 0);
  const auto ci = percentileBootstrap(x, meanOf, 4000, 0.95, rng);
  EXPECT_LT(ci.low, mean(x));
  EXPECT_GT(ci.high, mean(x));
  EXPECT_LT(ci.low, 3.0);
  EXPECT_GT(ci.high, 3.0);
  // Its width is close to the normal theory width 2 * 1.96 * 2 / sqrt(200) = 0.554.
  EXPECT_NEAR(ci.high - ci.low, 0.554, 0.08);
}

TEST(Bootstrap, SameStreamSameInterval) {
  const std::vector<double> x{1, 4, 2, 8, 5, 7};
  Rng a = makeStream(1, "stats_tests", "same", 0), b = makeStream(1, "stats_tests", "same", 0);
  const auto ca = percentileBootstrap(x, meanOf, 500, 0.9, a);
  const auto cb = percentileBootstrap(x, meanOf, 500, 0.9, b);
  EXPECT_EQ(ca.low, cb.low);
  EXPECT_EQ(ca.high, cb.high);
}

TEST(Bootstrap, CoverageOfThePercentileIntervalIsNearNominal) {
  // 400 samples of n = 40 from N(0, 1): the 90% percentile interval of the mean should cover 0
  // in about 90% of them (slightly less for the percentile method at small n). With 400 trials
  // the binomial sd is 1.5%, so [0.84, 0.95] is a wide acceptance band; the seed is fixed.
  Rng data = makeStream(2006, "stats_tests", "coverage-data", 0);
  Rng rng = makeStream(2006, "stats_tests", "coverage", 0);
  int covered = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto x = normalSample(data, 40, 0.0, 1.0);
    const auto ci = percentileBootstrap(x, meanOf, 1000, 0.90, rng);
    covered += (ci.low <= 0.0 && 0.0 <= ci.high) ? 1 : 0;
  }
  EXPECT_GE(covered, 336);
  EXPECT_LE(covered, 380);
}

TEST(Bootstrap, StratifiedResamplingNeverMixesGroups) {
  // Group A all 5, group B all 2: every replicate of mean(A*) - mean(B*) is exactly 3, which an
  // unstratified (pooled) resampling would not give.
  const std::vector<std::vector<double>> groups{std::vector<double>(7, 5.0), std::vector<double>(4, 2.0)};
  Rng rng = makeStream(2006, "stats_tests", "strata", 0);
  const auto reps = stratifiedBootstrapReplicates(
      groups, [](std::span<std::vector<double>> g) { return mean(g[0]) - mean(g[1]); }, 200, rng);
  for (double v : reps) EXPECT_EQ(v, 3.0);
}

TEST(Bootstrap, StratifiedIntervalOfAKnownDifference) {
  Rng data = makeStream(2006, "stats_tests", "strata-data", 0);
  const std::vector<std::vector<double>> groups{normalSample(data, 300, 10.0, 1.0), normalSample(data, 100, 7.0, 3.0)};
  Rng rng = makeStream(2006, "stats_tests", "strata-ci", 0);
  const auto ci = stratifiedBootstrap(
      groups, [](std::span<std::vector<double>> g) { return mean(g[0]) - mean(g[1]); }, 4000, 0.95, rng);
  EXPECT_LT(ci.low, 3.0);
  EXPECT_GT(ci.high, 3.0);
}

// The fast path the claims use must return exactly the generic stratified bootstrap's replicates.
void expectFastPathIdentical(const std::vector<std::vector<double>>& groups, LocationStatistic s, double reference) {
  const bool useMedian = s == LocationStatistic::median;
  auto location = [useMedian](std::span<double> x) { return useMedian ? medianInPlace(x) : mean(x); };
  Rng a = makeStream(2006, "stats_tests", "fast-path", groups.size());
  Rng b = makeStream(2006, "stats_tests", "fast-path", groups.size());
  const auto generic = stratifiedBootstrapReplicates(
      groups,
      [&](std::span<std::vector<double>> g) {
        return location(g[0]) - (g.size() == 2 ? location(g[1]) : reference);
      },
      3000, a);
  const auto fast = locationDifferenceReplicates(groups, s, reference, 3000, b);
  ASSERT_EQ(generic.size(), fast.size());
  for (std::size_t r = 0; r < fast.size(); ++r) ASSERT_EQ(generic[r], fast[r]) << "replicate " << r;
}

TEST(Bootstrap, LocationFastPathIsBitIdenticalToTheGenericBootstrap) {
  Rng data = makeStream(2006, "stats_tests", "fast-data", 0);
  auto odd = normalSample(data, 31, 1.0, 5.0);
  auto even = normalSample(data, 40, 0.5, 1.0);
  std::vector<double> ties{1, 1, 2, 2, 2, 3, 5000, 5000, 5000, 5000};
  for (auto s : {LocationStatistic::mean, LocationStatistic::median}) {
    expectFastPathIdentical({odd}, s, 0.25);
    expectFastPathIdentical({even}, s, 0.0);
    expectFastPathIdentical({odd, even}, s, 0.0);
    expectFastPathIdentical({ties, even}, s, 0.0);
    expectFastPathIdentical({ties}, s, 3.0);
    expectFastPathIdentical({std::vector<double>{4.0}}, s, 0.0);
  }
}

}  // namespace
}  // namespace twofacets::stats
