#include "claims/verdict.hpp"

namespace twofacets::claims {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::reproduced: return "reproduced";
    case Verdict::belowMargin: return "below_margin";
    case Verdict::contradicted: return "contradicted";
    case Verdict::inconclusive: return "inconclusive";
    case Verdict::notEstimable: return "not_estimable";
  }
  return "?";
}

Verdict decideVerdict(const AdjustedTests& adjusted, double alpha, bool estimable) {
  if (!estimable) return Verdict::notEstimable;
  if (adjusted.beyond <= alpha) return Verdict::reproduced;
  if (adjusted.opposite <= alpha) return Verdict::contradicted;
  if (adjusted.shortOf <= alpha) return Verdict::belowMargin;
  return Verdict::inconclusive;
}

const char* previousVerdictName(PreviousVerdict v) {
  switch (v) {
    case PreviousVerdict::reproduced: return "reproduced";
    case PreviousVerdict::notReproduced: return "not_reproduced";
    case PreviousVerdict::inconclusive: return "inconclusive";
  }
  return "?";
}

PreviousVerdict decidePreviousVerdict(double pAdjusted, double alpha, stats::BootstrapInterval ci, double minEffect,
                                      Direction direction) {
  const bool greater = direction == Direction::greater;
  const double low = greater ? ci.low : -ci.high;
  const double high = greater ? ci.high : -ci.low;
  if (pAdjusted <= alpha && low > minEffect) return PreviousVerdict::reproduced;
  if (high <= minEffect) return PreviousVerdict::notReproduced;
  return PreviousVerdict::inconclusive;
}

std::string threeWayClass(const std::string& verdict) {
  if (verdict == "below_margin" || verdict == "contradicted") return "not_reproduced";
  if (verdict == "not_estimable") return "inconclusive";
  return verdict;
}

}  // namespace twofacets::claims
