#pragma once
// Calibration of a claim's test by A-vs-A comparisons (Colas, Sigaud & Oudeyer 2019): one
// agent against itself, so every rejection is a false positive.
#include <cstddef>
#include <span>

#include "claims/claim.hpp"
#include "core/rng.hpp"
#include "stats/clopper_pearson.hpp"

namespace twofacets::claims {

struct AaOutcome {
  std::size_t nPerHalf = 0;
  std::size_t repeats = 0;
  std::size_t rejections = 0;
  double rate = 0.0;   // rejections / repeats
  double se = 0.0;     // its standard error, sqrt(rate (1 - rate) / repeats)
  double bound = 0.0;  // alpha + 3 se
  bool withinBound = false;  // rate <= bound
  stats::ProportionInterval exact;  // Clopper-Pearson 95% interval of the rate
};

// `a` holds the claim's per-seed summaries of its first agent. Each repeat shuffles the seeds
// (Fisher-Yates with uniformBelow) and splits them into two disjoint halves of n / 2 (the odd
// one out is unused), then runs the claim's test at level alpha, in the claim's direction,
// with no shift (min_effect plays no part):
//   welch / mann-whitney: half 1 against half 2;
//   t / wilcoxon: the paired differences half1[i] - half2[i] against 0 (a difference of two
//   exchangeable values is symmetric about 0, which is the null of both one-sample tests).
//
// Why this is a permutation-style check: conditional on the observed summaries, the split is a
// uniformly random relabelling of exchangeable units, so the null hypothesis holds exactly and
// the rejection rate is the test's size under the permutation distribution of these data, with
// their real shape (skew, ties, discreteness, outliers). A rate well above alpha means the test's
// approximation (normal or t) is wrong for data like these.
// What it does not cover: (1) the halves have the same distribution, so unequal variances or
// shapes between two different agents (where Welch and Mann-Whitney behave differently) are not
// exercised; (2) it runs at n / 2 per group, not at the n of the claim; (3) the repeats reuse the
// same seeds, so they are not independent experiments: the standard error describes the
// resplitting, not the sampling of new seeds; (4) nothing is said about power, the bootstrap
// interval's coverage or the Holm adjustment; (5) dependence between seeds (shared random
// streams) would be invisible, as both halves inherit it.
AaOutcome aaCheck(const Claim& claim, std::span<const double> a, double alpha, std::size_t repeats, Rng& rng);

// The same check with a known true effect, on fresh samples: `trials` experiments, each with
// group A of nA values drawn with replacement from `population` and group B of nB values
// (compare) from it too, A moved by `trueEffect` (on the effect's scale, signed; one sample:
// A = reference + trueEffect + draws, so the population must be centred on 0, and symmetric
// for wilcoxon), and the claim's test against the boundary of H0 (boundaryTest, power.hpp) at
// level alpha. At trueEffect = sign x min_effect its rate is the test's size; beyond it, the
// power there. `confidence` is that of the Clopper-Pearson interval in `exact`; bound and
// withinBound are not used (0, false).
AaOutcome knownEffectCheck(const Claim& claim, std::span<const double> population, std::size_t nA, std::size_t nB,
                           double trueEffect, double alpha, std::size_t trials, double confidence, Rng& rng);

}  // namespace twofacets::claims
