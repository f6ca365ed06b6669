#include "studies/mechanism/study.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <map>
#include <memory>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/folder_lock.hpp"
#include "io/seal.hpp"
#include "maze/optimal.hpp"
#include "io/number.hpp"
#include "run/identity.hpp"
#include "io/csv_table.hpp"
#include "studies/manifest.hpp"
#include "studies/mechanism/probe.hpp"

namespace twofacets::study {
namespace {

// The per-point table: pairs.csv's columns after point, floor, gamma.
constexpr const char* kPointHeader =
    "scenario,agent,agent_floor,window,first,last,probe_seeds,shortest,steps_mean,steps_over_shortest,floor_share,"
    "greedy_share,"
    "p_greedy,spread,spread_over_floor,gap,gap_over_floor";
constexpr const char* kProbeVersion =
    "spec/algorithms.md Y3 v3: choices drawn at T <= floor; greedy = a maximum of Q; spread and gap; first seeds probed";

double ratio(double a, double b) { return b > 0 ? a / b : std::nan(""); }

// The steps from every seed's records, the probe's numbers from the probed seeds.
PairMechanism aggregate(const Scenario& scenario, const PlanPair& pair, const AgentParams& agent, const EpochRange& w,
                        const std::string& window, const std::vector<SeedResult>& all,
                        const std::vector<ProbedSeed>& seeds) {
  PairMechanism m;
  m.scenario = pair.scenario;
  m.agent = pair.agent;
  m.agentFloor = formatDouble(agent.temperature.floor);
  m.window = window;
  m.first = w.first;
  m.last = w.last;
  m.probeSeeds = static_cast<int>(seeds.size());
  std::vector<int> shortest;
  for (const auto& ph : scenario.phases) shortest.push_back(shortestPathLength(ph.env.maze()));
  m.shortest = shortest[static_cast<std::size_t>(&scenario.phaseFor(w.first) - scenario.phases.data())];
  double steps = 0, over = 0, records = 0, floorSteps = 0, greedy = 0, pGreedy = 0, spreadSteps = 0, spread = 0,
         gap = 0;
  double probedSteps = 0;
  for (const auto& s : all)
    for (int e = w.first; e <= w.last; ++e) {
      const EpochRecord& r = s.epochs.at(static_cast<std::size_t>(e - 1));
      steps += r.steps;
      over += static_cast<double>(r.steps) / shortest.at(static_cast<std::size_t>(r.phase));
      records += 1;
    }
  for (const auto& s : seeds)
    for (int e = w.first; e <= w.last; ++e) {
      const ProbeEpoch& p = s.probe.at(static_cast<std::size_t>(e - 1));
      probedSteps += s.result.epochs.at(static_cast<std::size_t>(e - 1)).steps;
      floorSteps += static_cast<double>(p.floorSteps);
      greedy += static_cast<double>(p.greedy);
      pGreedy += p.pGreedy;
      spreadSteps += static_cast<double>(p.spreadSteps);
      spread += p.spread;
      gap += p.gap;
    }
  m.stepsMean = ratio(steps, records);
  m.stepsOverShortest = ratio(over, records);
  m.floorShare = ratio(floorSteps, probedSteps);
  m.greedyShare = ratio(greedy, floorSteps);
  m.pGreedy = ratio(pGreedy, floorSteps);
  m.spread = ratio(spread, spreadSteps);
  m.spreadOverFloor = m.spread / agent.temperature.floor;
  m.gap = ratio(gap, spreadSteps);
  m.gapOverFloor = m.gap / agent.temperature.floor;
  return m;
}

std::string pointRow(const PairMechanism& m) {
  return m.scenario + "," + m.agent + "," + m.agentFloor + "," + m.window + "," + std::to_string(m.first) + "," +
         std::to_string(m.last) + "," + std::to_string(m.probeSeeds) + "," + std::to_string(m.shortest) + "," + formatFinite(m.stepsMean) + "," +
         formatFinite(m.stepsOverShortest) + "," + formatFinite(m.floorShare) + "," + formatFinite(m.greedyShare) + "," + formatFinite(m.pGreedy) + "," +
         formatFinite(m.spread) + "," + formatFinite(m.spreadOverFloor) + "," + formatFinite(m.gap) + "," + formatFinite(m.gapOverFloor);
}

// FOLDER/mechanism.csv, sealed (O5); its seal checked as it is read back.
std::vector<PairMechanism> readPointTable(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": cannot read the point's mechanism table");
  const CsvTable t = readCsvTable(path);
  t.expectHeader(kPointHeader, "a mechanism table");
  std::vector<PairMechanism> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    auto whole = [&](const char* name) { return static_cast<int>(t.whole(r, name)); };
    auto num = [&](const char* name) { return t.number(r, name); };
    out.push_back({t.text(r, "scenario"), t.text(r, "agent"), t.text(r, "agent_floor"), t.text(r, "window"), whole("first"),
                   whole("last"), whole("probe_seeds"), whole("shortest"), num("steps_mean"), num("steps_over_shortest"),
                   num("floor_share"), num("greedy_share"), num("p_greedy"), num("spread"), num("spread_over_floor"),
                   num("gap"), num("gap_over_floor")});
  }
  return out;
}

// Runs of a pair whose parameters do not change along the floor axis (the high-floor
// baselines), kept in memory for the other floors of the same gamma.
struct PairRuns {
  std::vector<SeedResult> all;     // every seed, by runSeeds
  std::vector<ProbedSeed> probed;  // the first seeds again, probed
};
using RunCache = std::map<std::string, std::shared_ptr<const PairRuns>>;

bool sameRecords(const std::vector<EpochRecord>& a, const std::vector<EpochRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].epoch != b[i].epoch || a[i].phase != b[i].phase || a[i].steps != b[i].steps ||
        a[i].reachedGoal != b[i].reachedGoal || a[i].detections != b[i].detections ||
        std::memcmp(&a[i].estimationError, &b[i].estimationError, sizeof(double)) != 0 ||
        std::memcmp(&a[i].temperature, &b[i].temperature, sizeof(double)) != 0 ||
        std::memcmp(&a[i].learningRate, &b[i].learningRate, sizeof(double)) != 0)
      return false;
  return true;
}

// The pair's seeds by runSeeds (the claims read them), and the probe on the first
// plan.probeSeeds of them: the probed build runs about three times slower. Each probed seed's
// records must be runSeeds' (Y3), checked here on every run.
PairRuns runPairProbed(const Scenario& scenario, const RunConfig& config, SeedRange seeds, std::uint64_t probeSeeds,
                       int threads, const ProgressFn& progress) {
  PairRuns r;
  r.all = runSeeds(scenario, config.agent, config.rootSeed, seeds, threads, progress);
  const SeedRange first{seeds.first, seeds.first + std::min(probeSeeds, seeds.count()) - 1};
  r.probed = runProbedSeeds(scenario, config.agent, config.rootSeed, first, threads);
  for (std::size_t i = 0; i < r.probed.size(); ++i)
    if (!sameRecords(r.probed[i].result.epochs, r.all[i].epochs))
      throw std::logic_error("the probed run of seed " + std::to_string(r.all[i].seed) + " differs from runSeeds (Y3)");
  return r;
}

GridPoint runGridPoint(const StudyContext& ctx, const MechanismPlan& plan, const claims::ClaimsFile& claims,
                       const std::string& folder, const std::string& name, const GridValue& floor,
                       const GridValue& gamma, bool confirmatory, RunCache& cache, std::size_t index, std::size_t total,
                       const StudyReporter& reporter) {
  GridPoint g{name, floor, gamma, ctx.seeds, confirmatory, false, {}, {}, {}};
  std::vector<PairMechanism> collected;
  PointSpec p{folder, name, gridSets(gamma), claims, {}, {}, {}};
  p.agentSets = gridAgentSets(plan, floor);
  p.extraInputs = {{"probe", kProbeVersion},
                   {"windows", "pre " + std::to_string(plan.pre.first) + "-" + std::to_string(plan.pre.last) + ", post " +
                                   std::to_string(plan.post.first) + "-" + std::to_string(plan.post.last)},
                   {"claims_bootstrap", std::to_string(plan.bootstrap)},
                   {"probe_seeds", std::to_string(plan.probeSeeds)}};
  p.runPair = [&](const PlanPair& pair, const RunConfig& config, const Scenario& scenario, SeedRange seeds, int threads,
                  const ProgressFn& progress) {
    const bool varies = std::find(plan.floorAgents.begin(), plan.floorAgents.end(), pair.agent) != plan.floorAgents.end();
    const std::string key = runParamsSha256(config) + " " + std::to_string(seeds.first) + "-" + std::to_string(seeds.last);
    std::shared_ptr<const PairRuns> runs;
    if (auto it = cache.find(key); it != cache.end()) runs = it->second;
    else {
      runs = std::make_shared<const PairRuns>(runPairProbed(scenario, config, seeds, plan.probeSeeds, threads, progress));
      if (!varies) cache[key] = runs;
    }
    collected.push_back(aggregate(scenario, pair, config.agent, plan.pre, "pre", runs->all, runs->probed));
    collected.push_back(aggregate(scenario, pair, config.agent, plan.post, "post", runs->all, runs->probed));
    return runs->all;
  };
  p.extraOutputs = [&]() -> std::vector<std::pair<std::string, std::string>> {
    std::string body = std::string(kPointHeader) + "\n";
    for (const auto& m : collected) body += pointRow(m) + "\n";
    InputsHash inputs;
    inputs.add("format", "twofacets mechanism point v1").add("point", name).add("plan_sha256", plan.sha256);
    inputs.add("seeds", std::to_string(ctx.seeds.first) + "-" + std::to_string(ctx.seeds.last));
    return {{"mechanism.csv", sealCsv(std::move(body), inputs.hex())}};
  };
  const PointOutcome outcome = runPoint(ctx, p, index, total, reporter);
  g.rows = outcome.rows;
  g.counts = countVerdicts(g.rows);
  // A point left to another shard has no table yet; the shard writes nothing from it (O11).
  g.pairs = outcome.computed || outcome.deferred ? collected : readPointTable(folder + "/mechanism.csv");
  return g;
}

std::string seedsText(SeedRange s) { return std::to_string(s.first) + "-" + std::to_string(s.last); }

std::string gridCsv(const MechanismResult& r) {
  std::string out = std::string(kGridHeader) + "\n";
  auto row = [&](const GridPoint& g, bool paperLike) {
    out += g.id + "," + g.floor.text + "," + g.gamma.text + "," + seedsText(g.seeds) + "," +
           (g.confirmatory ? "confirmatory" : "exploratory") + "," + std::to_string(g.counts.reproduced) + "," +
           std::to_string(g.counts.notReproduced) + "," + std::to_string(g.counts.inconclusive) + "," +
           (paperLike ? "true" : "false") + "," + (g.defaults && !g.confirmatory ? "true" : "false") + "\n";
  };
  for (std::size_t i = 0; i < r.grid.size(); ++i) row(r.grid[i], i == r.paperLike);
  row(r.confirm, true);
  return out;
}

std::string pairsCsv(const MechanismResult& r) {
  std::string out = std::string(kPairsHeader) + "\n";
  auto rows = [&](const GridPoint& g) {
    for (const auto& m : g.pairs) out += g.id + "," + g.floor.text + "," + g.gamma.text + "," + pointRow(m) + "\n";
  };
  for (const auto& g : r.grid) rows(g);
  rows(r.confirm);
  return out;
}

std::string verdictsCsv(const MechanismResult& r) {
  std::string out = std::string(kMechanismVerdictsHeader) + "\n";
  auto rows = [&](const GridPoint& g) {
    for (const auto& c : g.rows)
      out += c.claim + "," + g.id + "," + (g.confirmatory ? "confirmatory" : "exploratory") + "," + c.verdict + "," +
             c.effect + "," + c.ciLow + "," + c.ciHigh + "," + c.pAdjusted + "\n";
  };
  for (const auto& g : r.grid) rows(g);
  rows(r.confirm);
  return out;
}

std::string tableCsv(const MechanismResult& r) {
  std::string out = "claim";
  for (const auto& g : r.grid) out += "," + g.id;
  out += ",confirm\n";
  const auto& first = r.grid.front().rows;
  for (std::size_t i = 0; i < first.size(); ++i) {
    out += first[i].claim;
    for (const auto& g : r.grid) out += "," + g.rows.at(i).verdict;
    out += "," + r.confirm.rows.at(i).verdict + "\n";
  }
  return out;
}

}  // namespace

std::size_t mostPaperLike(const std::vector<GridPoint>& grid) {
  std::size_t best = 0;
  auto better = [](const GridPoint& a, const GridPoint& b) {  // a strictly before b
    if (a.counts.reproduced != b.counts.reproduced) return a.counts.reproduced > b.counts.reproduced;
    if (a.counts.notReproduced != b.counts.notReproduced) return a.counts.notReproduced < b.counts.notReproduced;
    if (a.gamma.value != b.gamma.value) return a.gamma.value > b.gamma.value;
    return a.floor.value > b.floor.value;
  };
  for (std::size_t i = 1; i < grid.size(); ++i)
    if (better(grid[i], grid[best])) best = i;
  return best;
}

MechanismResult runMechanism(const StudyContext& ctx, const MechanismPlan& plan, const claims::ClaimsFile& claimsIn,
                             const std::string& out, const StudyReporter& reporter, SeedRange fresh) {
  if (fresh.first <= ctx.seeds.last && ctx.seeds.first <= fresh.last)
    throw InputError(plan.confirmWhere + ": the confirmation seeds " + seedsText(fresh) + " overlap the study's seeds " +
                     seedsText(ctx.seeds));
  const FolderLock alone = lockStudyFolder(ctx, out);
  StudyContext c = ctx;
  c.powerReplicates = plan.powerReplicates;
  const claims::ClaimsFile claims = withBootstrap(claimsIn, plan.bootstrap);
  MechanismResult result;
  const std::size_t total = plan.floors.size() * plan.gammas.size() + 1;
  std::size_t index = 0;
  for (const auto& gamma : plan.gammas) {
    RunCache cache;  // a baseline's runs differ from one gamma to the next
    for (const auto& floor : plan.floors) {
      const std::string id = gridPointId(floor, gamma);
      result.grid.push_back(runGridPoint(c, plan, claims, out + "/" + id, id, floor, gamma, false, cache, index++, total,
                                         reporter));
    }
  }
  // The presets' own values: the point that is the suite's defaults, if the grid holds it.
  for (const auto& pair : c.plan.pairs())
    if (pair.agent == plan.floorAgents.front()) {
      const RunConfig base = resolveRun(c.specDir, pair.scenario, pair.agent, {});
      for (auto& g : result.grid) g.defaults = g.floor.value == base.agent.temperature.floor && g.gamma.value == base.agent.gamma;
      break;
    }
  awaitEarlierPoints(c);  // the confirmation's point is chosen from the grid's results (O11)
  result.paperLike = mostPaperLike(result.grid);
  const GridPoint& chosen = result.grid[result.paperLike];
  StudyContext confirm = c;
  confirm.seeds = fresh;
  RunCache none;
  result.confirm = runGridPoint(confirm, plan, claims, out + "/confirm", "confirm", chosen.floor, chosen.gamma, true,
                                none, index, total, reporter);

  auto manifest = studyManifest(c, "the mechanism: temperature floor x gamma (issue 13 item 3)", plan.file, plan.sha256,
                                claims);
  manifest["claims_bootstrap"] = plan.bootstrap;
  manifest["probe"] = kProbeVersion;
  manifest["floor_agents"] = plan.floorAgents;
  manifest["paper_like"] = {{"point", chosen.id},
                            {"rule", "spec/algorithms.md Y4: most reproduced; then fewest not reproduced; then the "
                                     "larger gamma; then the larger floor"}};
  manifest["confirm_seeds"] = {{"first", fresh.first}, {"last", fresh.last}, {"count", fresh.count()}};
  writeStudyTables(out, std::move(manifest), {{"grid.csv", gridCsv(result)},
                                              {"pairs.csv", pairsCsv(result)},
                                              {"verdicts.csv", verdictsCsv(result)},
                                              {"table.csv", tableCsv(result)}});
  return result;
}

}  // namespace twofacets::study
