#include "studies/scale/study.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "core/parallel.hpp"

#include "claims/evaluate.hpp"
#include "claims/per_seed.hpp"
#include "claims/report.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/folder_lock.hpp"
#include "io/seal.hpp"
#include "maze/generate.hpp"
#include "maze/optimal.hpp"
#include "io/number.hpp"
#include "run/output.hpp"
#include "stats/clopper_pearson.hpp"
#include "stats/descriptive.hpp"
#include "io/csv_table.hpp"
#include "studies/manifest.hpp"
#include "studies/robustness/study.hpp"

namespace twofacets::study {
namespace {

constexpr double kConfidence = 0.95;

std::string runsCsv(const std::vector<ScaleRun>& runs) {
  std::string out = std::string(kScaleRunsHeader) + "\n";
  for (const auto& r : runs)
    out += std::to_string(r.side) + "," + std::to_string(r.triple) + "," + r.scenario + "," + r.agent + "," +
           std::to_string(r.seed) + "," + std::to_string(r.shortestBefore) + "," + std::to_string(r.shortestAfter) +
           "," + scaleMeasureName(r.measure) + "," + formatDouble(r.epochsAfterChange) + "," + (r.found ? "1" : "0") +
           "," + formatDouble(r.finalStepsRatio) + "," + formatDouble(r.finalErrorPerStep) + "\n";
  return out;
}

// Reads a point's runs.csv back (sealed by the point with `inputs`).
std::vector<ScaleRun> readRuns(const std::string& path, const std::string& inputs) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": cannot read the scale runs");
  const CsvTable t = readCsvTable(path, inputs, "this point's inputs");
  t.expectHeader(kScaleRunsHeader, "a scale runs table");
  std::vector<ScaleRun> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    ScaleRun r;
    r.side = static_cast<int>(t.whole(i, "side"));
    r.triple = static_cast<std::uint64_t>(t.whole(i, "triple"));
    r.scenario = t.text(i, "scenario");
    r.agent = t.text(i, "agent");
    r.seed = static_cast<std::uint64_t>(t.whole(i, "seed"));
    r.shortestBefore = static_cast<int>(t.whole(i, "shortest_before"));
    r.shortestAfter = static_cast<int>(t.whole(i, "shortest_after"));
    const std::string& measure = t.text(i, "measure");
    if (measure == "readapt_epochs") r.measure = ScaleMeasure::readaptEpochs;
    else if (measure == "shortcut_epochs") r.measure = ScaleMeasure::shortcutEpochs;
    else throw InputError(t.where(i) + ": unknown measure '" + measure + "'");
    r.epochsAfterChange = t.number(i, "epochs_after_change");
    r.found = t.text(i, "found") == "1";
    r.finalStepsRatio = t.number(i, "final_steps_ratio");
    r.finalErrorPerStep = t.number(i, "final_error_per_step");
    out.push_back(std::move(r));
  }
  return out;
}

ScaleBand meanBand(const ScaleRun& key, const char* measure, const std::vector<double>& x) {
  ScaleBand b{key.side, key.scenario, key.agent, measure, x.size(), stats::mean(x), 0, 0};
  b.low = b.high = b.mean;
  if (x.size() >= 2) {
    const double n = static_cast<double>(x.size());
    const double t = boost::math::quantile(boost::math::students_t(n - 1), (1 + kConfidence) / 2);
    const double half = t * std::sqrt(stats::sampleVariance(x) / n);
    b.low = b.mean - half;
    b.high = b.mean + half;
  }
  return b;
}

std::string bandsCsv(const std::vector<ScaleBand>& bands) {
  std::string out = std::string(kScaleSummaryHeader) + "\n";
  for (const auto& b : bands)
    out += std::to_string(b.side) + "," + b.scenario + "," + b.agent + "," + b.measure + "," + std::to_string(b.runs) +
           "," + formatDouble(b.mean) + "," + formatDouble(b.low) + "," + formatDouble(b.high) + "\n";
  return out;
}

// The runs of one side, scenario and agent, in (triple, seed) order.
std::vector<const ScaleRun*> runsOf(const std::vector<ScaleRun>& runs, int side, const std::string& scenario,
                                    const std::string& agent) {
  std::vector<const ScaleRun*> out;
  for (const auto& r : runs)
    if (r.side == side && r.scenario == scenario && r.agent == agent) out.push_back(&r);
  return out;
}

}  // namespace

std::vector<MazeUnit> mazeUnits(const std::vector<ScaleRun>& runs, int side, const std::string& scenario,
                                const std::string& agent) {
  std::map<std::uint64_t, std::vector<const ScaleRun*>> byTriple;
  for (const ScaleRun* r : runsOf(runs, side, scenario, agent)) byTriple[r->triple].push_back(r);
  std::vector<MazeUnit> out;
  for (const auto& [triple, group] : byTriple) {
    MazeUnit u;
    u.triple = triple;
    u.runs = group.size();
    double sum = 0, events = 0;
    for (const ScaleRun* r : group) {
      sum += r->epochsAfterChange;
      events += r->found ? 1 : 0;
    }
    u.restrictedMean = sum / static_cast<double>(u.runs);
    u.eventShare = events / static_cast<double>(u.runs);
    out.push_back(u);
  }
  return out;
}

ScaleRun measureRun(const ScalePlan& plan, const ScaledProtocol& protocol, ScaleMeasure measure, int shortestBefore,
                    int shortestAfter, const SeedResult& result, int firstVisit) {
  if (static_cast<std::int64_t>(result.epochs.size()) != protocol.epochs)
    throw InputError("scale: seed " + std::to_string(result.seed) + " has " + std::to_string(result.epochs.size()) +
                     " epochs, the protocol " + std::to_string(protocol.epochs));
  const claims::EpochTable table = epochTableOf("scale run", "", "", {result});
  const claims::EpochWindow after{static_cast<int>(protocol.changeEpoch), static_cast<int>(protocol.epochs)};
  ScaleRun r;
  r.seed = result.seed;
  r.measure = measure;
  r.shortestBefore = shortestBefore;
  r.shortestAfter = shortestAfter;
  // S1: within tolerance x the new shortest path, run_length epochs in a row (the claims'
  // adaptation epoch). S2: the first epoch after the change that entered the opened cell.
  const bool s1 = measure == ScaleMeasure::readaptEpochs;
  if (!s1 && (firstVisit != 0 && (firstVisit < after.first || firstVisit > after.last)))
    throw std::logic_error("scale: a first visit outside the epochs after the change");
  const double e = s1 ? claims::adaptationEpoch(table, 0, after, plan.measures.tolerance * static_cast<double>(shortestAfter),
                                                plan.measures.runLength)
                      : static_cast<double>(firstVisit == 0 ? after.last + 1 : firstVisit);
  r.epochsAfterChange = e - static_cast<double>(protocol.changeEpoch) + 1;
  r.found = e <= static_cast<double>(protocol.epochs);
  const claims::EpochWindow last{static_cast<int>(finalWindowFirst(plan.measures, protocol.epochs)),
                                 static_cast<int>(protocol.epochs)};
  const double length = static_cast<double>(shortestAfter);
  r.finalStepsRatio = claims::windowMean(table, claims::Metric::steps, 0, last) / length;
  r.finalErrorPerStep = claims::windowMean(table, claims::Metric::estimationError, 0, last) / length;
  return r;
}

std::vector<ScaleBand> scaleBands(const std::vector<ScaleRun>& runs) {
  std::vector<ScaleBand> out;
  std::vector<std::tuple<int, std::string, std::string>> keys;
  for (const auto& r : runs) {
    const auto key = std::make_tuple(r.side, r.scenario, r.agent);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  for (const auto& [side, scenario, agent] : keys) {
    const auto group = runsOf(runs, side, scenario, agent);
    std::vector<double> epochs, steps, error;
    std::uint64_t found = 0;
    for (const ScaleRun* r : group) {
      epochs.push_back(r->epochsAfterChange);
      steps.push_back(r->finalStepsRatio);
      error.push_back(r->finalErrorPerStep);
      found += r->found ? 1 : 0;
    }
    const ScaleRun& key = *group.front();
    out.push_back(meanBand(key, "epochs_after_change", epochs));
    const auto ci = stats::clopperPearson(found, group.size(), kConfidence);
    out.push_back({side, scenario, agent, "found", group.size(),
                   static_cast<double>(found) / static_cast<double>(group.size()), ci.low, ci.high});
    out.push_back(meanBand(key, "final_steps_ratio", steps));
    out.push_back(meanBand(key, "final_error_per_step", error));
  }
  return out;
}

ScaleResult runScale(const StudyContext& ctx, const ScalePlan& plan, const GeneratorSpec& generator,
                     const claims::Family& family, bool test, const std::string& out, const StudyReporter& reporter) {
  const FolderLock alone = lockStudyFolder(ctx, out);  // shards share it (O11); a grid: no awaitEarlierPoints
  const auto scenarios = scenarioMazes(ctx);
  ScaleResult result;
  std::size_t total = 0, index = 0;
  for (const auto& s : plan.sizes) total += test ? s.testMazes : s.mazes;
  std::map<std::string, std::string> runFiles;  // path -> sha256, the claims' inputs
  std::vector<std::pair<std::string, std::string>> points;  // runs.csv and the inputs it is sealed with

  for (const auto& size : plan.sizes) {
    StudyContext sized = ctx;
    sized.seeds = test ? size.testSeeds : size.seeds;
    const ScaledProtocol protocol = scaledProtocol(plan.scaling, size.side);
    const std::string n = std::to_string(size.side);
    const std::uint64_t mazes = test ? size.testMazes : size.mazes;
    for (std::uint64_t k = 0; k < mazes; ++k, ++index) {
      // G6: drawn and checked before anything of it is written.
      const MazeTriple triple = generateSizedTriple(size.side, generator.params, plan.generatorSeed, k);
      const std::string dir = out + "/mazes/" + n + "/" + std::to_string(k);
      writeTriple(dir, triple, k, plan.generatorSeed);
      const std::map<std::string, const Maze*> mazesOf{{"M1", &triple.m1}, {"M2", &triple.m2}, {"M3", &triple.m3}};

      PointSpec p;
      p.folder = out + "/" + n + "/" + std::to_string(k);
      p.name = n + "x" + n + " triple " + std::to_string(k);
      p.sets = {"epoch.cap=" + std::to_string(protocol.cap), "epoch.count=" + std::to_string(protocol.epochs),
                "maze.change_epoch=" + std::to_string(protocol.changeEpoch)};
      p.claims.path = plan.file;
      p.claims.sha256 = plan.sha256;
      p.claims.family = family;
      for (const auto& s : scenarios)
        p.scenarioSets.push_back(
            {s.scenario, {"maze.before=" + dir + "/" + s.before + ".maze", "maze.after=" + dir + "/" + s.after + ".maze"}});
      p.extraInputs = {{"scale.side", n},
                       {"scale.triple", std::to_string(k)},
                       {"scale.generator_seed", std::to_string(plan.generatorSeed)},
                       {"scale.generator_sha256", generator.sha256},
                       {"scale.tolerance", formatDouble(plan.measures.tolerance)},
                       {"scale.run_length", std::to_string(plan.measures.runLength)},
                       {"scale.final_epochs_percent", std::to_string(plan.measures.finalPercent)}};
      InputsHash inputs;
      inputs.add("format", "twofacets scale runs v1");
      for (const auto& [key, value] : p.extraInputs) inputs.add(key, value);
      for (const auto& set : p.sets) inputs.add("set", set);
      for (const auto& [stem, m] : mazesOf) inputs.add("maze " + stem, sha256Hex(showMaze(*m)));
      inputs.add("seeds", std::to_string(sized.seeds.first) + "-" + std::to_string(sized.seeds.last));
      const std::string runsInputs = inputs.hex();

      // S2's short cut is the one cell M3 opens (G3); "found" is the agent's first step onto it
      // after the change, seen through runSeed's trace (the same records as without one).
      int opened = -1;
      for (int c = 0; c < triple.m1.size(); ++c)
        if (!triple.m1.isFree(c) && triple.m3.isFree(c)) opened = c;
      auto collected = std::make_shared<std::vector<ScaleRun>>();
      p.runPair = [&, collected, opened](const PlanPair& pair, const RunConfig& config, const Scenario& scenario,
                                          SeedRange seeds, int threads, const ProgressFn& progress) {
        const auto sm = std::find_if(scenarios.begin(), scenarios.end(),
                                     [&](const ScenarioMazes& s) { return s.scenario == pair.scenario; });
        if (sm == scenarios.end()) throw InputError("scale: scenario " + pair.scenario + " has no maze change");
        const ScaleMeasure measure = sm->after == "M2" ? ScaleMeasure::readaptEpochs : ScaleMeasure::shortcutEpochs;
        const int before = shortestPathLength(*mazesOf.at(sm->before)), after = shortestPathLength(*mazesOf.at(sm->after));
        std::vector<SeedResult> results;
        std::vector<int> visits(seeds.count(), 0);
        if (measure == ScaleMeasure::readaptEpochs) {
          results = runSeeds(scenario, config.agent, config.rootSeed, seeds, threads, progress);
        } else {
          results.resize(seeds.count());
          std::uint64_t done = 0;
          std::mutex progressLock;  // the reporter is not called from two threads at once
          const int change = static_cast<int>(protocol.changeEpoch);
          forEachIndex(seeds.count(), threads, [&](std::size_t i) {
            const std::uint64_t seed = seeds.first + i;
            int first = 0;
            const TraceSink sink = [&first, change, opened](const StepTrace& t) {
              if (first == 0 && t.epoch >= change && t.state == opened) first = t.epoch;
            };
            results[i] = {seed, runSeed(scenario, config.agent,
                                        makeStream(config.rootSeed, scenario.params.name, config.agent.name, seed), &sink)};
            visits[i] = first;
            const std::lock_guard<std::mutex> lock(progressLock);
            ++done;
            if (progress) progress(done, seeds.count());
          });
        }
        for (std::size_t i = 0; i < results.size(); ++i) {
          ScaleRun run = measureRun(plan, protocol, measure, before, after, results[i], visits[i]);
          run.side = size.side;
          run.triple = k;
          run.scenario = pair.scenario;
          run.agent = pair.agent;
          collected->push_back(std::move(run));
        }
        return results;
      };
      p.extraOutputs = [collected, runsInputs]() -> std::vector<std::pair<std::string, std::string>> {
        return {{"runs.csv", sealCsv(runsCsv(*collected), runsInputs)}};
      };
      (void)runPoint(sized, p, index, total, reporter);
      points.emplace_back(p.folder + "/runs.csv", runsInputs);
    }
  }
  // Every point's runs are read back from its file once all points exist (a point computed
  // now, found, or computed by another process), so the tables rest on the files alone.
  nlohmann::ordered_json m = studyManifest(ctx, "large state spaces (issue 15 item 3)", plan.file, plan.sha256,
                                           claims::ClaimsFile{plan.file, plan.sha256, family, {}, {}});
  for (const auto& [runsPath, runsInputs] : points) {
    auto runs = readRuns(runsPath, runsInputs);
    runFiles[runsPath] = sha256File(runsPath);
    for (auto& r : runs) result.runs.push_back(std::move(r));
  }
  result.bands = scaleBands(result.runs);

  // The claims: per side, each claim-side its own hypothesis, Holm over them all. The unit is the
  // maze (issue 21 item 9): a maze's seeds share its layout, which decides much of the outcome,
  // so they are not independent replicates of the side; both agents ran on every triple, so the
  // mazes pair them.
  claims::ClaimsFile file;
  file.path = plan.file;
  file.sha256 = plan.sha256;
  file.family = family;
  std::vector<claims::ClaimResult> results;
  claims::EvaluateOptions options;
  options.rootSeed = ctx.rootSeed;
  options.powerReplicates = ctx.powerReplicates;
  options.threads = ctx.threads;
  for (const auto& sc : plan.claims)
    for (const int side : sc.sides) {
      const ScaledProtocol protocol = scaledProtocol(plan.scaling, side);
      claims::Claim c;
      c.id = sc.id + "-" + std::to_string(side);
      c.figure = "scale";
      c.section = "issue 15 item 3";
      c.quote = sc.reason;
      c.statement = sc.statement + ", " + std::to_string(side) + " x " + std::to_string(side);
      c.testReason = "per generated maze, the mean over its seeds of the epochs after the change, each censored at " +
                     std::to_string(protocol.epochs - protocol.changeEpoch + 2) +
                     " (the restricted mean up to it); paired t over the mazes, both agents having run on each";
      c.where = sc.where;
      c.scenario = sc.scenario;
      c.family = "scale";
      c.confirmatory = false;  // derived from the paper's claims at sizes it never ran
      c.metric = claims::Metric::steps;
      c.summary = claims::Summary::adaptationEpoch;
      c.windows = {{static_cast<int>(protocol.changeEpoch), static_cast<int>(protocol.epochs)}};
      c.kind = claims::Kind::compare;
      c.agents = sc.agents;
      c.direction = sc.direction;
      c.test = sc.test;
      c.estimand = claims::Estimand::mean;  // over mazes, of each maze's restricted mean
      c.pairing = claims::Pairing::paired;
      c.unit = claims::Unit::maze;
      c.unitValueText = "mean over its seeds of the epochs after the change until " +
                        std::string(sc.measure == ScaleMeasure::readaptEpochs
                                        ? std::to_string(plan.measures.runLength) + " epochs in a row within " +
                                              formatDouble(plan.measures.tolerance) + " x the new shortest path"
                                        : "the first step onto the opened cell") +
                        " (never: " + std::to_string(protocol.epochs - protocol.changeEpoch + 2) + ")";
      c.tolerance = plan.measures.tolerance;
      c.runLength = sc.measure == ScaleMeasure::readaptEpochs ? plan.measures.runLength : 1;
      std::vector<claims::GroupSummary> groups;
      for (const auto& agent : sc.agents) {
        claims::GroupSummary g;
        g.agent = agent;
        g.file = out + "/" + std::to_string(side) + "/*/runs.csv";
        for (const MazeUnit& u : mazeUnits(result.runs, side, sc.scenario, agent)) {
          g.seeds.push_back(u.triple);  // the unit's key, the same triples for both agents
          g.values.push_back(u.restrictedMean);
        }
        if (g.values.size() < 2)
          throw InputError(sc.where + ": claim " + c.id + " has " + std::to_string(g.values.size()) + " mazes of " +
                           agent + "; a paired comparison over mazes needs at least 2");
        g.mean = stats::mean(g.values);
        g.median = stats::median(g.values);
        g.iqm = stats::interquartileMean(g.values);
        groups.push_back(std::move(g));
      }
      if (groups[0].seeds != groups[1].seeds)
        throw InputError(sc.where + ": claim " + c.id + ": the two agents' runs are not on the same mazes");
      file.claims.push_back(c);
      results.push_back(claims::evaluateClaim(c, std::move(groups), family, options));
    }
  claims::adjustWithinFamilies(results, family, options);
  claims::Evaluation ev;
  ev.file = file;
  ev.resultsDir = out;
  ev.options = options;
  ev.results = std::move(results);
  ev.inputHashes = runFiles;
  writeFileAtomic(out + "/claims.json", claims::claimsJson(ev));
  writeFileAtomic(out + "/claims.csv", claims::claimsCsv(ev));

  m["seeds"] = {{"per", "side"}, {"set", test ? "test" : "plan"}};
  m["generator"] = {{"file", generator.file},
                    {"sha256", generator.sha256},
                    {"seed", plan.generatorSeed},
                    {"stream", "G5: makeStream(generator_seed, \"maze-generate\", \"triple-NxN\", k); \"triple\" at N = 7"}};
  nlohmann::ordered_json sizes = nlohmann::ordered_json::array();
  for (const auto& s : plan.sizes) {
    const ScaledProtocol pr = scaledProtocol(plan.scaling, s.side);
    const SeedRange seeds = test ? s.testSeeds : s.seeds;
    sizes.push_back({{"side", s.side},
                     {"mazes", test ? s.testMazes : s.mazes},
                     {"seeds", {{"first", seeds.first}, {"last", seeds.last}}},
                     {"cap", pr.cap},
                     {"epochs", pr.epochs},
                     {"change_epoch", pr.changeEpoch}});
  }
  m["sizes"] = sizes;
  m["claims_csv_sha256"] = sha256File(out + "/claims.csv");
  m["bands"] = "epochs and ratios: mean over runs with a 95% t interval; found: share with a 95% Clopper-Pearson interval";
  writeStudyTables(out, std::move(m), {{"runs.csv", runsCsv(result.runs)}, {"summary.csv", bandsCsv(result.bands)}},
                   {"claims.csv"});
  return result;
}

}  // namespace twofacets::study
