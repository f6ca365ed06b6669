#include "claims/claim.hpp"

namespace twofacets::claims {

const char* metricName(Metric m) {
  switch (m) {
    case Metric::steps: return "steps";
    case Metric::estimationError: return "estimation_error";
    case Metric::capped: return "capped";
    case Metric::goals: return "goals";
  }
  return "?";
}
const char* summaryName(Summary s) {
  switch (s) {
    case Summary::mean: return "mean";
    case Summary::change: return "change";
    case Summary::adaptationEpoch: return "adaptation_epoch";
    case Summary::total: return "total";
  }
  return "?";
}
const char* kindName(Kind k) {
  switch (k) {
    case Kind::compare: return "compare";
    case Kind::threshold: return "threshold";
    case Kind::within: return "within";
  }
  return "?";
}
const char* testName(Test t) {
  switch (t) {
    case Test::welch: return "welch";
    case Test::mannWhitney: return "mann-whitney";
    case Test::t: return "t";
    case Test::wilcoxon: return "wilcoxon";
  }
  return "?";
}

}  // namespace twofacets::claims
