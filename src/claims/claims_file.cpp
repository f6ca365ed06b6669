#include "claims/claims_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <toml.hpp>

#include "core/error.hpp"
#include "config/params.hpp"
#include "config/spec.hpp"
#include "io/toml_file.hpp"
#include "io/toml_table.hpp"
#include "io/number.hpp"
#include "run/output.hpp"

namespace twofacets::claims {
namespace {

std::string where(const toml::value& v, const std::string& file) { return tomlWhere(v, file); }

Family readFamily(const toml::value& root, const std::string& file) {
  if (!root.contains("family")) throw InputError(file + ":1:1: missing table [family]");
  const auto& v = root.at("family");
  if (!v.is_table()) throw InputError(where(v, file) + ": 'family' must be a table");
  const TomlTable t{v, file, "[family]", "[family]: "};
  t.allowOnly({"alpha", "bootstrap", "confidence"});
  Family f;
  f.alpha = t.number("alpha");
  if (!(f.alpha > 0.0 && f.alpha < 1.0)) t.fail(t.get("alpha"), "alpha must be in (0, 1)");
  const long long b = t.integer("bootstrap");
  if (b < 100 || b > 10'000'000) t.fail(t.get("bootstrap"), "bootstrap must be in [100, 10000000]");
  f.bootstrap = static_cast<std::uint64_t>(b);
  f.confidence = t.number("confidence");
  if (!(f.confidence > 0.0 && f.confidence < 1.0))
    t.fail(t.get("confidence"), "confidence must be in (0, 1)");
  return f;
}

EpochWindow readWindow(const toml::value& w, const TomlTable& t) {
  if (!w.is_array() || w.as_array().size() != 2 || !w.as_array()[0].is_integer() ||
      !w.as_array()[1].is_integer())
    t.fail(w, "each window must be [first, last], two whole numbers");
  const long long a = w.as_array()[0].as_integer(), b = w.as_array()[1].as_integer();
  if (a < 1 || b < a || b > 1'000'000) t.fail(w, "a window [first, last] needs 1 <= first <= last");
  return {static_cast<int>(a), static_cast<int>(b)};
}

bool validId(const std::string& id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

// The estimand, unit, pairing and test (spec/claims.md, "Estimands"), each checked against the
// metric, the summary and the kind: a statistic that does not fit its data is refused here.
void readStatistic(Claim& c, const TomlTable& t) {
  const std::string estimand = t.choice("estimand", {"mean", "rmst", "share"});
  c.estimand = estimand == "mean" ? Estimand::mean : estimand == "rmst" ? Estimand::rmst : Estimand::share;
  const std::string unit = t.choice("unit", {"seed", "maze"});
  if (unit == "maze")
    t.fail(t.get("unit"), "unit 'maze' is the scale study's (its runs are pooled per generated maze); the claims of this "
                         "file are tested over seeds: unit 'seed'");
  c.unit = Unit::seed;
  const std::string pairing = t.choice("pairing", {"none", "within", "independent", "paired"});
  c.pairing = pairing == "none"          ? Pairing::none
              : pairing == "within"      ? Pairing::within
              : pairing == "independent" ? Pairing::independent
                                         : Pairing::paired;
  const Pairing wanted = c.kind == Kind::threshold ? Pairing::none : c.kind == Kind::within ? Pairing::within : c.pairing;
  if (c.pairing != wanted || (c.kind == Kind::compare && (c.pairing == Pairing::none || c.pairing == Pairing::within)))
    t.fail(t.get("pairing"), "kind '" + std::string(kindName(c.kind)) + "' needs pairing " +
                                (c.kind == Kind::compare ? "'independent' or 'paired'" : "'" + std::string(pairingName(wanted)) + "'") +
                                " (got '" + pairing + "')");
  if (c.pairing == Pairing::paired)
    t.fail(t.get("pairing"), "pairing 'paired' needs runs that share their random streams, and in scenario " + c.scenario +
                                " the two presets run on streams of their own (spec/algorithms.md R1: one stream per "
                                "(scenario, agent, seed)), so their seeds are not pairs: pairing 'independent'");

  // The estimand must fit the per-seed summary.
  if (c.summary == Summary::adaptationEpoch && c.estimand != Estimand::rmst)
    t.fail(t.get("estimand"), "an adaptation epoch is a time censored at the window's end + 1 (" +
                                 std::to_string(c.windows[0].last + 1) + " = never): a " + estimand +
                                 " of censored times is not defined without a horizon; estimand 'rmst' (a restricted "
                                 "mean up to a horizon, with the share of seeds that adapt)");
  if (c.estimand == Estimand::rmst && c.summary != Summary::adaptationEpoch)
    t.fail(t.get("estimand"), "estimand 'rmst' needs a time to an event: summary 'adaptation_epoch'");
  if (c.metric == Metric::capped && c.estimand != Estimand::share)
    t.fail(t.get("estimand"), "metric 'capped' is a share of epochs, bounded in [0, 1]: estimand 'share'");
  if (c.estimand == Estimand::share && (c.metric != Metric::capped || c.summary != Summary::mean))
    t.fail(t.get("estimand"), "estimand 'share' needs the per-seed share of capped epochs: metric 'capped', summary 'mean'");
  if (c.estimand == Estimand::rmst) {
    c.horizon = t.number("horizon");
    const double first = c.windows[0].first, last = c.windows[0].last;
    if (!(c.horizon > first && c.horizon <= last + 1))
      t.fail(t.get("horizon"), "the horizon of an adaptation epoch in epochs " + formatDouble(first) + "-" + formatDouble(last) +
                                  " must lie in (" + formatDouble(first) + ", " + formatDouble(last + 1) + "]");
  } else {
    t.forbid("horizon", "applies to estimand 'rmst' only");
  }
  if (c.estimand == Estimand::share && c.kind == Kind::within)
    t.fail(t.get("kind"), "a change of shares is not a share: estimand 'share' needs kind 'threshold' or 'compare'");

  // The test the estimand and pairing call for.
  const std::string wantedTest = c.estimand == Estimand::rmst    ? "rmst"
                                 : c.estimand == Estimand::share ? (c.kind == Kind::compare ? "welch" : "share")
                                 : c.pairing == Pairing::independent ? "welch"
                                 : c.pairing == Pairing::paired      ? "paired_t"
                                                                     : "t";
  const std::string test = t.text("test");
  if (test != wantedTest)
    t.fail(t.get("test"), "estimand '" + estimand + "' with pairing '" + pairing + "' is tested by '" + wantedTest +
                             "' (got '" + test + "'" +
                             (test == "mann-whitney" || test == "wilcoxon"
                                  ? ": a rank test's effect is neither a mean nor a restricted mean; name it in previous_test"
                                  : "") +
                             ")");
  c.test = test == "welch" ? Test::welch : test == "paired_t" ? Test::pairedT : test == "t" ? Test::t
           : test == "rmst" ? Test::rmst : Test::share;
  if (t.has("previous_test")) {
    const std::string old = c.kind == Kind::compare ? t.choice("previous_test", {"welch", "mann-whitney"})
                                                    : t.choice("previous_test", {"t", "wilcoxon"});
    c.previousTest = old == "welch" ? Test::welch : old == "mann-whitney" ? Test::mannWhitney : old == "t" ? Test::t
                                                                                                      : Test::wilcoxon;
  }
}

Claim readClaim(const toml::value& v, const std::string& file, std::size_t index) {
  if (!v.is_table()) throw InputError(where(v, file) + ": each claim must be a [[claim]] table");
  std::string name = "claim " + std::to_string(index + 1);
  if (v.contains("id") && v.at("id").is_string()) name = "claim " + v.at("id").as_string().str;
  const TomlTable t{v, file, name, name + ": "};
  t.allowOnly({"id", "family", "figure", "section", "quote", "statement", "scenario", "metric", "summary", "windows",
               "kind", "agents", "direction", "threshold", "min_effect", "paper_effect", "test", "test_reason",
               "optimal_steps", "tolerance", "run_length", "estimand", "unit", "pairing", "horizon",
               "previous_test"});
  Claim c;
  c.where = t.where();
  c.id = t.text("id");
  if (!validId(c.id)) t.fail(t.get("id"), "id must be letters, digits, '_', '-' or '.'");
  c.figure = t.optionalText("figure");
  c.section = t.optionalText("section");
  c.quote = t.optionalText("quote");
  c.testReason = t.optionalText("test_reason");
  c.statement = t.text("statement");
  if (c.statement.empty()) t.fail(t.get("statement"), "statement must not be empty");
  if (t.has("family")) c.family = t.choice("family", {kPaperFamily, kTextbookFamily});
  // A scenario of the spec by name; checkClaimScenarios resolves it (its budget decides
  // between epochs.csv and steps.csv).
  c.scenario = t.text("scenario");
  if (!validId(c.scenario)) t.fail(t.get("scenario"), "scenario must be a scenario name (letters, digits, '_', '-' or '.')");

  const std::string metric = t.choice("metric", {"steps", "estimation_error", "capped", "goals"});
  c.metric = metric == "steps"    ? Metric::steps
             : metric == "capped" ? Metric::capped
             : metric == "goals"  ? Metric::goals
                                  : Metric::estimationError;
  const std::string summary = t.choice("summary", {"mean", "change", "adaptation_epoch", "total"});
  c.summary = summary == "mean"     ? Summary::mean
              : summary == "change" ? Summary::change
              : summary == "total"  ? Summary::total
                                    : Summary::adaptationEpoch;
  // total sums a count over time steps; the epoch metrics are averaged over epochs.
  if (c.summary == Summary::total && c.metric != Metric::goals)
    t.fail(t.get("summary"), "summary 'total' needs metric 'goals'");
  if (c.summary == Summary::adaptationEpoch && c.metric == Metric::goals)
    t.fail(t.get("summary"), "summary 'adaptation_epoch' needs metric 'steps'");

  const auto& windows = t.get("windows");
  if (!windows.is_array()) t.fail(windows, "windows must be an array of [first, last] pairs");
  for (const auto& w : windows.as_array()) c.windows.push_back(readWindow(w, t));
  const std::size_t wanted = c.summary == Summary::change ? 2 : 1;
  if (c.windows.size() != wanted)
    t.fail(windows, "summary '" + summary + "' needs " + std::to_string(wanted) + " window" +
                        (wanted == 1 ? "" : "s") + ", got " + std::to_string(c.windows.size()));

  const std::string kind = t.choice("kind", {"compare", "threshold", "within"});
  c.kind = kind == "compare" ? Kind::compare : kind == "threshold" ? Kind::threshold : Kind::within;
  const auto& agents = t.get("agents");
  if (!agents.is_array()) t.fail(agents, "agents must be an array of preset names");
  for (const auto& a : agents.as_array()) {
    if (!a.is_string() || a.as_string().str.empty() || a.as_string().str.find('/') != std::string::npos)
      t.fail(a, "each agent must be a preset name (a non-empty string without '/')");
    c.agents.push_back(a.as_string().str);
  }
  const std::size_t agentsWanted = c.kind == Kind::compare ? 2 : 1;
  if (c.agents.size() != agentsWanted)
    t.fail(agents, "kind '" + kind + "' needs " + std::to_string(agentsWanted) + " agent" +
                       (agentsWanted == 1 ? "" : "s") + ", got " + std::to_string(c.agents.size()));
  if (c.kind == Kind::compare && c.agents[0] == c.agents[1]) t.fail(agents, "the two agents must differ");
  if (c.kind == Kind::within && c.summary != Summary::change)
    t.fail(t.get("summary"), "kind 'within' needs summary 'change'");

  c.direction = t.choice("direction", {"greater", "less"}) == "greater" ? Direction::greater : Direction::less;
  if (c.kind == Kind::threshold) c.threshold = t.number("threshold");
  else t.forbid("threshold", "applies to kind 'threshold' only");
  if (t.has("min_effect")) {
    c.minEffect = t.number("min_effect");
    if (c.minEffect < 0.0) t.fail(t.get("min_effect"), "min_effect must be >= 0 (it applies in the claimed direction)");
  }
  if (t.has("paper_effect")) {
    const double e = t.number("paper_effect");
    if (!(stats::directionSign(c.direction) * e > c.minEffect))
      t.fail(t.get("paper_effect"), "paper_effect must lie beyond min_effect in the claimed direction (" +
                                       std::string(c.direction == Direction::greater ? "> " : "< -") +
                                       formatDouble(c.minEffect) + ")");
    c.paperEffect = e;
  }
  readStatistic(c, t);

  if (c.summary == Summary::adaptationEpoch) {
    if (c.metric != Metric::steps) t.fail(t.get("metric"), "summary 'adaptation_epoch' needs metric 'steps'");
    const long long opt = t.integer("optimal_steps");
    if (opt < 1 || opt > 1'000'000) t.fail(t.get("optimal_steps"), "optimal_steps must be >= 1");
    c.optimalSteps = static_cast<int>(opt);
    c.tolerance = t.number("tolerance");
    if (c.tolerance < 1.0) t.fail(t.get("tolerance"), "tolerance must be >= 1");
    const long long run = t.integer("run_length");
    const long long span = c.windows[0].last - c.windows[0].first + 1;
    if (run < 1 || run > span) t.fail(t.get("run_length"), "run_length must be in [1, the window's length]");
    c.runLength = static_cast<int>(run);
  } else {
    for (const char* key : {"optimal_steps", "tolerance", "run_length"})
      t.forbid(key, "applies to summary 'adaptation_epoch' only");
  }
  return c;
}

}  // namespace

ClaimsFile readClaimsFile(const std::string& path) {
  const toml::value root = parseTomlFile(path, path + ": cannot open the claims file");
  TomlTable{root, path, "the claims file"}.allowOnly({"family", "claim"});
  ClaimsFile f;
  f.path = path;
  f.sha256 = sha256File(path);
  f.family = readFamily(root, path);
  if (!root.contains("claim") || !root.at("claim").is_array() || root.at("claim").as_array().empty())
    throw InputError(path + ":1:1: no [[claim]] tables");
  std::set<std::string> ids;
  const auto& list = root.at("claim").as_array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    Claim c = readClaim(list[i], path, i);
    if (!ids.insert(c.id).second) throw InputError(where(list[i].at("id"), path) + ": duplicate claim id '" + c.id + "'");
    f.claims.push_back(std::move(c));
  }
  return f;
}

ClaimsFile onlyFamilies(const ClaimsFile& file, const std::vector<std::string>& families, const std::string& flag) {
  ClaimsFile out = file;
  out.claims.clear();
  out.selectedFamilies.clear();
  for (const auto& name : families) {
    if (std::find(out.selectedFamilies.begin(), out.selectedFamilies.end(), name) != out.selectedFamilies.end()) continue;
    const bool known = std::any_of(file.claims.begin(), file.claims.end(), [&](const Claim& c) { return c.family == name; });
    if (!known) throw InputError(flag + " " + name + ": no claim of " + file.path + " is in family '" + name + "'");
    out.selectedFamilies.push_back(name);
  }
  std::sort(out.selectedFamilies.begin(), out.selectedFamilies.end());  // the inputs do not depend on the flags' order
  for (const auto& c : file.claims)
    if (std::find(out.selectedFamilies.begin(), out.selectedFamilies.end(), c.family) != out.selectedFamilies.end())
      out.claims.push_back(c);
  return out;
}

ClaimsFile paperFamily(const ClaimsFile& file) { return onlyFamilies(file, {kPaperFamily}, file.path + ": family"); }

void checkClaimScenarios(const ClaimsFile& file, const std::string& specDir) {
  std::map<std::string, ScenarioParams> resolved;
  for (const auto& c : file.claims) {
    const std::string context = c.where + ": claim " + c.id + ": scenario";
    auto it = resolved.find(c.scenario);
    if (it == resolved.end()) {
      const Layered layer = loadScenarioSettings(specDir, c.scenario, context);
      it = resolved.emplace(c.scenario, scenarioFromSettings(layer.name, layer.settings)).first;
    }
    const ScenarioParams& p = it->second;
    long long last = 0;
    for (const auto& w : c.windows) last = std::max<long long>(last, w.last);
    if (p.timeBudget()) {
      if (!onTimeSteps(c))
        throw InputError(context + " " + c.scenario + " runs a time-step budget (budget.steps = " +
                         std::to_string(p.budgetSteps) + ", its results are steps.csv): the metric must be 'goals'");
      if (last > p.budgetSteps)
        throw InputError(context + " " + c.scenario + ": a window ends at time step " + std::to_string(last) +
                         ", after the budget of " + std::to_string(p.budgetSteps));
    } else {
      if (onTimeSteps(c))
        throw InputError(context + " " + c.scenario + " runs epochs (budget.steps = 0, its results are epochs.csv): "
                         "metric 'goals' needs a scenario under a time-step budget");
      if (last > p.epochs)
        throw InputError(context + " " + c.scenario + ": a window ends at epoch " + std::to_string(last) + ", after its " +
                         std::to_string(p.epochs) + " epochs");
    }
  }
}

}  // namespace twofacets::claims
