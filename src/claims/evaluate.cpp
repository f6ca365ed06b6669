#include "claims/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>

#include "claims/parallel.hpp"
#include "claims/per_seed.hpp"
#include "core/error.hpp"
#include "stats/descriptive.hpp"
#include "stats/holm.hpp"
#include "stats/improvement.hpp"
#include "stats/location_bootstrap.hpp"

namespace twofacets::claims {

const EpochTable& TableCache::get(const std::string& scenario, const std::string& agent) {
  const std::string path = epochsPath(dir_, scenario, agent);
  auto it = tables_.find(path);
  if (it == tables_.end()) it = tables_.emplace(path, readEpochTable(path, scenario, agent, expected_)).first;
  return it->second;
}

const StepTable& TableCache::getSteps(const std::string& scenario, const std::string& agent) {
  const std::string path = stepsPath(dir_, scenario, agent);
  auto it = stepTables_.find(path);
  if (it == stepTables_.end()) it = stepTables_.emplace(path, readStepTable(path, scenario, agent, expected_)).first;
  return it->second;
}

void TableCache::preload(const std::vector<Claim>& claims, int threads) {
  struct Wanted {
    std::string scenario, agent;
    bool steps;
    bool operator==(const Wanted&) const = default;
  };
  std::vector<Wanted> wanted;  // in order of first use
  for (const auto& c : claims)
    for (const auto& a : c.agents) {
      const Wanted key{c.scenario, a, onTimeSteps(c)};
      const bool read = key.steps ? stepTables_.count(stepsPath(dir_, c.scenario, a)) != 0
                                  : tables_.count(epochsPath(dir_, c.scenario, a)) != 0;
      if (!read && std::find(wanted.begin(), wanted.end(), key) == wanted.end()) wanted.push_back(key);
    }
  std::vector<EpochTable> read(wanted.size());
  std::vector<StepTable> readSteps(wanted.size());
  forEachIndex(wanted.size(), threads, [&](std::size_t i) {
    const Wanted& w = wanted[i];
    if (w.steps) readSteps[i] = readStepTable(stepsPath(dir_, w.scenario, w.agent), w.scenario, w.agent, expected_);
    else read[i] = readEpochTable(epochsPath(dir_, w.scenario, w.agent), w.scenario, w.agent, expected_);
  });
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    if (wanted[i].steps) {
      const std::string path = readSteps[i].path;
      stepTables_.emplace(path, std::move(readSteps[i]));
    } else {
      const std::string path = read[i].path;
      tables_.emplace(path, std::move(read[i]));
    }
  }
}

void TableCache::put(EpochTable table) {
  const std::string path = epochsPath(dir_, table.scenario, table.agent);
  tables_.insert_or_assign(path, std::move(table));
}

std::map<std::string, std::string> TableCache::hashes() const {
  std::map<std::string, std::string> out;
  for (const auto& [path, table] : tables_) out[path] = table.sha256;
  for (const auto& [path, table] : stepTables_) out[path] = table.sha256;
  return out;
}

namespace {

std::string seedSetDifference(const GroupSummary& a, const GroupSummary& b) {
  std::vector<std::uint64_t> onlyA, onlyB;
  std::set_difference(a.seeds.begin(), a.seeds.end(), b.seeds.begin(), b.seeds.end(), std::back_inserter(onlyA));
  std::set_difference(b.seeds.begin(), b.seeds.end(), a.seeds.begin(), a.seeds.end(), std::back_inserter(onlyB));
  auto some = [](const std::vector<std::uint64_t>& s) {
    return s.empty() ? std::string("none") : std::to_string(s.size()) + " (first " + std::to_string(s.front()) + ")";
  };
  return "seeds only in " + a.agent + ": " + some(onlyA) + ", only in " + b.agent + ": " + some(onlyB);
}

}  // namespace

std::vector<GroupSummary> claimGroups(const Claim& claim, TableCache& cache) {
  std::vector<GroupSummary> groups;
  for (const auto& agent : claim.agents) {
    GroupSummary g;
    g.agent = agent;
    if (onTimeSteps(claim)) {
      const StepTable& t = cache.getSteps(claim.scenario, agent);
      g.file = t.path;
      g.seeds = t.seeds;
      g.values = perSeedSummaries(t, claim);
    } else {
      const EpochTable& t = cache.get(claim.scenario, agent);
      g.file = t.path;
      g.seeds = t.seeds;
      g.values = perSeedSummaries(t, claim);
    }
    const bool onMeans = claim.test == Test::welch || claim.test == Test::t || claim.test == Test::pairedT;
    const std::size_t minimum = onMeans ? 2 : 1;
    if (g.values.size() < minimum)
      throw InputError(g.file + ": claim " + claim.id + " needs at least " + std::to_string(minimum) + " seeds");
    g.mean = stats::mean(g.values);
    g.median = stats::median(g.values);
    g.iqm = stats::interquartileMean(g.values);
    groups.push_back(std::move(g));
  }
  if (groups.size() == 2 && groups[0].seeds != groups[1].seeds)
    throw InputError(claim.where + ": claim " + claim.id + ": the seed sets of " + groups[0].file + " and " +
                     groups[1].file + " differ (" + seedSetDifference(groups[0], groups[1]) + ")");
  return groups;
}

ClaimResult evaluateClaim(const Claim& claimAsGiven, std::vector<GroupSummary> groups, const Family& family,
                          const EvaluateOptions& options) {
  ClaimResult r;
  r.claim = resolveStatistic(claimAsGiven);
  const Claim& claim = r.claim;
  r.groups = std::move(groups);
  const std::span<const double> a = r.groups[0].values;
  const std::span<const double> b =
      r.groups.size() > 1 ? std::span<const double>(r.groups[1].values) : std::span<const double>();
  r.evidence = claimEvidence(claim, a, b);
  r.effect = r.evidence.estimate;
  const double margin = marginValue(claim);
  r.pBeyond = marginP(claim, a, b, margin, claim.direction);
  r.pShort = marginP(claim, a, b, margin, opposite(claim.direction));
  r.pOpposite = claim.minEffect == 0.0 ? r.pShort : marginP(claim, a, b, 0.0, opposite(claim.direction));
  if (!r.evidence.estimable) r.reason = r.evidence.reason;
  r.paperEffectStated = claim.paperEffect.has_value();
  r.paperEffect = claim.paperEffect.value_or(statedAlternative(claim, a, b));

  if (options.previousRule) {
    // The previous rule: the claim's first registered test (unchanged ones: the test itself,
    // where it is one the previous rule had) against zero, the bootstrap of its effect.
    const Test old = claim.previousTest.value_or(claim.test);
    if (old == Test::welch || old == Test::mannWhitney || old == Test::t || old == Test::wilcoxon) {
      PreviousRule& pr = r.previous;
      pr.computed = true;
      pr.test = old;
      const double reference = claimReference(claim);
      pr.outcome = runClaimTest(old, claim.direction, a, b, reference);
      pr.effect = claimEffect(old, a, b, reference);
      std::vector<std::vector<double>> strata;
      for (const auto& g : r.groups) strata.push_back(g.values);
      Rng bootstrapRng = makeStream(options.rootSeed, "claims", claim.id, 0);
      auto replicates = stats::locationDifferenceReplicates(
          strata, effectUsesMedian(old) ? stats::LocationStatistic::median : stats::LocationStatistic::mean, reference,
          family.bootstrap, bootstrapRng);
      pr.ci = stats::percentileInterval(replicates, family.confidence);
      pr.pAdjusted = pr.outcome.p;
    }
  }
  if (options.aggregates) {
    AggregateViews& v = r.views;
    v.computed = true;
    const std::size_t replicates = std::min<std::size_t>(family.bootstrap, 2000);
    if (comparesTwo(claim)) {
      v.probabilityOfImprovement = stats::probabilityOfImprovement(a, b);
      Rng rng = makeStream(options.rootSeed, "claims", claim.id, 2);
      v.improvementCi = stats::probabilityOfImprovementInterval(a, b, replicates, family.confidence, rng);
    }
    for (std::size_t g = 0; g < r.groups.size(); ++g) {
      const auto& values = r.groups[g].values;
      v.iqm.push_back(r.groups[g].iqm);
      Rng rng = makeStream(options.rootSeed, "claims", claim.id, 3 + g);
      v.iqmCi.push_back(stats::interquartileMeanInterval(values, replicates, family.confidence, rng));
      std::vector<double> sorted(values.begin(), values.end());
      std::sort(sorted.begin(), sorted.end());
      std::vector<double> q(kEcdfPoints);
      for (std::size_t k = 0; k < kEcdfPoints; ++k)
        q[k] = stats::quantileOfSorted(sorted, static_cast<double>(k) / static_cast<double>(kEcdfPoints - 1));
      v.quantiles.push_back(std::move(q));
      if (claim.estimand == Estimand::rmst)
        v.survival.push_back(stats::kaplanMeier(stats::censoredAtHorizon(values, claim.horizon)));
    }
  }
  // Unadjusted until the family step.
  r.adjusted = {r.pBeyond, r.pShort, r.pOpposite};
  r.pAdjusted = r.pBeyond;
  r.verdict = decideVerdict(r.adjusted, family.alpha, r.evidence.estimable);
  return r;
}

namespace {

// The interval at Holm's levels: the claimed-direction end at levelBeyond, the other end at
// levelShort.
stats::BootstrapInterval intervalAtLevels(const ClaimResult& r) {
  const Claim& c = r.claim;
  const std::size_t n = r.groups[0].values.size();
  const double claimed = confidenceBound(c, r.evidence, n, r.levelBeyond, c.direction);
  const double other = confidenceBound(c, r.evidence, n, r.levelShort, opposite(c.direction));
  return c.direction == Direction::greater ? stats::BootstrapInterval{claimed, other}
                                           : stats::BootstrapInterval{other, claimed};
}

}  // namespace

void adjustWithinFamilies(std::vector<ClaimResult>& results, const Family& family, const EvaluateOptions& options) {
  std::vector<std::string> families;
  for (const auto& r : results)
    if (std::find(families.begin(), families.end(), r.claim.family) == families.end()) families.push_back(r.claim.family);
  for (const auto& name : families) {
    std::vector<std::size_t> members;
    std::vector<double> beyond, shortOf, opposite, previous;
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i].claim.family == name) {
        members.push_back(i);
        beyond.push_back(results[i].pBeyond);
        shortOf.push_back(results[i].pShort);
        opposite.push_back(results[i].pOpposite);
        previous.push_back(results[i].previous.computed ? results[i].previous.outcome.p : 1.0);
      }
    const auto aBeyond = stats::holmAdjust(beyond), aShort = stats::holmAdjust(shortOf),
               aOpposite = stats::holmAdjust(opposite), aPrevious = stats::holmAdjust(previous);
    const auto lBeyond = stats::holmLevels(beyond, family.alpha), lShort = stats::holmLevels(shortOf, family.alpha);
    std::vector<RuleInput> inputs;
    for (std::size_t k = 0; k < members.size(); ++k) {
      auto& r = results[members[k]];
      r.adjusted = {aBeyond[k], aShort[k], aOpposite[k]};
      r.pAdjusted = aBeyond[k];
      r.levelBeyond = lBeyond[k];
      r.levelShort = lShort[k];
      r.ci = intervalAtLevels(r);
      r.verdict = decideVerdict(r.adjusted, family.alpha, r.evidence.estimable);
      if (r.previous.computed) {
        r.previous.pAdjusted = aPrevious[k];
        r.previous.verdict =
            decidePreviousVerdict(aPrevious[k], family.alpha, r.previous.ci, r.claim.minEffect, r.claim.direction);
      }
      RuleInput in;
      in.claim = &r.claim;
      in.a = r.groups[0].values;
      if (r.groups.size() > 1) in.b = r.groups[1].values;
      in.estimable = r.evidence.estimable;
      in.effect = r.paperEffect;
      inputs.push_back(in);
    }
    RulePowerOptions po;
    po.rootSeed = options.rootSeed;
    po.replicates = options.powerReplicates;
    po.alpha = family.alpha;
    po.mde = options.mde;
    po.threads = options.threads;
    const auto power = wholeRulePower(inputs, po);
    for (std::size_t k = 0; k < members.size(); ++k) results[members[k]].power = power[k];
  }
}

const char* informativeText(const ClaimResult& r) {
  if (r.verdict == Verdict::reproduced || r.verdict == Verdict::notEstimable) return "n/a";
  if (std::isnan(r.power.mde)) return "not computed";
  const double sign = stats::directionSign(r.claim.direction);
  return sign * r.power.mde < sign * r.paperEffect ? "yes" : "no";
}

Evaluation evaluateClaims(const ClaimsFile& file, const std::string& resultsDir, const EvaluateOptions& options) {
  TableCache cache(resultsDir, options.expected);
  return evaluateClaims(file, cache, options);
}

Evaluation evaluateClaims(const ClaimsFile& file, TableCache& cache, const EvaluateOptions& options) {
  Evaluation ev;
  ev.file = file;
  ev.resultsDir = cache.dir();
  ev.options = options;
  cache.preload(file.claims, options.threads);
  std::vector<std::vector<GroupSummary>> groups;
  for (const auto& c : file.claims) groups.push_back(claimGroups(c, cache));
  ev.inputHashes = cache.hashes();

  ev.results.resize(file.claims.size());
  forEachIndex(file.claims.size(), options.threads, [&](std::size_t i) {
    ev.results[i] = evaluateClaim(file.claims[i], std::move(groups[i]), file.family, options);
  });

  adjustWithinFamilies(ev.results, file.family, options);
  return ev;
}

}  // namespace twofacets::claims
