#pragma once
// Power of a claim's test at the seed count used, by simulation.
#include <cstddef>
#include <span>

#include "claims/claim.hpp"
#include "core/rng.hpp"

namespace twofacets::claims {

struct PowerEstimate {
  double power = 0.0;  // rejections / replicates
  std::size_t rejections = 0;
  std::size_t replicates = 0;
};

// The probability that the claim's test rejects at level alpha, UNADJUSTED (not Holm's level),
// when the true effect equals min_effect in the claimed direction. A null population is built
// from the observed per-seed summaries and the test is run on `replicates` samples of the
// observed sizes drawn from it with replacement:
//   compare:  each group centred on its own location (mean for welch, median for
//             mann-whitney), the two pooled; both groups are drawn from the pool and group A is
//             shifted by +-min_effect, so the true difference of locations is exactly min_effect;
//   threshold / within: the summaries centred on their location and symmetrised (each centred
//             value and its negative), because the Wilcoxon null is symmetry about the
//             reference; the sample is drawn from reference +- min_effect + that population.
// With min_effect = 0 this estimates the test's size instead (about alpha). This is the power of
// the test alone; a "reproduced" verdict also needs the interval to clear min_effect.
PowerEstimate simulatePower(const Claim& claim, std::span<const double> a, std::span<const double> b,
                            double alpha, std::size_t replicates, Rng& rng);

}  // namespace twofacets::claims
