// src/claims/power.hpp and aa.hpp: power by simulation, the stated alternative and the minimal
// detectable effect (checked against fresh samples), and A-vs-A calibration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "claims/aa.hpp"
#include "claims/power.hpp"
#include "claims/significance.hpp"

namespace twofacets::claims {
namespace {

std::vector<double> normals(Rng& rng, std::size_t n, double mu) {
  std::vector<double> x(n);
  for (auto& v : x) v = mu + standardNormal(rng);
  return x;
}

Claim compareClaim(claims::Test test, double minEffect) {
  Claim c;
  c.id = "power-test";
  c.kind = Kind::compare;
  c.test = test;
  c.direction = Direction::greater;
  c.minEffect = minEffect;
  return c;
}

TEST(Power, MatchesNormalTheoryForWelch) {
  // Two groups of 50 from N(0, 1), true shift 0.5: the one-sided 5% t test has power
  // Phi(0.5 / sqrt(2 / 50) - 1.645) = Phi(0.855) = 0.80 under normal theory.
  Rng data = makeStream(2006, "stats_tests", "power-data", 0);
  const auto a = normals(data, 50, 0.0), b = normals(data, 50, 0.0);
  Rng rng = makeStream(2006, "stats_tests", "power", 0);
  const auto p = simulatePower(compareClaim(claims::Test::welch, 0.0), a, b, 0.05, 0.5, 2000, rng);
  EXPECT_EQ(p.replicates, 2000u);
  EXPECT_NEAR(p.power, 0.80, 0.05);
}

TEST(Power, AtTheBoundaryItIsTheTestsSize) {
  Rng data = makeStream(2006, "stats_tests", "size-data", 0);
  const auto a = normals(data, 40, 3.0), b = normals(data, 40, -1.0);  // centring removes the gap
  for (claims::Test t : {claims::Test::welch, claims::Test::mannWhitney}) {
    Rng rng = makeStream(2006, "stats_tests", "size", 0);
    EXPECT_NEAR(simulatePower(compareClaim(t, 0.0), a, b, 0.05, 0.0, 2000, rng).power, 0.05, 0.02);
    Rng again = makeStream(2006, "stats_tests", "size", 0);  // the boundary moves with min_effect
    EXPECT_NEAR(simulatePower(compareClaim(t, 0.7), a, b, 0.05, 0.0, 2000, again).power, 0.05, 0.02);
  }
  // One-sample tests: the symmetrised population has its location exactly at the threshold.
  Claim c;
  c.id = "power-threshold";
  c.kind = Kind::threshold;
  c.threshold = 10.0;
  c.direction = Direction::less;
  for (claims::Test t : {claims::Test::t, claims::Test::wilcoxon}) {
    c.test = t;
    Rng rng = makeStream(2006, "stats_tests", "size1", 0);
    EXPECT_NEAR(simulatePower(c, a, {}, 0.05, 0.0, 2000, rng).power, 0.05, 0.02);
  }
}

TEST(AaCheck, CalibratedTestsStayWithinTheBound) {
  Rng data = makeStream(2006, "stats_tests", "aa-data", 0);
  const auto a = normals(data, 200, 7.0);
  for (claims::Test t : {claims::Test::welch, claims::Test::mannWhitney, claims::Test::t, claims::Test::wilcoxon}) {
    Claim c = compareClaim(t, 0.0);
    Rng rng = makeStream(2006, "stats_tests", "aa", 0);
    const auto o = aaCheck(c, a, 0.05, 1000, rng);
    EXPECT_EQ(o.nPerHalf, 100u);
    EXPECT_EQ(o.repeats, 1000u);
    EXPECT_NEAR(o.rate, 0.05, 0.025) << testName(t);
    EXPECT_TRUE(o.withinBound) << testName(t);
    EXPECT_LE(o.exact.low, o.rate);
    EXPECT_GE(o.exact.high, o.rate);
    EXPECT_DOUBLE_EQ(o.bound, 0.05 + 3 * o.se);
  }
}

TEST(AaCheck, SameStreamSameResult) {
  Rng data = makeStream(2006, "stats_tests", "aa-data", 1);
  const auto a = normals(data, 31, 0.0);  // odd: one seed left out per split
  Rng r1 = makeStream(2006, "stats_tests", "aa-same", 0), r2 = makeStream(2006, "stats_tests", "aa-same", 0);
  const Claim c = compareClaim(claims::Test::welch, 0.0);
  EXPECT_EQ(aaCheck(c, a, 0.05, 300, r1).rejections, aaCheck(c, a, 0.05, 300, r2).rejections);
  EXPECT_EQ(aaCheck(c, a, 0.05, 1, r1).nPerHalf, 15u);
}


// ---- The power at the stated alternative and the MDE against fresh samples (issue 13) ----
// A synthetic population with a known true effect: for compare claims a = Q + 3 and b = Q,
// whose centred pool is Q twice; for one-sample claims a = reference + 3 + S with S
// symmetric about 0, whose symmetrised pool is S twice. So the population the power
// simulation resamples is exactly Q (or S), and fresh experiments drawn from it with another
// stream, run through the claim's real test against its boundary, must reject at the rates
// the analysis states: (a) the size at the boundary, (b) the stated power at the stated
// alternative, (c) 0.8 at the MDE. Each bound is at p <= 1e-6 for the difference of two
// binomial proportions (stated from R replicates, observed from M trials).

constexpr double kZ = 4.8916;  // two-sided normal quantile at 1e-6
constexpr std::size_t kReplicates = 10000, kTrials = 10000;

// The largest |stated - observed| the two binomial estimates allow at p <= 1e-6.
double twoBinomialBound(double p) {
  const double q = std::clamp(p, 0.01, 0.99);
  return kZ * std::sqrt(q * (1 - q) * (1.0 / kReplicates + 1.0 / kTrials));
}

struct Synthetic {
  Claim claim;
  std::vector<double> a, b, population;
};

Synthetic syntheticCompare(claims::Test test, Direction direction, double minEffect, std::size_t n) {
  Synthetic s;
  s.claim = compareClaim(test, minEffect);
  s.claim.direction = direction;
  Rng rng = makeStream(2006, "power_aa", "population", n);
  for (std::size_t i = 0; i < n; ++i) s.population.push_back(std::exp(0.75 * standardNormal(rng)));  // skewed
  for (double v : s.population) s.a.push_back(v + 3.0);
  s.b = s.population;
  return s;
}

Synthetic syntheticOneSample(claims::Test test, Direction direction, double minEffect, std::size_t half) {
  Synthetic s;
  s.claim.id = "power-one-sample";
  s.claim.kind = Kind::threshold;
  s.claim.threshold = 10.0;
  s.claim.test = test;
  s.claim.direction = direction;
  s.claim.minEffect = minEffect;
  Rng rng = makeStream(2006, "power_aa", "symmetric", half);
  for (std::size_t i = 0; i < half; ++i) {
    const double v = std::exp(0.5 * standardNormal(rng));  // heavy-ish tails, symmetric after mirroring
    s.population.push_back(v);
    s.population.push_back(-v);
  }
  for (double v : s.population) s.a.push_back(10.0 + 3.0 + v);
  return s;
}

void checkAgainstFreshSamples(const Synthetic& s) {
  SCOPED_TRACE(std::string(testName(s.claim.test)) + " " + std::string(directionName(s.claim.direction)) +
               " min_effect " + std::to_string(s.claim.minEffect));
  const double sign = directionSign(s.claim.direction);
  Rng powerRng = makeStream(2006, "power_aa", "analysis", 0);
  const auto pa = analysePower(s.claim, s.a, s.b, 0.05, kReplicates, powerRng);
  ASSERT_TRUE(std::isfinite(pa.mde));
  // The rule: min_effect + 0.5 s beyond the boundary, s the (pooled) per-seed sd; never the null.
  EXPECT_DOUBLE_EQ(pa.alternative, sign * (s.claim.minEffect + 0.5 * pa.sd));
  EXPECT_GT(pa.sd, 0.0);
  EXPECT_GT(sign * pa.mde, s.claim.minEffect);
  const std::size_t nB = s.b.size();

  Rng fresh = makeStream(2006, "power_aa", "fresh", 0);
  const auto atBoundary = knownEffectCheck(s.claim, s.population, s.a.size(), nB, sign * s.claim.minEffect, 0.05,
                                           kTrials, 1 - 1e-6, fresh);
  const auto atAlternative =
      knownEffectCheck(s.claim, s.population, s.a.size(), nB, pa.alternative, 0.05, kTrials, 1 - 1e-6, fresh);
  const auto atMde = knownEffectCheck(s.claim, s.population, s.a.size(), nB, pa.mde, 0.05, kTrials, 1 - 1e-6, fresh);

  // (a) At the boundary the rate is the size: the level, and what the simulation gives there.
  Rng sizeRng = makeStream(2006, "power_aa", "size", 0);
  const auto size = simulatePower(s.claim, s.a, s.b, 0.05, 0.0, kReplicates, sizeRng);
  EXPECT_TRUE(atBoundary.exact.contains(0.05)) << atBoundary.rate;
  EXPECT_LE(std::fabs(size.power - atBoundary.rate), twoBinomialBound(0.05)) << size.power << " " << atBoundary.rate;
  // (b) At the stated alternative the rate is the stated power, which is not the size.
  EXPECT_LE(std::fabs(pa.atAlternative.power - atAlternative.rate), twoBinomialBound(pa.atAlternative.power))
      << "stated " << pa.atAlternative.power << ", fresh " << atAlternative.rate;
  EXPECT_GT(pa.atAlternative.power - size.power, twoBinomialBound(0.5)) << "the power would be the size";
  // The check has teeth: the power computed at min_effect (excess 0), as before issue 13,
  // would fail (b).
  EXPECT_GT(std::fabs(size.power - atAlternative.rate), twoBinomialBound(size.power));
  // (c) At the MDE the rate is 0.8.
  EXPECT_LE(std::fabs(atMde.rate - kMdePower), twoBinomialBound(kMdePower)) << "fresh rate at the MDE " << atMde.rate;
}

TEST(PowerAgainstFreshSamples, CompareClaims) {
  for (claims::Test t : {claims::Test::welch, claims::Test::mannWhitney})
    for (Direction d : {Direction::greater, Direction::less})
      for (double minEffect : {0.0, 0.3}) checkAgainstFreshSamples(syntheticCompare(t, d, minEffect, 40));
}

TEST(PowerAgainstFreshSamples, OneSampleClaims) {
  for (claims::Test t : {claims::Test::t, claims::Test::wilcoxon})
    for (Direction d : {Direction::greater, Direction::less})
      for (double minEffect : {0.0, 0.3}) checkAgainstFreshSamples(syntheticOneSample(t, d, minEffect, 13));
}

// ---- The MDE search: monotonicity, the same stream, normal theory, degenerate cases -------

Claim claimFor(claims::Test test, Direction direction, double minEffect) {
  Claim c;
  c.id = "mde-test";
  c.test = test;
  c.direction = direction;
  c.minEffect = minEffect;
  c.kind = isTwoSample(test) ? Kind::compare : Kind::threshold;
  c.threshold = isTwoSample(test) ? 0.0 : 4.0;
  return c;
}

// Samples of the shapes the claims see: normal; skewed; integers with many ties (adaptation
// epochs); a point mass with a tail (capped shares, never-adapting seeds).
std::vector<double> sample(int shape, std::size_t n, Rng& rng) {
  std::vector<double> x(n);
  for (auto& v : x) {
    const double z = standardNormal(rng);
    switch (shape) {
      case 0: v = 4.0 + z; break;
      case 1: v = 3.0 + std::exp(z); break;
      case 2: v = std::round(4.0 + 2.0 * z); break;
      default: v = uniform01(rng) < 0.7 ? 4.0 : 4.0 - std::fabs(3.0 * z); break;
    }
  }
  return x;
}

// The tests' rejections are monotone in a shift of group A (or of the sample) in the claimed
// direction: once a test rejects, it rejects at every larger shift. Checked at three levels on
// a grid of 601 shifts that includes the lattice of the integer and point-mass samples (every
// multiple of 0.01, so shifts that create and break ties are among them).
TEST(PowerMonotonicity, EveryTestRejectsAtEveryLargerShift) {
  Rng rng = makeStream(2006, "power_mde", "monotone", 0);
  for (claims::Test test : {claims::Test::welch, claims::Test::mannWhitney, claims::Test::t, claims::Test::wilcoxon})
    for (Direction direction : {Direction::greater, Direction::less})
      for (int shape = 0; shape < 4; ++shape)
        for (std::size_t n : {std::size_t{12}, std::size_t{60}}) {
          const Claim c = claimFor(test, direction, 0.0);
          const auto a = sample(shape, n, rng), b = sample(shape, n + 3, rng);
          const double sign = directionSign(direction);
          for (double alpha : {0.001, 0.05, 0.2}) {
            bool rejected = false;
            double firstRejection = 0.0;
            int changes = 0;
            for (int k = -300; k <= 300; ++k) {
              const double shift = 0.01 * k;
              std::vector<double> moved(a);
              for (auto& v : moved) v += sign * shift;
              const bool rejects =
                  runClaimTest(test, direction, moved, isTwoSample(test) ? std::span<const double>(b) : std::span<const double>(),
                               c.threshold).p <= alpha;
              if (rejects && !rejected) firstRejection = shift, rejected = true, ++changes;
              EXPECT_TRUE(rejects || !rejected)
                  << testName(test) << " " << directionName(direction) << " shape " << shape << " n " << n << " alpha "
                  << alpha << ": rejects at " << firstRejection << " but not at " << shift;
            }
            EXPECT_LE(changes, 1);
          }
        }
}

TEST(PowerMonotonicity, TheGridReachesRejectionAndAcceptance) {
  // The grid above is wide enough to see both sides for these samples (else it tests nothing).
  Rng rng = makeStream(2006, "power_mde", "monotone", 0);
  const auto a = sample(0, 60, rng), b = sample(0, 63, rng);
  std::vector<double> low(a), high(a);
  for (auto& v : low) v -= 3.0;
  for (auto& v : high) v += 3.0;
  EXPECT_GT(runClaimTest(claims::Test::mannWhitney, Direction::greater, low, b, 0).p, 0.2);
  EXPECT_LT(runClaimTest(claims::Test::mannWhitney, Direction::greater, high, b, 0).p, 0.001);
}

// With common random numbers, the analysis's power at the alternative is exactly what a plain
// simulation on the same stream gives there, and the MDE is where the plain simulation's
// rejections cross 80%: at least 80% at the MDE, fewer just below its bracket.
TEST(PowerMde, MatchesAPlainSimulationOnTheSameStream) {
  Rng data = makeStream(2006, "power_mde", "data", 0);
  for (claims::Test test : {claims::Test::welch, claims::Test::mannWhitney, claims::Test::t, claims::Test::wilcoxon})
    for (int shape : {0, 2, 3}) {
      const Claim c = claimFor(test, shape == 3 ? Direction::less : Direction::greater, shape == 2 ? 0.5 : 0.0);
      const auto a = sample(shape, 50, data), b = sample(shape, 45, data);
      const std::span<const double> bs = isTwoSample(test) ? std::span<const double>(b) : std::span<const double>();
      const std::size_t R = 1000;
      Rng r1 = makeStream(2006, "power_mde", "stream", 0);
      const auto pa = analysePower(c, a, bs, 0.05, R, r1);
      SCOPED_TRACE(std::string(testName(test)) + " shape " + std::to_string(shape));
      const double sign = directionSign(c.direction);
      Rng r2 = makeStream(2006, "power_mde", "stream", 0);
      const auto plain = simulatePower(c, a, bs, 0.05, pa.excess, R, r2);
      EXPECT_EQ(pa.atAlternative.rejections, plain.rejections);
      EXPECT_EQ(r1(), r2()) << "the analysis must leave the stream where the plain simulation does";
      ASSERT_TRUE(std::isfinite(pa.mde));
      const double mdeExcess = sign * pa.mde - c.minEffect;
      Rng r3 = makeStream(2006, "power_mde", "stream", 0), r4 = makeStream(2006, "power_mde", "stream", 0);
      EXPECT_GE(simulatePower(c, a, bs, 0.05, mdeExcess, R, r3).rejections, 800u);
      if (mdeExcess - pa.mdeTolerance > 0.0) {
        EXPECT_LT(simulatePower(c, a, bs, 0.05, mdeExcess - pa.mdeTolerance * 1.0001, R, r4).rejections, 800u);
      } else {
        EXPECT_DOUBLE_EQ(mdeExcess, pa.mdeTolerance);  // at the tolerance: a point mass
      }
      // A few tests per replicate (more on lattice data, whose critical excesses are tied).
      EXPECT_LT(pa.testsRun, 10 * R);
    }
}

TEST(PowerMde, MatchesNormalTheory) {
  // Two groups of 200 from N(0, 1): s = 1, the alternative is a shift of 0.5 (power
  // Phi(0.5 / sqrt(2 / 200) - 1.645) = 1.000), and the MDE's excess is
  // (1.645 + 0.842) sqrt(2 / 200) = 0.2487; one sample of 200: 0.1759.
  Rng data = makeStream(2006, "power_mde", "normal", 0);
  std::vector<double> a(200), b(200);
  for (auto& v : a) v = standardNormal(data);
  for (auto& v : b) v = standardNormal(data);
  Rng rng = makeStream(2006, "power_mde", "normal-stream", 0);
  const auto two = analysePower(claimFor(claims::Test::welch, Direction::greater, 1.0), a, b, 0.05, 4000, rng);
  EXPECT_NEAR(two.sd, 1.0, 0.1);
  EXPECT_NEAR(two.alternative, 1.0 + 0.5 * two.sd, 1e-12);
  EXPECT_GT(two.atAlternative.power, 0.999);
  EXPECT_NEAR(two.mde - 1.0, 0.2487 * two.sd, 0.02);
  const auto one = analysePower(claimFor(claims::Test::t, Direction::less, 0.0), a, {}, 0.05, 4000, rng);
  EXPECT_NEAR(-one.mde, 0.1759 * one.sd, 0.015);
  EXPECT_LT(one.mde, 0.0);  // signed like the effect: a "less" claim's MDE is negative
}

TEST(PowerMde, ConstantSummariesAndHopelessSamples) {
  // Every seed the same: s = 0, the alternative is just beyond the boundary, and any effect
  // beyond it is detected (MDE = the boundary itself).
  const std::vector<double> flat(100, 4.0);
  Rng rng = makeStream(2006, "power_mde", "flat", 0);
  const auto pa = analysePower(claimFor(claims::Test::wilcoxon, Direction::less, 0.0), flat, {}, 0.05, 200, rng);
  EXPECT_EQ(pa.sd, 0.0);
  EXPECT_LT(pa.alternative, 0.0);
  EXPECT_GT(pa.alternative, -1e-5);
  EXPECT_EQ(pa.atAlternative.power, 1.0);
  EXPECT_EQ(pa.mde, 0.0);
  // Three seeds: the one-sided signed-rank test reaches p <= 0.05 only when all three |d| tie
  // (z = 1.73; distinct, z <= 1.60), so no effect is detected 80% of the time: no MDE.
  const std::vector<double> three{3.0, 4.5, 5.2};
  const auto none = analysePower(claimFor(claims::Test::wilcoxon, Direction::greater, 0.0), three, {}, 0.05, 200, rng);
  EXPECT_LT(none.atAlternative.power, 0.1);  // only resamples with three tied |d| reject (z = 1.73)
  EXPECT_TRUE(std::isinf(none.mde) && none.mde > 0);
  // Without the MDE the analysis is the plain simulation (one test per replicate).
  const auto quick = analysePower(claimFor(claims::Test::t, Direction::greater, 0.0), three, {}, 0.05, 200, rng, false);
  EXPECT_TRUE(std::isnan(quick.mde));
  EXPECT_EQ(quick.testsRun, 200u);
}

TEST(BoundaryTest, IsTheClaimsTestWithTheBoundaryMoved) {
  Rng rng = makeStream(2006, "power_mde", "boundary", 0);
  const auto a = sample(0, 30, rng), b = sample(0, 30, rng);
  Claim c = claimFor(claims::Test::welch, Direction::less, 0.0);
  EXPECT_EQ(boundaryTest(c, a, b).p, runClaimTest(c.test, c.direction, a, b, 0.0).p);
  c.minEffect = 0.4;
  std::vector<double> moved(a);
  for (auto& v : moved) v += 0.4;
  EXPECT_DOUBLE_EQ(boundaryTest(c, a, b).p, runClaimTest(c.test, c.direction, moved, b, 0.0).p);
  Claim t = claimFor(claims::Test::wilcoxon, Direction::greater, 0.25);
  EXPECT_EQ(boundaryTest(t, a, {}).p, runClaimTest(t.test, t.direction, a, {}, 4.25).p);
}

}  // namespace
}  // namespace twofacets::claims
