#pragma once
// Two-sample tests of survival curves, one-sided: the log-rank test and Gehan's generalised
// Wilcoxon test, both members of the weighted log-rank family.
#include <span>

#include "stats/direction.hpp"
#include "stats/kaplan_meier.hpp"

namespace twofacets::stats {

// log_rank: weight 1 (Mantel 1966; Peto & Peto 1972). gehan: weight Y_j, the number at risk
// (Gehan 1965 in Breslow's 1970 form, Stata's "Wilcoxon (Breslow)"). With every censoring at one
// common horizon above every event time, Gehan's score is Gehan's W = #{x_i > y_j} - #{x_i < y_j}
// = 2 (U - nx ny / 2), U the Mann-Whitney U of x with the censored values tied at the top
// (Mantel 1967; a unit test checks it): that Mann-Whitney test is Gehan's. The variance here is
// the conditional (hypergeometric) one of the weighted log-rank family, not Mann-Whitney's
// permutation variance with its tie correction, so the two p-values differ slightly.
enum class SurvivalWeight { logRank, gehan };

struct LogRankResult {
  double observed = 0.0;  // events in x
  double expected = 0.0;  // their expectation under H0, sum_j d_j Yx_j / Y_j
  double score = 0.0;     // sum_j w_j (E_xj - O_xj): > 0 when x has fewer events than expected
  double variance = 0.0;  // sum_j w_j^2 d_j (Yx_j / Y_j) (1 - Yx_j / Y_j) (Y_j - d_j) / (Y_j - 1)
  double z = 0.0;         // the score over its standard deviation, signed in the test's direction
  double p = 1.0;         // one-sided, normal approximation
};

// H1 "greater": x's times are stochastically greater than y's (x's events come later, its
// hazard is lower); "less": the reverse. At every distinct event time t_j of the pooled sample:
// Y_j at risk (Yx_j of x), d_j events (Ox_j of x). z = score / sqrt(variance) for greater,
// -score / sqrt(variance) for less, p = 1 - Phi(z). Without any event (variance 0) there is no
// evidence: z = 0, p = 1. Reference: Klein & Moeschberger (2003), section 7.3.
LogRankResult logRankTest(std::span<const SurvivalObservation> x, std::span<const SurvivalObservation> y,
                          Direction direction, SurvivalWeight weight);

}  // namespace twofacets::stats
