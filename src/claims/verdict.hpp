#pragma once
// The verdict on one claim from adjusted one-sided tests (spec/claims.md, "Verdicts"), and the
// previous rule's verdict (before issue 21), kept for the report's table of changed verdicts.
#include <string>

#include "claims/claim.hpp"
#include "stats/bootstrap.hpp"

namespace twofacets::claims {

enum class Verdict { reproduced, belowMargin, contradicted, inconclusive, notEstimable };
// reproduced | below_margin | contradicted | inconclusive | not_estimable
const char* verdictName(Verdict v);

// The Holm-adjusted p-values (within the claim's family) of the claim's three one-sided tests:
//   beyond:   H1 the effect lies beyond the margin in the claimed direction (the claim);
//   short:    H1 the effect lies short of the margin (on the other side of it);
//   opposite: H1 the effect lies beyond zero in the opposite direction.
// With margin 0, short and opposite are one test.
struct AdjustedTests {
  double beyond = 1.0, shortOf = 1.0, opposite = 1.0;
};

// Decided by the adjusted tests alone, at family-wise alpha:
//   not_estimable: the data cannot decide (no events, a point mass, zero variance);
//   reproduced:    beyond <= alpha;
//   contradicted:  opposite <= alpha (and not reproduced);
//   below_margin:  short <= alpha, opposite > alpha: the effect is short of the margin but not
//                  shown to lie on the wrong side of zero;
//   inconclusive:  none of them rejects.
// beyond and short are opposite one-sided tests of one boundary, so for the claims' tests (whose
// two p-values at one boundary add up to at least 1) they never both reject at alpha < 1/2, and
// opposite rejects only where short does (a shift beyond zero is a shift beyond the margin), so
// no claim is both reproduced and contradicted; the property tests check it on the engine's own
// p-values (property/verdict_prop.cpp).
Verdict decideVerdict(const AdjustedTests& adjusted, double alpha, bool estimable);

// The previous rule (spec/claims.md up to 2026-12-18): reproduced when the Holm-adjusted p of
// the zero-null test <= alpha and the 95% bootstrap interval lies beyond min_effect;
// not_reproduced when no part of the interval exceeds min_effect; inconclusive otherwise.
enum class PreviousVerdict { reproduced, notReproduced, inconclusive };
const char* previousVerdictName(PreviousVerdict v);  // reproduced | not_reproduced | inconclusive
PreviousVerdict decidePreviousVerdict(double pAdjusted, double alpha, stats::BootstrapInterval ci, double minEffect,
                                      Direction direction);

// The three-word class of a five-way verdict, for tables that count reproduced / not
// reproduced / inconclusive (the studies, until their tables carry the five words):
// below_margin and contradicted are "not_reproduced", not_estimable is "inconclusive".
std::string threeWayClass(const std::string& verdict);

}  // namespace twofacets::claims
