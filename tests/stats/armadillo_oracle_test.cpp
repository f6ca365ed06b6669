// src/stats (and the detector's pooled t, src/detect/statistics.hpp) against Armadillo on
// fixed-seed random per-seed-like samples.
//
// Why Armadillo is an independent oracle: it shares no code with src/stats and computes each
// quantity another way. Its mean and variance are its own accumulations (arma::mean, arma::var);
// its median is its own selection; its quantile is Hyndman & Fan's type 5, mapped here onto the
// type 7 that quantileOfSorted implements (a different definition that agrees only if both are
// right); the rank statistics are counted pairwise from Armadillo matrices (U from all nx x ny
// comparisons, W+ from the Walsh sums d_i + d_j, i <= j) instead of from mid-ranks; and the
// normal tail is arma::normcdf (erfc) rather than Boost.Math. The bootstrap's resamples are
// rebuilt from the documented draw order (bootstrap.hpp: replicate by replicate, group by group,
// uniformBelow(n)) as Armadillo index vectors. Tolerances are a few ulps (relative 1e-12 where
// the summation order differs), so a wrong formula, an off-by-one in a rank or a quantile, or a
// changed draw order fails. Armadillo has no t distribution, so t statistics and degrees of
// freedom are checked here and the t tails stay with tests/t_tests_test.cpp and the property
// tests' non-central t (property/detector_prop.cpp).
#include <armadillo>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/rng.hpp"
#include "detect/statistics.hpp"
#include "stats/bootstrap.hpp"
#include "stats/descriptive.hpp"
#include "stats/holm.hpp"
#include "stats/location_bootstrap.hpp"
#include "stats/mann_whitney.hpp"
#include "stats/resampled_location.hpp"
#include "stats/t_tests.hpp"
#include "stats/wilcoxon.hpp"

namespace twofacets::stats {
namespace {

constexpr std::uint64_t kRoot = 2006;

// Per-seed summaries look like mean steps per episode: positive, right-skewed. `ties` rounds
// them to whole steps, so that rank ties and zero differences occur.
std::vector<double> perSeedSample(Rng& rng, std::size_t n, double location, double spread, bool ties) {
  std::vector<double> x(n);
  for (auto& v : x) {
    v = location * std::exp(spread * standardNormal(rng));
    if (ties) v = std::round(v);
  }
  return x;
}

arma::vec asVec(const std::vector<double>& x) { return arma::vec(x); }

double relErr(double a, double b) { return std::fabs(a - b) / std::max(1.0, std::fabs(b)); }

// Type 7 at p equals type 5 at p' with n p' + 1/2 = (n - 1) p + 1 (both 1-based positions):
// p' = ((n - 1) p + 1/2) / n. Interior p only (Armadillo reads past the end at p' = (n - 1/2) / n).
double armaType7Quantile(const arma::vec& x, double p) {
  const double n = static_cast<double>(x.n_elem);
  const arma::vec q = arma::quantile(x, arma::vec{((n - 1.0) * p + 0.5) / n});
  return q(0);
}

double armaIqm(const arma::vec& x) {
  const arma::vec s = arma::sort(x);
  const arma::uword g = x.n_elem / 4;
  return arma::mean(s.subvec(g, x.n_elem - g - 1));
}

// Sum over tie groups of t^3 - t.
double armaTieTerm(const arma::vec& x) {
  double sum = 0.0;
  for (double u : arma::vec(arma::unique(x))) {
    const auto t = static_cast<double>(arma::accu(x == u));
    sum += t * t * t - t;
  }
  return sum;
}

struct Case {
  std::size_t n;
  bool ties;
};
const std::vector<Case> kCases{{2, false}, {3, true}, {10, false}, {31, true}, {200, false}, {1000, true}};

TEST(ArmadilloOracle, MeanVarianceMedianIqmAndQuantiles) {
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-descriptive", 0);
  for (const auto& c : kCases) {
    const auto x = perSeedSample(rng, c.n, 40.0, 0.8, c.ties);
    const arma::vec a = asVec(x);
    EXPECT_LT(relErr(mean(x), arma::mean(a)), 1e-12) << "n " << c.n;
    EXPECT_LT(relErr(sampleVariance(x), arma::var(a)), 1e-12) << "n " << c.n;
    EXPECT_DOUBLE_EQ(median(x), arma::median(a)) << "n " << c.n;
    EXPECT_LT(relErr(interquartileMean(x), armaIqm(a)), 1e-12) << "n " << c.n;
    std::vector<double> sorted(x);
    std::sort(sorted.begin(), sorted.end());
    for (double p : {0.01, 0.025, 0.1, 0.25, 0.5, 0.75, 0.9, 0.975, 0.99})
      EXPECT_LT(relErr(quantileOfSorted(sorted, p), armaType7Quantile(a, p)), 1e-12) << "n " << c.n << " p " << p;
  }
}

TEST(ArmadilloOracle, WelchStatisticAndDegreesOfFreedom) {
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-welch", 0);
  for (const auto& [nx, ny] : std::vector<std::pair<std::size_t, std::size_t>>{{2, 2}, {5, 40}, {100, 100}, {300, 37}}) {
    const auto x = perSeedSample(rng, nx, 30.0, 0.5, false), y = perSeedSample(rng, ny, 35.0, 1.0, false);
    const arma::vec ax = asVec(x), ay = asVec(y);
    const double sx = arma::var(ax) / static_cast<double>(nx), sy = arma::var(ay) / static_cast<double>(ny);
    const double t = (arma::mean(ax) - arma::mean(ay)) / std::sqrt(sx + sy);
    const double df = (sx + sy) * (sx + sy) /
                      (sx * sx / static_cast<double>(nx - 1) + sy * sy / static_cast<double>(ny - 1));
    for (auto dir : {Direction::greater, Direction::less}) {
      const auto r = welchTest(x, y, dir);
      EXPECT_LT(relErr(r.t, t), 1e-12) << nx << " vs " << ny;
      EXPECT_LT(relErr(r.df, df), 1e-12) << nx << " vs " << ny;
    }
  }
}

TEST(ArmadilloOracle, PairedTIsTheOneSampleTOfTheDifferences) {
  // The A-vs-A check pairs two halves seed by seed (claims/aa.hpp); a paired t test is the
  // one-sample t of the differences, here from arma::mean and arma::stddev of a - b.
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-paired", 0);
  for (std::size_t n : {2u, 9u, 150u, 1000u}) {
    const auto a = perSeedSample(rng, n, 20.0, 0.6, false), b = perSeedSample(rng, n, 21.0, 0.6, false);
    const arma::vec d = asVec(a) - asVec(b);
    std::vector<double> diff(d.begin(), d.end());
    for (double mu0 : {0.0, -1.5}) {
      const double t = (arma::mean(d) - mu0) / (arma::stddev(d) / std::sqrt(static_cast<double>(n)));
      const auto r = oneSampleTTest(diff, mu0, Direction::less);
      EXPECT_LT(relErr(r.t, t), 1e-12) << "n " << n;
      EXPECT_EQ(r.df, static_cast<double>(n - 1));
    }
  }
}

TEST(ArmadilloOracle, DetectorPooledT) {
  // D2's central t (df = k + m - 2) of the window against the memory, from Armadillo variances.
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-pooled", 0);
  for (const auto& [m, k] : std::vector<std::pair<std::size_t, std::size_t>>{{1, 2}, {10, 10}, {40, 8}, {200, 50}}) {
    const auto memory = perSeedSample(rng, m, 5.0, 0.3, false), window = perSeedSample(rng, k, 6.0, 0.3, false);
    const arma::vec am = asVec(memory), aw = asVec(window);
    const double dm = static_cast<double>(m), dk = static_cast<double>(k);
    const double sp2 = ((dm - 1.0) * (m > 1 ? arma::var(am) : 0.0) + (dk - 1.0) * arma::var(aw)) / (dm + dk - 2.0);
    const double t = (arma::mean(aw) - arma::mean(am)) / std::sqrt(sp2 * (1.0 / dk + 1.0 / dm));
    const auto r = pooledT(memory, window);
    EXPECT_LT(relErr(r.pooledVariance, sp2), 1e-12) << m << " / " << k;
    EXPECT_LT(relErr(r.t, t), 1e-12) << m << " / " << k;
    EXPECT_EQ(r.df, static_cast<int>(m + k - 2));
  }
}

TEST(ArmadilloOracle, MannWhitneyFromPairwiseComparisons) {
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-mann-whitney", 0);
  for (const auto& [nx, ny] : std::vector<std::pair<std::size_t, std::size_t>>{{1, 3}, {12, 9}, {100, 100}, {250, 60}}) {
    const auto x = perSeedSample(rng, nx, 12.0, 0.4, true), y = perSeedSample(rng, ny, 13.0, 0.4, true);
    const arma::rowvec ax = asVec(x).t();
    const arma::vec ay = asVec(y);
    // X(j, i) = x_i, Y(j, i) = y_j: every pair once.
    const arma::mat X = arma::repmat(ax, static_cast<arma::uword>(ny), 1);
    const arma::mat Y = arma::repmat(ay, 1, static_cast<arma::uword>(nx));
    const double u = static_cast<double>(arma::accu(X > Y)) + 0.5 * static_cast<double>(arma::accu(X == Y));
    const double dx = static_cast<double>(nx), dy = static_cast<double>(ny), n = dx + dy;
    const double sigma = std::sqrt(dx * dy / 12.0 * ((n + 1.0) - armaTieTerm(arma::join_cols(ax.t(), ay)) / (n * (n - 1.0))));
    for (auto dir : {Direction::greater, Direction::less}) {
      const double z = (directionSign(dir) * (u - dx * dy / 2.0) - 0.5) / sigma;
      const auto r = mannWhitneyTest(x, y, dir);
      EXPECT_DOUBLE_EQ(r.u, u) << nx << " vs " << ny;
      EXPECT_DOUBLE_EQ(r.probabilityOfImprovement, u / (dx * dy));
      EXPECT_LT(relErr(r.z, z), 1e-12) << nx << " vs " << ny;
      EXPECT_LT(relErr(r.p, arma::normcdf(-z)), 1e-12) << nx << " vs " << ny;
    }
  }
}

TEST(ArmadilloOracle, WilcoxonFromWalshSums) {
  // W+ = #{i <= j: d_i + d_j > 0} + #{i < j: d_i + d_j = 0} / 2 over the non-zero differences,
  // which equals the mid-rank sum of |d| over d > 0 with ties (the half counts are the ties of
  // |d| across signs). Whole-number data and mu0 = 12 give both ties and dropped zeros.
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-wilcoxon", 0);
  for (std::size_t n : {3u, 15u, 120u, 400u}) {
    const auto x = perSeedSample(rng, n, 12.0, 0.3, true);
    for (double mu0 : {12.0, 10.5}) {
      const arma::vec all = asVec(x) - mu0;
      const arma::vec d = all.elem(arma::find(all != 0.0));
      const arma::uword m = d.n_elem;
      const arma::vec ones(m, arma::fill::ones);
      const arma::mat walsh = d * ones.t() + ones * d.t();
      const arma::umat upper = arma::trimatu(arma::umat(m, m, arma::fill::ones));
      const double wPlus = static_cast<double>(arma::accu((walsh > 0.0) % upper)) +
                           0.5 * static_cast<double>(arma::accu((walsh == 0.0) % upper));
      const double dm = static_cast<double>(m);
      const double sigma = std::sqrt(dm * (dm + 1.0) * (2.0 * dm + 1.0) / 24.0 - armaTieTerm(arma::abs(d)) / 48.0);
      for (auto dir : {Direction::greater, Direction::less}) {
        const double z = directionSign(dir) * (wPlus - dm * (dm + 1.0) / 4.0) / sigma;
        const auto r = wilcoxonSignedRankTest(x, mu0, dir);
        EXPECT_EQ(r.nonZero, static_cast<std::size_t>(m)) << "n " << n;
        EXPECT_DOUBLE_EQ(r.wPlus, wPlus) << "n " << n << " mu0 " << mu0;
        EXPECT_LT(relErr(r.z, z), 1e-12) << "n " << n << " mu0 " << mu0;
        EXPECT_LT(relErr(r.p, arma::normcdf(-z)), 1e-12) << "n " << n << " mu0 " << mu0;
      }
    }
  }
}

TEST(ArmadilloOracle, HolmFromSortedIndex) {
  // Holm by its definition: p~ at sorted position i = min(1, max over j <= i of (m - j) p(j)),
  // with Armadillo's stable sort index; rounded p-values give ties.
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-holm", 0);
  for (std::size_t m : {1u, 5u, 28u, 100u}) {
    std::vector<double> p(m);
    for (auto& v : p) v = std::round(uniform01(rng) * uniform01(rng) * 200.0) / 1000.0;
    const arma::vec ap = asVec(p);
    const arma::uvec order = arma::stable_sort_index(ap);
    arma::vec scaled(m), expected(m);
    for (arma::uword j = 0; j < m; ++j) scaled(j) = std::min(1.0, static_cast<double>(m - j) * ap(order(j)));
    for (arma::uword j = 0; j < m; ++j) expected(order(j)) = scaled.head(j + 1).max();
    const auto adjusted = holmAdjust(p);
    for (std::size_t i = 0; i < m; ++i) EXPECT_EQ(adjusted[i], expected(i)) << "m " << m << " i " << i;
  }
}

// The resample indices the bootstrap draws (bootstrap.hpp's order), one column per replicate
// and group: column r * groups + k holds group k's indices of replicate r.
arma::umat drawIndices(Rng& rng, const std::vector<std::size_t>& sizes, std::size_t replicates) {
  std::size_t longest = 0;
  for (auto s : sizes) longest = std::max(longest, s);
  arma::umat idx(longest, replicates * sizes.size(), arma::fill::zeros);
  for (std::size_t r = 0; r < replicates; ++r)
    for (std::size_t k = 0; k < sizes.size(); ++k)
      for (std::size_t v = 0; v < sizes[k]; ++v) idx(v, r * sizes.size() + k) = uniformBelow(rng, sizes[k]);
  return idx;
}

arma::vec resample(const arma::vec& x, const arma::umat& idx, std::size_t column) {
  return x.elem(idx.col(column).head(x.n_elem));
}

TEST(ArmadilloOracle, PercentileBootstrapOfTheMeanMatchesArmadilloQuantiles) {
  Rng data = makeStream(kRoot, "stats_tests", "armadillo-bootstrap-data", 0);
  const auto x = perSeedSample(data, 60, 25.0, 0.7, false);
  const arma::vec ax = asVec(x);
  const std::size_t b = 2000;
  for (double confidence : {0.9, 0.95}) {
    Rng ours = makeStream(kRoot, "stats_tests", "armadillo-bootstrap", 0);
    Rng oracle = makeStream(kRoot, "stats_tests", "armadillo-bootstrap", 0);
    const auto ci = percentileBootstrap(x, [](std::span<double> s) { return mean(s); }, b, confidence, ours);
    const arma::umat idx = drawIndices(oracle, {x.size()}, b);
    arma::vec reps(b);
    for (std::size_t r = 0; r < b; ++r) reps(r) = arma::mean(resample(ax, idx, r));
    EXPECT_LT(relErr(ci.low, armaType7Quantile(reps, (1.0 - confidence) / 2.0)), 1e-12);
    EXPECT_LT(relErr(ci.high, armaType7Quantile(reps, (1.0 + confidence) / 2.0)), 1e-12);
  }
}

TEST(ArmadilloOracle, StratifiedLocationDifferenceReplicatesAndInterval) {
  // The claims' fast path (location_bootstrap.hpp) for a difference of two groups' means or
  // medians, rebuilt with Armadillo resamples; then its percentile interval.
  Rng data = makeStream(kRoot, "stats_tests", "armadillo-strata-data", 0);
  const std::vector<std::vector<double>> groups{perSeedSample(data, 41, 30.0, 0.6, true),
                                                perSeedSample(data, 64, 26.0, 0.9, true)};
  const arma::vec g0 = asVec(groups[0]), g1 = asVec(groups[1]);
  const std::size_t b = 1500;
  for (auto s : {LocationStatistic::mean, LocationStatistic::median}) {
    Rng ours = makeStream(kRoot, "stats_tests", "armadillo-strata", 0);
    Rng oracle = makeStream(kRoot, "stats_tests", "armadillo-strata", 0);
    auto reps = locationDifferenceReplicates(groups, s, 0.0, b, ours);
    const arma::umat idx = drawIndices(oracle, {groups[0].size(), groups[1].size()}, b);
    arma::vec expected(b);
    for (std::size_t r = 0; r < b; ++r) {
      const arma::vec a = resample(g0, idx, 2 * r), c = resample(g1, idx, 2 * r + 1);
      expected(r) = s == LocationStatistic::mean ? arma::mean(a) - arma::mean(c) : arma::median(a) - arma::median(c);
    }
    ASSERT_EQ(reps.size(), b);
    for (std::size_t r = 0; r < b; ++r) ASSERT_LT(relErr(reps[r], expected(r)), 1e-12) << "replicate " << r;
    const auto ci = percentileInterval(reps, 0.95);
    EXPECT_LT(relErr(ci.low, armaType7Quantile(expected, 0.025)), 1e-12);
    EXPECT_LT(relErr(ci.high, armaType7Quantile(expected, 0.975)), 1e-12);
  }
}

TEST(ArmadilloOracle, CountEncodedResampleLocations) {
  // The curves' bands (resampled_location.hpp) on non-integer data, against the expanded
  // resample's Armadillo mean, median and trimmed mean.
  Rng rng = makeStream(kRoot, "stats_tests", "armadillo-resampled", 0);
  for (std::size_t n : {1u, 6u, 33u, 200u}) {
    const auto values = perSeedSample(rng, n, 50.0, 0.5, false);
    const arma::vec av = asVec(values);
    const arma::uvec sortIdx = arma::stable_sort_index(av);
    const std::vector<std::uint32_t> order(sortIdx.begin(), sortIdx.end());
    const std::size_t b = 40;
    std::vector<std::uint32_t> counts(n * b, 0);
    const arma::umat idx = drawIndices(rng, {n}, b);
    for (std::size_t r = 0; r < b; ++r)
      for (std::size_t k = 0; k < n; ++k) ++counts[idx(k, r) * b + r];
    const auto loc = resampledLocations(values, order, counts, b);
    for (std::size_t r = 0; r < b; ++r) {
      const arma::vec e = resample(av, idx, r);
      EXPECT_LT(relErr(loc.mean[r], arma::mean(e)), 1e-12) << "n " << n << " r " << r;
      EXPECT_DOUBLE_EQ(loc.median[r], arma::median(e)) << "n " << n << " r " << r;
      EXPECT_LT(relErr(loc.iqm[r], armaIqm(e)), 1e-12) << "n " << n << " r " << r;
    }
  }
}

}  // namespace
}  // namespace twofacets::stats
