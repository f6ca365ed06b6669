#include "claims/verdict.hpp"

namespace twofacets::claims {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::notReproduced: return "not_reproduced";
    case Verdict::inconclusive: return "inconclusive";
  }
  return "?";
}

Verdict decideVerdict(double pAdjusted, double alpha, stats::BootstrapInterval ci, double minEffect,
                      Direction direction) {
  const bool greater = direction == Direction::greater;
  const double low = greater ? ci.low : -ci.high;
  const double high = greater ? ci.high : -ci.low;
  if (pAdjusted <= alpha && low > minEffect) return Verdict::reproduced;
  if (high <= minEffect) return Verdict::notReproduced;
  return Verdict::inconclusive;
}

}  // namespace twofacets::claims
