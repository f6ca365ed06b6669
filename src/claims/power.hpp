#pragma once
// Power of a claim's test at the seed count used, at a stated alternative, and its minimal
// detectable effect, by simulation (spec/claims.md, "Power and minimal detectable effect").
#include <cstddef>
#include <limits>
#include <span>

#include "claims/claim.hpp"
#include "claims/significance.hpp"
#include "core/rng.hpp"

namespace twofacets::claims {

// The stated alternative lies this many per-seed standard deviations beyond min_effect.
inline constexpr double kStandardisedAlternative = 0.5;
// The power the minimal detectable effect is defined by.
inline constexpr double kMdePower = 0.8;

struct PowerEstimate {
  double power = 0.0;  // rejections / replicates
  std::size_t rejections = 0;
  std::size_t replicates = 0;
};

struct PowerAnalysis {
  // s: the per-seed standard deviation, pooled over both groups for compare claims (one
  // sample: of the summaries); 0 when every seed gave the same summary (or there is one seed).
  double sd = 0.0;
  // The excess over min_effect the alternative sets (0.5 s; if s = 0 see alternativeExcess).
  double excess = 0.0;
  // The stated alternative as a true effect on the scale of the claim's effect (signed:
  // direction sign x (min_effect + excess)), and the test's power there.
  double alternative = 0.0;
  PowerEstimate atAlternative;
  // The smallest true effect (same scale and sign as `alternative`, measured from 0) at which
  // the test rejects with probability >= 0.8; infinity (signed) if no shift reaches it, NaN if
  // not computed. It is known to within mdeTolerance (on the excess).
  double mde = std::numeric_limits<double>::quiet_NaN();
  double mdeTolerance = 0.0;
  std::size_t testsRun = 0;  // tests evaluated for the power and the MDE together
};

// The claim's test against the boundary of its H0: the summaries of `a` moved back by
// min_effect in the claimed direction (compare: a - sign x min_effect against b; one sample:
// against reference + sign x min_effect), so that it rejects when the data show an effect
// beyond min_effect. With min_effect = 0 it is exactly runClaimTest.
TestOutcome boundaryTest(const Claim& claim, std::span<const double> a, std::span<const double> b);

// s of the rule: the sample standard deviation of `a` (one sample), or the pooled one of a
// and b, sqrt(((na - 1) var a + (nb - 1) var b) / (na + nb - 2)); 0 if undefined.
double perSeedSd(const Claim& claim, std::span<const double> a, std::span<const double> b);

// The excess of the stated alternative over min_effect: 0.5 s, or when s = 0 (the resampled
// population is a single value, and every positive excess gives the same rejections) a
// positive number small against the summaries' scale, 1e-6 x max(1, |reference|, min_effect),
// so that the shifted values still differ from the boundary in floating point.
double alternativeExcess(const Claim& claim, double sd);

// Simulates `replicates` experiments of the observed sizes and runs boundaryTest at the
// unadjusted level alpha on each. The population is built from the observed per-seed
// summaries:
//   compare:  each group centred on its own location (mean for welch, median for
//             mann-whitney), the two pooled; both groups are drawn from the pool with
//             replacement and group A is shifted by sign x (min_effect + excess), so the true
//             difference of locations is exactly min_effect + excess;
//   threshold / within: the summaries centred on their location and symmetrised (each centred
//             value and its negative), because the Wilcoxon null is symmetry about the
//             reference; the sample is drawn from reference + sign x (min_effect + excess) +
//             that population.
// Common random numbers: replicate r draws the same resample indexes at every excess, and its
// test rejects for every excess above a critical one (the tests' statistics are monotone in a
// shift of group A or of the sample; tests/claims/power_aa_test.cpp checks it), so the power
// at any excess is the share of critical excesses below it, and the MDE is their 80% quantile.
// The power at the alternative is counted from the tests run there; the quantile is found by
// bisection on the excess, each replicate's test run only where its known bracket does not
// already decide it (about 2-3 tests per replicate in all). mde = false skips the MDE.
PowerAnalysis analysePower(const Claim& claim, std::span<const double> a, std::span<const double> b, double alpha,
                           std::size_t replicates, Rng& rng, bool mde = true);

// The same simulation at a given excess over min_effect only (one test per replicate).
PowerEstimate simulatePower(const Claim& claim, std::span<const double> a, std::span<const double> b,
                            double alpha, double excess, std::size_t replicates, Rng& rng);

}  // namespace twofacets::claims
