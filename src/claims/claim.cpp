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
    case Test::pairedT: return "paired_t";
    case Test::rmst: return "rmst";
    case Test::share: return "share";
  }
  return "?";
}
const char* estimandName(Estimand e) {
  switch (e) {
    case Estimand::unstated: return "unstated";
    case Estimand::mean: return "mean";
    case Estimand::rmst: return "rmst";
    case Estimand::share: return "share";
    case Estimand::median: return "median";
  }
  return "?";
}
const char* pairingName(Pairing p) {
  switch (p) {
    case Pairing::none: return "none";
    case Pairing::within: return "within";
    case Pairing::independent: return "independent";
    case Pairing::paired: return "paired";
  }
  return "?";
}
const char* unitName(Unit u) { return u == Unit::seed ? "seed" : "maze"; }

Claim resolveStatistic(Claim c) {
  if (c.kind == Kind::threshold) c.pairing = Pairing::none;
  if (c.kind == Kind::within) c.pairing = Pairing::within;
  if (c.estimand != Estimand::unstated) return c;
  if (c.summary == Summary::adaptationEpoch) {
    if (!c.previousTest && c.test != Test::rmst) c.previousTest = c.test;
    c.estimand = Estimand::rmst;
    c.test = Test::rmst;
    if (c.horizon == 0.0) c.horizon = c.windows.at(0).last + 1.0;
    return c;
  }
  switch (c.test) {
    case Test::welch:
    case Test::t:
    case Test::pairedT: c.estimand = Estimand::mean; break;
    case Test::rmst: c.estimand = Estimand::rmst; break;
    case Test::share: c.estimand = Estimand::share; break;
    case Test::mannWhitney:
    case Test::wilcoxon: c.estimand = Estimand::median; break;
  }
  return c;
}

}  // namespace twofacets::claims
