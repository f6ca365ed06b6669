#include "claims/report.hpp"

#include "io/json_seal.hpp"
#include "io/seal.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/csv.hpp"
#include "io/number.hpp"
#include "io/manifest.hpp"

namespace twofacets::claims {
namespace {

using nlohmann::ordered_json;

std::string number(double v) { return formatDouble(v); }
// A cell that is empty when there is no number (NaN: not computed).
std::string cell(double v) { return std::isnan(v) ? std::string() : formatDouble(v); }

// JSON has no NaN or infinity: those become null (with the text kept alongside where it matters).
ordered_json jnumber(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;
}

const char* statisticName(Test t) {
  switch (t) {
    case Test::welch: return "t (Welch)";
    case Test::mannWhitney: return "U of the first agent";
    case Test::t: return "t (one sample)";
    case Test::wilcoxon: return "W+ (sum of positive signed ranks)";
    case Test::pairedT: return "t (paired)";
    case Test::rmst: return "z of the RMST";
    case Test::share: return "t of the mean share, or the exact binomial bound";
  }
  return "?";
}

std::string windowText(const Claim& c, const EpochWindow& w) {
  return std::string(onTimeSteps(c) ? "time steps " : "epochs ") + std::to_string(w.first) + "-" + std::to_string(w.last);
}

// What one seed's number is, e.g. "mean of steps over epochs 81-200".
std::string perSeedText(const Claim& c) {
  const std::string m = metricName(c.metric);
  switch (c.summary) {
    case Summary::mean: return "mean of " + m + " over " + windowText(c, c.windows[0]);
    case Summary::change:
      return "mean of " + m + " over " + windowText(c, c.windows[1]) + " minus mean over " + windowText(c, c.windows[0]);
    case Summary::total: return "total of " + m + " over " + windowText(c, c.windows[0]);
    case Summary::adaptationEpoch:
      return "first epoch of " + std::to_string(c.runLength) + " consecutive epochs with steps <= " +
             number(c.tolerance * c.optimalSteps) + " in " + windowText(c, c.windows[0]) + " (never: " +
             std::to_string(c.windows[0].last + 1) + ")";
  }
  return "?";
}

std::string effectDefinition(const Claim& c) {
  const std::string loc = c.estimand == Estimand::rmst    ? "restricted mean up to " + number(c.horizon) + " (Kaplan-Meier)"
                          : c.estimand == Estimand::share ? "mean"
                          : c.estimand == Estimand::median ? "median"
                                                           : "mean";
  const std::string unit = unitName(c.unit);
  const std::string what =
      loc + " over " + unit + "s of the per-" + unit + " " + (c.unitValueText.empty() ? perSeedText(c) : c.unitValueText);
  switch (c.kind) {
    case Kind::compare:
      return what + ", " + c.agents[0] + " minus " + c.agents[1] + (c.pairing == Pairing::paired ? " (paired by " + unit + ")" : "");
    case Kind::threshold: return what + ", " + c.agents[0] + ", minus the threshold " + number(c.threshold);
    case Kind::within: return what + ", " + c.agents[0];
  }
  return "?";
}

const char* testDescription(Test t) {
  switch (t) {
    case Test::welch: return "Welch's t test, one-sided, Welch-Satterthwaite df, p from the t distribution";
    case Test::mannWhitney:
      return "Mann-Whitney U, one-sided, normal approximation with tie and continuity correction";
    case Test::t: return "one-sample t test, one-sided, df = n - 1";
    case Test::wilcoxon:
      return "Wilcoxon signed-rank, one-sided, normal approximation with tie correction, zeros dropped "
             "(Wilcoxon's method), no continuity correction";
    case Test::pairedT: return "paired t test on the per-seed differences, one-sided, df = n - 1";
    case Test::rmst:
      return "z test of the restricted mean survival time (difference), Kaplan-Meier with censoring at the horizon, "
             "variance of Klein & Moeschberger eq. 4.5.2, one-sided";
    case Test::share:
      return "one-sample t test of the mean per-seed share (the seed is the cluster of its epochs), one-sided; "
             "a point mass at 0 or 1 decided by the exact binomial bound";
  }
  return "?";
}

}  // namespace

std::string sidecarPath(const std::string& csvPath) {
  const std::string ext = ".csv";
  if (csvPath.size() > ext.size() && csvPath.compare(csvPath.size() - ext.size(), ext.size(), ext) == 0)
    return csvPath.substr(0, csvPath.size() - ext.size()) + ".json";
  return csvPath + ".json";
}

std::string claimsCsv(const Evaluation& ev) {
  std::string out = std::string(kClaimsHeader) + "\n";
  for (const auto& r : ev.results) {
    const Claim& c = r.claim;
    const Evidence& e = r.evidence;
    const bool rmst = c.estimand == Estimand::rmst;
    out += c.id + "," + csvQuote(c.statement) + "," + c.family + "," + (c.confirmatory ? "confirmatory" : "exploratory") +
           "," + estimandName(c.estimand) + "," + unitName(c.unit) +
           "," + pairingName(c.pairing) + "," + testName(c.test) + "," + verdictName(r.verdict) + "," +
           (r.reason.empty() ? "" : csvQuote(r.reason)) + ",";
    out += number(r.pBeyond) + "," + number(r.pAdjusted) + "," + number(r.adjusted.shortOf) + "," +
           number(r.adjusted.opposite) + ",";
    out += cell(r.effect) + "," + cell(r.ci.low) + "," + cell(r.ci.high) + "," + number(1.0 - r.levelBeyond) + "," +
           number(1.0 - r.levelShort) + ",";
    out += std::to_string(r.groups[0].values.size()) + "," + (rmst ? cell(e.eventShareA) : "") + "," +
           (rmst && comparesTwo(c) ? cell(e.eventShareB) : "") + ",";
    out += cell(r.power.power) + "," + number(r.paperEffect) + "," + cell(r.power.mde) + "," + number(r.paperEffect) + "," +
           informativeText(r) + ",";
    const PreviousRule& p = r.previous;
    if (p.computed)
      out += std::string(previousVerdictName(p.verdict)) + "," + testName(p.test) + "," + number(p.pAdjusted) + "," +
             number(p.effect) + "," + number(p.ci.low) + "," + number(p.ci.high) + "\n";
    else
      out += ",,,,,\n";
  }
  return sealCsv(std::move(out), evaluationInputs(ev));
}

std::string evaluationInputs(const Evaluation& ev) {
  InputsHash h;
  h.add("format", "twofacets claims v4").add("claims_sha256", ev.file.sha256);
  for (const auto& family : ev.file.selectedFamilies) h.add("family", family);
  h.add("root_seed", std::to_string(ev.options.rootSeed)).add("power_replicates", std::to_string(ev.options.powerReplicates));
  h.add("mde", ev.options.mde ? "computed" : "not computed");
  h.add("previous_rule", ev.options.previousRule ? "computed" : "not computed");
  h.add("aggregates", ev.options.aggregates ? "computed" : "not computed");
  for (const auto& [path, sha] : ev.inputHashes) {
    const bool steps = path.size() >= 9 && path.compare(path.size() - 9, 9, "steps.csv") == 0;
    h.add(steps ? "steps_sha256" : "epochs_sha256", sha);
  }
  return h.hex();
}

std::string claimsJson(const Evaluation& ev) {
  const auto& fam = ev.file.family;
  ordered_json j = manifestHead("twofacets claims");
  j["claims_file"] = ev.file.path;
  j["claims_sha256"] = ev.file.sha256;
  j["results_dir"] = ev.resultsDir;
  j["input_files_sha256"] = ev.inputHashes;
  j["root_seed"] = ev.options.rootSeed;
  j["family"] = {{"alpha", fam.alpha},
                 {"adjustment", "Holm step-down within each family of claims (the claim's family)"},
                 {"bootstrap", fam.bootstrap},
                 {"confidence", fam.confidence}};
  if (!ev.file.selectedFamilies.empty()) j["families_evaluated"] = ev.file.selectedFamilies;
  j["power_replicates"] = ev.options.powerReplicates;
  j["power_rule"] = "the whole verdict rule on simulated families: each claim's model at its effect (the paper's, or "
                    "the stated alternative), Holm within the family; the MDE moves one claim's effect at a time, the "
                    "others at theirs, to the smallest effect reproduced in at least " + number(kMdePower) + " of them";
  j["verdict_rule"] =
      "three one-sided tests per claim, each set Holm-adjusted within the family: beyond (H1 the effect lies beyond "
      "the margin in the claimed direction), short (H1 short of the margin), opposite (H1 beyond zero in the opposite "
      "direction). not_estimable: the data cannot decide (the row says why); reproduced: beyond <= alpha; "
      "contradicted: opposite <= alpha; below_margin: short <= alpha; inconclusive: none (spec/claims.md)";
  j["interval_rule"] =
      "the claimed-direction end is the one-sided bound at 1 - Holm's level of the beyond test, the other end at 1 - "
      "Holm's level of the short test (stats/holm.hpp holmLevels): the interval clears the margin exactly when the "
      "verdict is reproduced";
  ordered_json list = ordered_json::array();
  for (const auto& r : ev.results) {
    const Claim& c = r.claim;
    const Evidence& e = r.evidence;
    ordered_json x;
    x["id"] = c.id;
    x["family"] = c.family;
    x["role"] = c.confirmatory ? "confirmatory" : "exploratory";
    x["figure"] = c.figure;
    x["section"] = c.section;
    x["quote"] = c.quote;
    x["statement"] = c.statement;
    x["defined_at"] = c.where;
    x["scenario"] = c.scenario;
    x["metric"] = metricName(c.metric);
    x["summary"] = summaryName(c.summary);
    ordered_json windows = ordered_json::array();
    for (const auto& w : c.windows) windows.push_back({w.first, w.last});
    x["windows"] = windows;
    x["kind"] = kindName(c.kind);
    x["agents"] = c.agents;
    x["direction"] = std::string(directionName(c.direction));
    if (c.kind == Kind::threshold) x["threshold"] = c.threshold;
    x["min_effect"] = c.minEffect;
    x["estimand"] = estimandName(c.estimand);
    x["unit"] = unitName(c.unit);
    x["pairing"] = pairingName(c.pairing);
    if (c.estimand == Estimand::rmst) x["horizon"] = c.horizon;
    if (c.summary == Summary::adaptationEpoch)
      x["adaptation"] = {{"optimal_steps", c.optimalSteps},
                         {"tolerance", c.tolerance},
                         {"run_length", c.runLength},
                         {"on_path_if_steps_at_most", c.tolerance * c.optimalSteps}};
    ordered_json groups = ordered_json::array();
    for (const auto& g : r.groups)
      groups.push_back({{"agent", g.agent},
                        {"file", g.file},
                        {"n_seeds", g.values.size()},
                        {"seeds", seedRanges(g.seeds)},
                        {"mean", jnumber(g.mean)},
                        {"median", jnumber(g.median)},
                        {"iqm", jnumber(g.iqm)}});
    x["per_seed_summary"] = perSeedText(c);
    x["groups"] = groups;
    ordered_json t;
    t["test"] = testName(c.test);
    t["description"] = testDescription(c.test);
    t["test_reason"] = c.testReason;
    t["statistic_name"] = statisticName(c.test);
    t["margin"] = marginValue(c);
    t["p_beyond"] = r.pBeyond;
    t["p_short"] = r.pShort;
    t["p_opposite"] = r.pOpposite;
    t["p_beyond_adjusted"] = r.adjusted.beyond;
    t["p_short_adjusted"] = r.adjusted.shortOf;
    t["p_opposite_adjusted"] = r.adjusted.opposite;
    t["holm_level_beyond"] = r.levelBeyond;
    t["holm_level_short"] = r.levelShort;
    x["tests"] = t;
    ordered_json ef = {{"definition", effectDefinition(c)},
                       {"value", jnumber(e.estimate)},
                       {"se", jnumber(e.se)},
                       {"df", jnumber(e.df)},
                       {"ci_low", jnumber(r.ci.low)},
                       {"ci_high", jnumber(r.ci.high)},
                       {"ci_level_claimed", 1.0 - r.levelBeyond},
                       {"ci_level_other", 1.0 - r.levelShort}};
    if (e.exactBound) ef["exact_bound"] = "every seed's share at one bound: the exact binomial bound decides";
    if (c.estimand == Estimand::rmst) {
      ef["rmst"] = ordered_json::array({jnumber(e.rmstA)});
      ef["event_share"] = ordered_json::array({jnumber(e.eventShareA)});
      if (comparesTwo(c)) {
        ef["rmst"].push_back(jnumber(e.rmstB));
        ef["event_share"].push_back(jnumber(e.eventShareB));
        ef["log_rank_p"] = jnumber(e.logRankP);
        ef["gehan_p"] = jnumber(e.gehanP);
        ef["curves_test_note"] =
            "log-rank and Gehan (Breslow weights) tests of equal curves, one-sided in the claimed direction, no margin: "
            "reported beside the RMST test, which decides";
      }
    }
    x["effect"] = ef;
    const auto& pw = r.power;
    ordered_json power = {{"computed", pw.computed},
                          {"effect", jnumber(pw.effect)},
                          {"effect_source", r.paperEffectStated ? "spec/claims.toml paper_effect (the paper's text)"
                                                                : "the stated alternative (the paper states only a direction)"},
                          {"value", jnumber(pw.power)},
                          {"reproduced", pw.reproduced},
                          {"replicates", pw.replicates},
                          {"definition", "share of simulated families (the claims' models at their effects, the observed "
                                         "sizes) in which the whole rule, Holm within the family, calls this claim "
                                         "reproduced (spec/claims.md)"},
                          {"mde", jnumber(pw.mde)},
                          {"mde_text", std::isnan(pw.mde) ? (pw.mdeWhy.empty() ? pw.why : pw.mdeWhy) : number(pw.mde)},
                          {"mde_tolerance", pw.mdeTolerance},
                          {"tests_run", pw.testsRun},
                          {"stream", "makeStream(root_seed, \"claims\", \"" + c.id + "\", 1)"}};
    if (!pw.why.empty()) power["why_not"] = pw.why;
    x["power"] = power;
    x["paper_effect"] = {{"value", r.paperEffect}, {"stated", r.paperEffectStated}, {"informative", informativeText(r)}};
    x["verdict"] = verdictName(r.verdict);
    if (!r.reason.empty()) x["reason"] = r.reason;
    if (r.previous.computed) {
      const PreviousRule& p = r.previous;
      x["previous_rule"] = {{"test", testName(p.test)},
                            {"statistic", jnumber(p.outcome.statistic)},
                            {"p_value", p.outcome.p},
                            {"p_adjusted", p.pAdjusted},
                            {"effect", jnumber(p.effect)},
                            {"ci_low", jnumber(p.ci.low)},
                            {"ci_high", jnumber(p.ci.high)},
                            {"interval", "95% stratified percentile bootstrap, " + std::to_string(fam.bootstrap) +
                                             " replicates, makeStream(root_seed, \"claims\", \"" + c.id + "\", 0)"},
                            {"verdict", previousVerdictName(p.verdict)}};
    }
    if (r.views.computed) {
      ordered_json v;
      if (comparesTwo(c))
        v["probability_of_improvement"] = {{"value", jnumber(r.views.probabilityOfImprovement)},
                                           {"ci_low", jnumber(r.views.improvementCi.low)},
                                           {"ci_high", jnumber(r.views.improvementCi.high)}};
      ordered_json iqm = ordered_json::array();
      for (std::size_t g = 0; g < r.views.iqm.size(); ++g)
        iqm.push_back({{"value", jnumber(r.views.iqm[g])},
                       {"ci_low", jnumber(r.views.iqmCi[g].low)},
                       {"ci_high", jnumber(r.views.iqmCi[g].high)}});
      v["iqm"] = iqm;
      ordered_json ecdf = ordered_json::array();
      for (const auto& q : r.views.quantiles) {
        ordered_json row = ordered_json::array();
        for (double value : q) row.push_back(jnumber(value));
        ecdf.push_back(row);
      }
      v["quantiles"] = {{"p", "k / " + std::to_string(kEcdfPoints - 1) + ", k = 0.." + std::to_string(kEcdfPoints - 1) +
                                  " (type 7), one row per group"},
                        {"values", ecdf}};
      if (!r.views.survival.empty()) {
        ordered_json curves = ordered_json::array();
        for (std::size_t g = 0; g < r.views.survival.size(); ++g) {
          const auto& km = r.views.survival[g];
          ordered_json points = ordered_json::array();
          for (std::size_t point = 0; point < km.time.size(); ++point)
            points.push_back({km.time[point], km.atRisk[point], km.events[point], jnumber(km.survival[point]), jnumber(std::sqrt(km.variance[point]))});
          curves.push_back({{"agent", r.groups[g].agent}, {"columns", {"time", "at_risk", "events", "survival", "se"}},
                            {"points", points}});
        }
        v["kaplan_meier"] = curves;
      }
      x["aggregate_views"] = v;
    }
    list.push_back(x);
  }
  j["claims"] = list;
  j["inputs_sha256"] = evaluationInputs(ev);
  return sealJson(std::move(j));
}

std::string aaCsv(const std::vector<AaRow>& rows, double alpha, const std::string& inputs) {
  std::string out = std::string(kAaHeader) + "\n";
  for (const auto& r : rows) {
    const auto& o = r.outcome;
    const Claim c = resolveStatistic(*r.claim);
    out += c.id + "," + r.agent + "," + estimandName(c.estimand) + "," + testName(aaForm(c).test) + "," +
           std::string(directionName(c.direction)) + "," + number(o.boundary) + ",";
    out += std::to_string(o.nPerHalf) + "," + std::to_string(o.repeats) + "," + number(alpha) + ",";
    out += std::to_string(o.rejections) + "," + std::to_string(o.notEstimable) + "," + number(o.rate) + ",";
    out += number(o.exact.low) + "," + number(o.exact.high) + "," + number(o.pExact) + "," + o.flag + "\n";
  }
  return sealCsv(std::move(out), inputs);
}

}  // namespace twofacets::claims
