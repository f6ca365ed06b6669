#pragma once
// The verdict on one claim from its Holm-adjusted p-value and the effect's interval.
#include "claims/claim.hpp"
#include "stats/bootstrap.hpp"

namespace twofacets::claims {

enum class Verdict { reproduced, notReproduced, inconclusive };
const char* verdictName(Verdict v);  // reproduced | not_reproduced | inconclusive

// With the interval turned into the claimed direction (for "less", [-high, -low]) and
// m = min_effect:
//   reproduced:     pAdjusted <= alpha and the interval lies entirely beyond m (low > m);
//   not_reproduced: no part of the interval exceeds m (high <= m): the effect is contradicted
//                   or too small to matter, whatever the p-value;
//   inconclusive:   otherwise (the interval straddles m, or it clears m but the adjusted
//                   p-value does not clear alpha).
Verdict decideVerdict(double pAdjusted, double alpha, stats::BootstrapInterval ci, double minEffect,
                      Direction direction);

}  // namespace twofacets::claims
