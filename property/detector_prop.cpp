// D1-D5 (detect/detector.hpp, detect/statistics.hpp) and detect/calibration.hpp: the change
// detector's level and power on Gaussian streams, its zero-variance cases, the detector class
// against the free functions, and Figure 7's test as printed.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include <boost/math/distributions/non_central_t.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "core/error.hpp"
#include "detect/calibration.hpp"
#include "detect/detector.hpp"
#include "detect/statistics.hpp"
#include "generators.hpp"

namespace twofacets {
namespace {

using prop::genReal;

constexpr std::int64_t kTrials = 100000;
constexpr int kMemory = 10;
constexpr double kConfidence = 0.999;
constexpr std::uint64_t kSeed = 20061218;
const double kAlphas[] = {0.01, 0.05, 0.1};

CalibrationParams cell(DetectorTest variant, double alpha, int window, std::uint64_t seed, double shift = 0) {
  CalibrationParams p;
  p.variant = variant;
  p.alpha = alpha;
  p.window = window;
  p.memory = kMemory;
  p.trials = kTrials;
  p.seed = seed;
  p.shift = shift;
  return p;
}

// Power of the two-sided pooled two-sample t test of k against m observations at level alpha
// when the means differ by d standard deviations: the non-central t with df = k + m - 2 and
// ncp = d / sqrt(1/k + 1/m) falls outside +-t_{df, 1-alpha/2} (computed here from Boost.Math,
// not by the tCritical under test).
double theoreticalPower(double alpha, int k, int m, double d) {
  const int df = k + m - 2;
  const double c = boost::math::quantile(boost::math::complement(boost::math::students_t(df), alpha / 2));
  const boost::math::non_central_t dist(df, d / std::sqrt(1.0 / k + 1.0 / m));
  return boost::math::cdf(boost::math::complement(dist, c)) + boost::math::cdf(dist, -c);
}

bool calibratedRejectsOn(std::span<const double> memory, std::span<const double> window, double alpha,
                         ZeroVariance zero) {
  const int df = static_cast<int>(memory.size() + window.size()) - 2;
  return calibratedRejects(pooledT(memory, window), tCritical(alpha, df), zero);
}

// Observations of any scale up to 1e100 (beyond about 1e150 squared deviations overflow).
rc::Gen<double> genObservation() {
  return rc::gen::weightedOneOf<double>(
      {{4, genReal(-10, 10)},
       {2, prop::genDyadic()},
       {1, rc::gen::element(0.0, 1e100, -1e100, 1e-300, 0.1, 1.0 / 3, -2000.0)}});
}

}  // namespace

// ---- Level and power of the calibrated test (fixed seeds, 100,000 trials per cell) ----------

TEST(CalibratedDetector, UnderStationarityItsFalsePositiveRateMatchesAlpha) {
  // Every (alpha, k) cell: the 99.9% Clopper-Pearson interval of the observed rejection rate
  // over 100,000 independent stationary streams (random mean and sd per stream) contains alpha.
  std::uint64_t seed = kSeed;
  std::printf("calibrated false-positive rate, m = %d, %lld trials per cell\n", kMemory,
              static_cast<long long>(kTrials));
  std::printf("alpha,window,rejections,rate,ci999_low,ci999_high\n");
  for (double alpha : kAlphas)
    for (int k = 1; k <= 10; ++k) {
      const CalibrationResult r = calibrate(cell(DetectorTest::Calibrated, alpha, k, seed++));
      const ProportionInterval ci = clopperPearson(r.rejections, static_cast<std::uint64_t>(kTrials), kConfidence);
      std::printf("%g,%d,%llu,%.5f,%.5f,%.5f\n", alpha, k, static_cast<unsigned long long>(r.rejections), r.rate,
                  ci.low, ci.high);
      EXPECT_TRUE(ci.contains(alpha)) << "alpha " << alpha << ", k " << k << ": rate " << r.rate << ", 99.9% CI ["
                                      << ci.low << ", " << ci.high << "]";
    }
}

TEST(CalibratedDetector, ItsPowerAgainstAMeanShiftMatchesThePooledTTest) {
  // A shift of d standard deviations in the window: the 99.9% Clopper-Pearson interval of the
  // observed rejection rate contains the non-central t power.
  std::uint64_t seed = kSeed + 1000;
  std::printf("calibrated power, m = %d, %lld trials per cell\n", kMemory, static_cast<long long>(kTrials));
  std::printf("d,alpha,window,rate,theory,ci999_low,ci999_high\n");
  for (double d : {0.5, 1.0, 2.0})
    for (double alpha : kAlphas)
      for (int k = 1; k <= 10; ++k) {
        const CalibrationResult r = calibrate(cell(DetectorTest::Calibrated, alpha, k, seed++, d));
        const double power = theoreticalPower(alpha, k, kMemory, d);
        const ProportionInterval ci = clopperPearson(r.rejections, static_cast<std::uint64_t>(kTrials), kConfidence);
        std::printf("%g,%g,%d,%.5f,%.5f,%.5f,%.5f\n", d, alpha, k, r.rate, power, ci.low, ci.high);
        EXPECT_TRUE(ci.contains(power)) << "d " << d << ", alpha " << alpha << ", k " << k << ": rate " << r.rate
                                        << ", theory " << power << ", 99.9% CI [" << ci.low << ", " << ci.high << "]";
      }
}

TEST(PrintedDetector, ItsFalsePositiveRateOnStationaryStreamsIsRecorded) {
  // An audit, not an assertion: Figure 7's test on the window's deviations from the memorised
  // value (Y_i = o_i - mean(memory)). Its threshold scales as Var^2 while |X| scales as sd, so
  // its rate depends on the streams' scale, not on alpha alone.
  std::uint64_t seed = kSeed + 2000;
  std::printf("as-printed false-positive rate, Y = window - mean(memory), m = %d, %lld trials\n", kMemory,
              static_cast<long long>(kTrials));
  std::printf("alpha");
  for (int k = 2; k <= 10; ++k) std::printf(",k=%d", k);
  std::printf("\n");
  for (double alpha : kAlphas) {
    std::printf("%g", alpha);
    for (int k = 2; k <= 10; ++k) {
      const CalibrationResult r = calibrate(cell(DetectorTest::AsPrinted, alpha, k, seed++));
      EXPECT_GE(r.rate, 0.0);
      EXPECT_LE(r.rate, 1.0);
      std::printf(",%.4f", r.rate);
    }
    std::printf("\n");
  }
}

// Issue 21 item 10: at one fixed scale per stream, the printed test's rate falls as the scale
// grows (its bound is in the fourth power of the unit, its statistic in the first), while the
// calibrated test keeps its level at every scale. Bounds at the 1 - 1e-6 Clopper-Pearson level.
TEST(PrintedDetector, ItsRateFallsWithTheStreamsScaleWhileTheCalibratedTestsDoesNot) {
  constexpr double kStrict = 1 - 1e-6;
  const double sds[] = {0.1, 0.3, 1, 3, 10};
  std::uint64_t seed = kSeed + 3000;
  ProportionInterval previous{1, 1};
  for (double sd : sds) {
    CalibrationParams printed = cell(DetectorTest::AsPrinted, 0.05, 3, seed++);
    printed.sd = sd;
    const CalibrationResult r = calibrate(printed);
    const auto ci = clopperPearson(r.rejections, static_cast<std::uint64_t>(kTrials), kStrict);
    std::printf("as-printed, alpha 0.05, k 3, sd %g: rate %.5f\n", sd, r.rate);
    EXPECT_LT(ci.high, previous.low) << "sd " << sd << ": rate " << r.rate << " not below the previous scale's";
    previous = ci;
    CalibrationParams calibrated = cell(DetectorTest::Calibrated, 0.05, 3, seed++);
    calibrated.sd = sd;
    const CalibrationResult c = calibrate(calibrated);
    EXPECT_TRUE(clopperPearson(c.rejections, static_cast<std::uint64_t>(kTrials), kStrict).contains(0.05))
        << "calibrated at sd " << sd << ": rate " << c.rate;
  }
  // The calibrated statistic is scale-free: on the same draws it rejects the same streams.
  CalibrationParams small = cell(DetectorTest::Calibrated, 0.05, 3, kSeed + 4000), large = small;
  small.sd = 0.1;
  large.sd = 10;
  EXPECT_EQ(calibrate(small).rejections, calibrate(large).rejections);
}

// A fixed scale replaces the drawn sd and nothing else: the same stream's draws, so the
// standardised observations are the default's.
TEST(GaussianStream, AFixedScaleKeepsTheStreamsDraws) {
  std::vector<double> mixed(13), fixed(13);
  Rng a = makeStream(kSeed, "calibrate", "test", 0), b = makeStream(kSeed, "calibrate", "test", 0);
  for (int i = 0; i < 50; ++i) {
    const StreamDraw d = drawGaussianStream(a, mixed);
    const StreamDraw f = drawGaussianStream(b, fixed, 2.5);
    ASSERT_EQ(f.mean, d.mean);
    ASSERT_EQ(f.sd, 2.5);
    for (std::size_t j = 0; j < mixed.size(); ++j)
      ASSERT_NEAR((fixed[j] - f.mean) / 2.5, (mixed[j] - d.mean) / d.sd, 1e-9 * (1 + std::abs(mixed[j] - d.mean) / d.sd));
  }
  CalibrationParams bad = cell(DetectorTest::AsPrinted, 0.05, 3, kSeed);
  for (double sd : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    bad.sd = sd;
    EXPECT_THROW(validate(bad), InputError) << sd;
  }
}

TEST(ClopperPearson, MatchesHandWorkedIntervals) {
  // x = 0: [0, 1 - (0.025)^(1/n)]; x = n: [(0.025)^(1/n), 1]; x = 5 of 10 (95%): [0.18709, 0.81291].
  const auto none = clopperPearson(0, 10, 0.95);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 1 - std::pow(0.025, 0.1), 1e-12);
  const auto all = clopperPearson(10, 10, 0.95);
  EXPECT_NEAR(all.low, std::pow(0.025, 0.1), 1e-12);
  EXPECT_EQ(all.high, 1.0);
  const auto half = clopperPearson(5, 10, 0.95);
  EXPECT_NEAR(half.low, 0.187086, 1e-6);
  EXPECT_NEAR(half.high, 0.812914, 1e-6);
}

RC_GTEST_PROP(ClopperPearson, TheIntervalContainsTheObservedRateAndWidensWithConfidence, ()) {
  const auto n = *rc::gen::inRange<std::uint64_t>(1, 1000000);
  const auto x = *rc::gen::inRange<std::uint64_t>(0, n + 1);
  const double conf = *genReal(0.5, 0.999);
  const auto ci = clopperPearson(x, n, conf);
  const auto wider = clopperPearson(x, n, 1 - (1 - conf) / 10);
  const double rate = static_cast<double>(x) / static_cast<double>(n);
  RC_ASSERT(ci.low <= rate + 1e-12);
  RC_ASSERT(ci.high >= rate - 1e-12);
  RC_ASSERT(wider.low <= ci.low);
  RC_ASSERT(wider.high >= ci.high);
}

// ---- Zero variance (A9) --------------------------------------------------------------------

RC_GTEST_PROP(ZeroVariance, AConstantStreamNeverRejects, ()) {
  // Any finite constant, 1e300 and the largest double included.
  const double c = *rc::gen::weightedOneOf<double>(
      {{3, genObservation()}, {1, rc::gen::element(1e300, -1e300, std::numeric_limits<double>::max())}});
  const int k = *rc::gen::inRange(1, 65), m = *rc::gen::inRange(2, 40);
  const double alpha = *genReal(0.001, 0.999);
  const std::vector<double> memory(static_cast<std::size_t>(m), c), window(static_cast<std::size_t>(k), c);
  RC_ASSERT(!calibratedRejectsOn(memory, window, alpha, ZeroVariance::Limit));
  RC_ASSERT(!calibratedRejectsOn(memory, window, alpha, ZeroVariance::Never));
}

RC_GTEST_PROP(ZeroVariance, AConstantMemoryAndADifferentConstantWindowRejectUnderLimit, ()) {
  const double c = *genObservation(), d = *genObservation();
  RC_PRE(c != d);
  const int k = *rc::gen::inRange(1, 65), m = *rc::gen::inRange(2, 40);
  const double alpha = *genReal(0.001, 0.999);
  const std::vector<double> memory(static_cast<std::size_t>(m), c), window(static_cast<std::size_t>(k), d);
  RC_ASSERT(calibratedRejectsOn(memory, window, alpha, ZeroVariance::Limit));
}

RC_GTEST_PROP(ZeroVariance, AConstantMemoryAndADifferentConstantWindowNeverRejectUnderNever, ()) {
  // Both samples are constant, so the pooled variance is zero and "never" must not test.
  const double c = *genObservation(), d = *genObservation();
  RC_PRE(c != d);
  const int k = *rc::gen::inRange(1, 65), m = *rc::gen::inRange(2, 40);
  const double alpha = *genReal(0.001, 0.999);
  const std::vector<double> memory(static_cast<std::size_t>(m), c), window(static_cast<std::size_t>(k), d);
  RC_ASSERT(!calibratedRejectsOn(memory, window, alpha, ZeroVariance::Never));
}

TEST(ZeroVariance, TenZerosThenThreeTimesOneTenthNeverRejectUnderNever) {
  // The spec's sizes (m = 10, k = 3) with both samples constant. In floating point
  // 0.1 + 0.1 + 0.1 = 0.30000000000000004, whose third is 0.10000000000000002: a window mean
  // taken by summing differs from the window's value, and deviations from it would leave a
  // spurious variance near 1e-34 (t near 1e16), which "never" would then test and reject.
  const std::vector<double> memory(10, 0.0), window(3, 0.1);
  EXPECT_EQ(pooledT(memory, window).pooledVariance, 0.0);
  EXPECT_FALSE(calibratedRejectsOn(memory, window, 0.05, ZeroVariance::Never));
  EXPECT_TRUE(calibratedRejectsOn(memory, window, 0.05, ZeroVariance::Limit));
}

// ---- The detector class against the free functions -----------------------------------------

RC_GTEST_PROP(Detector, ObserveDecidesAsTheFreeFunctionsOnTheHeldObservations, ()) {
  // Random observations, test requests and clears on a few pairs: whenever observe tests (a
  // full sample and testNow), its answer is the free functions' on the pair's history, which
  // holds the latest targets (calibrated) or target - Q (as printed).
  DetectorParams p;
  p.enabled = true;
  p.test = *rc::gen::element(DetectorTest::Calibrated, DetectorTest::AsPrinted);
  p.alpha = *rc::gen::element(0.01, 0.05, 0.3);
  p.window = *rc::gen::inRange(1, 8);
  p.memory = *rc::gen::inRange(p.window >= 3 ? 1 : 3 - p.window, 12);
  p.zeroVariance = *rc::gen::element(ZeroVariance::Limit, ZeroVariance::Never);
  const std::size_t pairs = *rc::gen::inRange<std::size_t>(1, 4);
  Detector detector(pairs, p);
  const double critical = tCritical(p.alpha, p.window + p.memory - 2);
  const double zHalf = normalQuantileHalfAlpha(p.alpha);
  std::vector<std::vector<double>> held(pairs);
  std::vector<std::vector<double>> lastTarget(pairs);  // empty or the pair's last target
  const auto cap = static_cast<std::size_t>(detector.sampleSize());
  RC_ASSERT(cap == static_cast<std::size_t>(p.test == DetectorTest::Calibrated ? p.window + p.memory : p.window));
  const int steps = *rc::gen::inRange(0, 200);
  int tests = 0;
  for (int i = 0; i < steps; ++i) {
    const auto pair = *rc::gen::inRange<std::size_t>(0, pairs);
    if (*rc::gen::weightedElement<int>({{1, 1}, {30, 0}}) == 1) {
      detector.clear(pair);
      held[pair].clear();
      continue;
    }
    // Mostly the pair's previous target again, so that runs of a whole sample of the same
    // double occur (the ring is then left as it is), and signed zeros, equal but not the same.
    const double fresh = *rc::gen::weightedOneOf<double>(
        {{4, genReal(-5, 5)}, {1, rc::gen::just(1.0)}, {1, rc::gen::element(0.0, -0.0)}});
    const bool again = !lastTarget[pair].empty() && *rc::gen::weightedElement<int>({{3, 1}, {1, 0}}) == 1;
    const double target = again ? lastTarget[pair].front() : fresh;
    lastTarget[pair] = {target};
    const double qBefore = *genReal(-5, 5);
    const bool testNow = *rc::gen::arbitrary<bool>();
    held[pair].push_back(p.test == DetectorTest::Calibrated ? target : target - qBefore);
    if (held[pair].size() > cap) held[pair].erase(held[pair].begin());
    const bool got = detector.observe(pair, target, qBefore, testNow);
    const std::vector<double> history = detector.history(pair);  // bit for bit, signed zeros too
    RC_ASSERT(history.size() == held[pair].size());
    RC_ASSERT(std::memcmp(history.data(), held[pair].data(), history.size() * sizeof(double)) == 0);
    bool expected = false;
    if (testNow && held[pair].size() == cap) {
      ++tests;
      const std::span<const double> all(held[pair]);
      const auto m = static_cast<std::size_t>(p.memory);
      expected = p.test == DetectorTest::AsPrinted
                     ? printedTest(all, zHalf).rejects
                     : calibratedRejects(pooledT(all.first(m), all.subspan(m)), critical, p.zeroVariance);
    }
    RC_ASSERT(got == expected);
  }
  RC_CLASSIFY(tests > 0, "tested");
}

// ---- Figure 7 as printed (D4) --------------------------------------------------------------

TEST(PrintedTest, FollowsFigure7OnAHandWorkedSampleThatDoesNotReject) {
  // Y = (1, 2, 3), alpha = 0.05: X = 6, Var* = 14, Var = 14 / 2 = 7,
  // threshold = (sqrt(3) * Phi^-1(0.025) * 7)^2 = 3 * 1.959963985^2 * 49 = 564.69445,
  // |X| = 6 is below it.
  const double z = normalQuantileHalfAlpha(0.05);
  EXPECT_NEAR(z, -1.959963984540054, 1e-12);
  const std::vector<double> y{1, 2, 3};
  const PrintedTest r = printedTest(y, z);
  EXPECT_EQ(r.x, 6.0);
  EXPECT_EQ(r.variance, 7.0);
  EXPECT_NEAR(r.threshold, 3 * 1.959963984540054 * 1.959963984540054 * 49, 1e-9);
  EXPECT_NEAR(r.threshold, 564.694447, 1e-5);
  EXPECT_FALSE(r.rejects);
}

TEST(PrintedTest, FollowsFigure7OnAHandWorkedSampleThatRejects) {
  // Y = (0.1, 0.1, 0.1), alpha = 0.05: X = 0.3, Var* = 0.03, Var = 0.015,
  // threshold = 3 * 1.959963985^2 * 0.015^2 = 0.00259298, and |X| = 0.3 exceeds it: small
  // deviations are "changes" because the threshold squares a variance.
  const PrintedTest r = printedTest(std::vector<double>{0.1, 0.1, 0.1}, normalQuantileHalfAlpha(0.05));
  EXPECT_NEAR(r.x, 0.3, 1e-15);
  EXPECT_NEAR(r.variance, 0.015, 1e-15);
  EXPECT_NEAR(r.threshold, 0.0025929, 1e-7);
  EXPECT_TRUE(r.rejects);
}

TEST(PrintedTest, FollowsFigure7WithTheSignOfYIgnoredAndNOfTwo) {
  // Y = (-2, 4), alpha = 0.1: X = 2, Var* = 20, Var = 20, threshold = 2 * 1.644853627^2 * 400
  // = 2164.4... ; |X| = 2 does not exceed it.
  const PrintedTest r = printedTest(std::vector<double>{-2, 4}, normalQuantileHalfAlpha(0.1));
  EXPECT_EQ(r.x, 2.0);
  EXPECT_EQ(r.variance, 20.0);
  EXPECT_NEAR(r.threshold, 2 * 1.6448536269514722 * 1.6448536269514722 * 400, 1e-9);
  EXPECT_FALSE(r.rejects);
}

TEST(PrintedTest, ASingleObservationNeverRejects) {
  // n = 1: Var = Var* / 0; the test is undefined and does not reject.
  const PrintedTest r = printedTest(std::vector<double>{1e6}, normalQuantileHalfAlpha(0.05));
  EXPECT_FALSE(r.rejects);
}

RC_GTEST_PROP(PrintedTest, ItComputesFigure7sSumVarianceAndSquaredThreshold, ()) {
  // X = sum Y, Var = sum Y^2 / (n - 1), threshold = (sqrt(n) Phi^-1(alpha/2) Var)^2,
  // reject iff |X| > threshold, for any window of n >= 2 deviations.
  const auto n = *rc::gen::inRange<std::size_t>(2, 65);
  const auto y = *rc::gen::container<std::vector<double>>(n, genReal(-100, 100));
  const double alpha = *genReal(0.001, 0.999);
  const double z = boost::math::quantile(boost::math::normal(), alpha / 2);
  double x = 0, sq = 0;
  for (double v : y) {
    x += v;
    sq += v * v;
  }
  const double var = sq / static_cast<double>(n - 1);
  const double threshold = static_cast<double>(n) * z * z * var * var;
  const PrintedTest r = printedTest(y, z);
  RC_ASSERT(std::fabs(r.x - x) <= 1e-12 * std::max(1.0, sq));
  RC_ASSERT(std::fabs(r.variance - var) <= 1e-12 * std::max(1.0, var));
  RC_ASSERT(std::fabs(r.threshold - threshold) <= 1e-12 * std::max(1.0, threshold));
  // The decision, away from a tie at the rounding level:
  if (std::fabs(std::fabs(x) - threshold) > 1e-9 * std::max(1.0, threshold))
    RC_ASSERT(r.rejects == (std::fabs(x) > threshold));
}

}  // namespace twofacets
