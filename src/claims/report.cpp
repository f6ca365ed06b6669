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
  const std::string loc = effectUsesMedian(c.test) ? "median" : "mean";
  const std::string what = loc + " over seeds of the per-seed " + perSeedText(c);
  switch (c.kind) {
    case Kind::compare: return what + ", " + c.agents[0] + " minus " + c.agents[1];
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
    out += r.claim.id + "," + csvQuote(r.claim.statement) + "," + verdictName(r.verdict) + ",";
    out += number(r.test.statistic) + "," + number(r.test.p) + "," + number(r.pAdjusted) + ",";
    out += number(r.effect) + "," + number(r.ci.low) + "," + number(r.ci.high) + ",";
    out += std::to_string(r.groups[0].values.size()) + "," + number(r.power.atAlternative.power) + ",";
    out += number(r.power.alternative) + "," + number(r.power.mde) + "," + number(r.paperEffect) + ",";
    out += std::string(informativeText(r)) + "," + r.claim.family + "\n";
  }
  return sealCsv(std::move(out), evaluationInputs(ev));
}

std::string evaluationInputs(const Evaluation& ev) {
  InputsHash h;
  h.add("format", "twofacets claims v3").add("claims_sha256", ev.file.sha256);
  for (const auto& family : ev.file.selectedFamilies) h.add("family", family);
  h.add("root_seed", std::to_string(ev.options.rootSeed)).add("power_replicates", std::to_string(ev.options.powerReplicates));
  h.add("mde", ev.options.mde ? "computed" : "not computed");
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
  j["verdict_rule"] =
      "reproduced: Holm-adjusted p <= alpha and the effect's interval entirely beyond min_effect in the "
      "claimed direction; not_reproduced: no part of the interval beyond min_effect; inconclusive: otherwise";
  ordered_json list = ordered_json::array();
  for (const auto& r : ev.results) {
    const Claim& c = r.claim;
    ordered_json x;
    x["id"] = c.id;
    x["family"] = c.family;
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
    t["statistic"] = jnumber(r.test.statistic);
    t["statistic_text"] = number(r.test.statistic);
    if (!std::isnan(r.test.df)) t["df"] = jnumber(r.test.df);
    if (!std::isnan(r.test.z)) t["z"] = jnumber(r.test.z);
    if (!std::isnan(r.test.probabilityOfImprovement))
      t["probability_of_improvement"] = jnumber(r.test.probabilityOfImprovement);
    t["null"] = c.kind == Kind::compare ? "no difference between the agents"
                                        : "location equal to " + number(claimReference(c));
    t["p_value"] = r.test.p;
    t["p_adjusted"] = r.pAdjusted;
    x["test"] = t;
    x["effect"] = {{"definition", effectDefinition(c)},
                   {"value", jnumber(r.effect)},
                   {"ci_low", jnumber(r.ci.low)},
                   {"ci_high", jnumber(r.ci.high)},
                   {"confidence", fam.confidence},
                   {"interval", "stratified percentile bootstrap over seeds, each agent's seeds resampled "
                                "independently, " + std::to_string(fam.bootstrap) + " replicates"},
                   {"stream", "makeStream(root_seed, \"claims\", \"" + c.id + "\", 0)"}};
    const auto& pw = r.power;
    x["power"] = {
        {"value", pw.atAlternative.power},
        {"rejections", pw.atAlternative.rejections},
        {"replicates", pw.atAlternative.replicates},
        {"per_seed_sd", pw.sd},
        {"alternative", pw.alternative},
        {"alternative_rule",
         pw.sd > 0.0 ? "min_effect + " + number(kStandardisedAlternative) + " x per-seed sd, in the claimed direction"
                     : std::string("min_effect + a negligible excess (per-seed sd 0: every excess gives the same power)")},
        {"level", "unadjusted alpha = " + number(fam.alpha)},
        {"definition", "probability that the claim's test against the boundary min_effect = " + number(c.minEffect) +
                           " rejects at the unadjusted level alpha when the true effect is the alternative, by "
                           "resampling the centred per-seed summaries (spec/claims.md)"},
        {"mde", jnumber(pw.mde)},
        {"mde_text", std::isnan(pw.mde) ? std::string("not computed") : number(pw.mde)},
        {"mde_tolerance", pw.mdeTolerance},
        {"mde_definition", "smallest true effect (from 0, signed like the effect) at which that test rejects with "
                           "probability >= " + number(kMdePower) + ": the " + number(kMdePower) +
                           " quantile of the replicates' critical effects, same resamples (common random numbers)"},
        {"tests_run", pw.testsRun},
        {"stream", "makeStream(root_seed, \"claims\", \"" + c.id + "\", 1)"}};
    x["paper_effect"] = {{"value", r.paperEffect},
                         {"source", r.paperEffectStated ? "spec/claims.toml paper_effect (the paper's text)"
                                                        : "the stated alternative (the paper states only a direction)"},
                         {"informative", informativeText(r)}};
    x["verdict"] = verdictName(r.verdict);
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
    out += r.claim->id + "," + r.agent + "," + testName(r.claim->test) + "," + std::string(directionName(r.claim->direction)) + ",";
    out += std::to_string(o.nPerHalf) + "," + std::to_string(o.repeats) + "," + number(alpha) + ",";
    out += std::to_string(o.rejections) + "," + number(o.rate) + "," + number(o.se) + "," + number(o.bound) + ",";
    out += std::string(o.withinBound ? "true" : "false") + "," + number(o.exact.low) + "," + number(o.exact.high) + "\n";
  }
  return sealCsv(std::move(out), inputs);
}

}  // namespace twofacets::claims
