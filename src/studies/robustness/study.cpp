#include "studies/robustness/study.hpp"

#include <filesystem>

#include "claims/verdict.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "maze/optimal.hpp"
#include "io/number.hpp"
#include "run/output.hpp"
#include "stats/clopper_pearson.hpp"
#include "io/folder_lock.hpp"
#include "studies/manifest.hpp"

namespace twofacets::study {
namespace {

namespace fs = std::filesystem;

std::string stemOf(const std::string& path) { return fs::path(path).stem().string(); }

std::map<std::string, int> lengthsOf(const std::map<std::string, const Maze*>& mazes) {
  std::map<std::string, int> out;
  for (const auto& [stem, m] : mazes) out[stem] = shortestPathLength(*m);
  return out;
}

std::string triplesCsv(const RobustnessResult& r) {
  std::string out = std::string(kTriplesHeader) + "\n";
  auto row = [&](const TripleResult& t) {
    out += t.id;
    for (const char* stem : {"M1", "M2", "M3"}) {
      const auto it = t.lengths.find(stem);
      out += ',';
      if (it != t.lengths.end()) out += std::to_string(it->second);
    }
    for (const int n : {t.counts.reproduced, t.counts.notReproduced, t.counts.inconclusive}) {
      out += ',';
      out += std::to_string(n);
    }
    out += '\n';
  };
  for (const auto& t : r.triples) row(t);
  row(r.paper);
  return out;
}

std::string sharesCsv(const std::vector<ClaimShare>& shares) {
  std::string out = std::string(kSharesHeader) + "\n";
  for (const auto& s : shares)
    out += s.claim + "," + std::to_string(s.triples) + "," + std::to_string(s.reproduced) + "," +
           std::to_string(s.notReproduced) + "," + std::to_string(s.inconclusive) + "," + formatDouble(s.share) + "," +
           formatDouble(s.ciLow) + "," + formatDouble(s.ciHigh) + "\n";
  return out;
}

// The power (claims.csv's power column) is the chance the claim's test detects the stated
// alternative, min_effect + 0.5 s (spec/claims.md), at the seeds used; recorded over triples
// because a triple's seeds are fewer than the main job's.
std::string powerCsv(const RobustnessResult& r) {
  std::string text = "claim,triples,power_min,power_mean,power_max,power_paper\n";
  for (std::size_t i = 0; i < r.paper.rows.size(); ++i) {
    double lo = 1, hi = 0, sum = 0;
    std::size_t computed = 0;  // a blank power: not computed (the claim not estimable on that triple)
    for (const auto& t : r.triples) {
      const std::string& cell = t.rows.at(i).power;
      if (cell.empty()) continue;
      const double p = std::stod(cell);
      ++computed;
      lo = std::min(lo, p);
      hi = std::max(hi, p);
      sum += p;
    }
    const bool none = computed == 0;
    text += r.paper.rows[i].claim + "," + std::to_string(r.triples.size()) + "," + formatDouble(none ? 0 : lo) + "," +
            formatDouble(none ? 0 : sum / static_cast<double>(computed)) + "," + formatDouble(none ? 0 : hi) +
            "," + r.paper.rows[i].power + "\n";
  }
  return text;
}

}  // namespace

std::vector<ScenarioMazes> scenarioMazes(const StudyContext& ctx) {
  std::vector<ScenarioMazes> out;
  for (const auto& pair : ctx.plan.pairs()) {
    bool seen = false;
    for (const auto& s : out) seen = seen || s.scenario == pair.scenario;
    if (seen) continue;
    const RunConfig c = resolveRun(ctx.specDir, pair.scenario, pair.agent, {});
    if (c.scenario.mazeAfter.empty())
      throw InputError(ctx.plan.file + ": scenario " + pair.scenario + " has no maze change; the robustness study needs one");
    out.push_back({pair.scenario, stemOf(c.scenario.mazeBefore), stemOf(c.scenario.mazeAfter), c.scenario.mazeBefore,
                   c.scenario.mazeAfter});
  }
  for (const auto& s : out)
    for (const auto& stem : {s.before, s.after})
      if (stem != "M1" && stem != "M2" && stem != "M3")
        throw InputError(ctx.plan.file + ": scenario " + s.scenario + " reads maze " + stem +
                         "; generated triples replace M1, M2 and M3 only");
  return out;
}

std::vector<std::string> mazeStems(const std::vector<ScenarioMazes>& s) {
  std::vector<std::string> out;
  for (const auto& m : s)
    for (const auto& stem : {m.before, m.after})
      if (std::find(out.begin(), out.end(), stem) == out.end()) out.push_back(stem);
  return out;
}

std::vector<std::pair<std::string, std::string>> tripleFiles(const MazeTriple& t, std::uint64_t k,
                                                             std::uint64_t generatorSeed) {
  std::vector<std::pair<std::string, std::string>> out;
  const std::pair<const char*, const Maze*> mazes[] = {{"M1", &t.m1}, {"M2", &t.m2}, {"M3", &t.m3}};
  for (const auto& [name, m] : mazes) {
    const std::string header = "; " + std::string(name) + " of generated triple " + std::to_string(k) +
                               ", generator seed " + std::to_string(generatorSeed) +
                               " (spec/algorithms.md G1-G3); shortest path " +
                               std::to_string(shortestPathLength(*m)) + " steps\n";
    out.emplace_back(std::string(name) + ".maze", header + showMaze(*m));
  }
  return out;
}

void writeTriple(const std::string& dir, const MazeTriple& t, std::uint64_t k, std::uint64_t generatorSeed) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError("--out: cannot create the folder " + dir);
  for (const auto& [name, text] : tripleFiles(t, k, generatorSeed)) writeFileAtomic(dir + "/" + name, text);
}

std::vector<ClaimShare> claimShares(const std::vector<TripleResult>& triples, double confidence) {
  std::vector<ClaimShare> out;
  if (triples.empty()) return out;
  for (std::size_t i = 0; i < triples.front().rows.size(); ++i) {
    ClaimShare s;
    s.claim = triples.front().rows[i].claim;
    for (const auto& t : triples) {
      const auto& v = t.rows.at(i).verdict;
      ++s.triples;
      if (v == claims::verdictName(claims::Verdict::reproduced)) ++s.reproduced;
      else if (claims::threeWayClass(v) == "not_reproduced") ++s.notReproduced;
      else ++s.inconclusive;
    }
    s.share = static_cast<double>(s.reproduced) / static_cast<double>(s.triples);
    const auto ci = stats::clopperPearson(static_cast<std::uint64_t>(s.reproduced), static_cast<std::uint64_t>(s.triples),
                                          confidence);
    s.ciLow = ci.low;
    s.ciHigh = ci.high;
    out.push_back(s);
  }
  return out;
}

RobustnessResult runRobustness(const StudyContext& ctx, const RobustnessPlan& plan, const GeneratorSpec& generator,
                               const claims::ClaimsFile& claims, std::uint64_t triples, const std::string& out,
                               const StudyReporter& reporter) {
  const FolderLock alone = lockStudyFolder(ctx, out);
  const auto scenarios = scenarioMazes(ctx);
  RobustnessResult result;
  const std::size_t total = triples + 1;

  auto evaluate = [&](const std::string& id, const std::map<std::string, int>& lengths,
                      std::vector<std::pair<std::string, std::vector<std::string>>> scenarioSets, std::size_t index) {
    TripleResult t;
    t.id = id;
    t.lengths = lengths;
    PointSpec p;
    p.folder = out + "/" + id;
    p.name = id == "paper" ? "paper" : "triple " + id;
    p.claims = deriveClaims(claims, plan.derivations, lengths, &p.extraInputs);
    p.scenarioSets = std::move(scenarioSets);
    t.rows = runPoint(ctx, p, index, total, reporter).rows;
    t.counts = countVerdicts(t.rows);
    return t;
  };

  // The paper's reconstruction through the same path: its own mazes, their lengths.
  std::map<std::string, Maze> spec;
  for (const auto& s : scenarios) {
    spec.emplace(s.before, loadMaze(s.beforePath));
    spec.emplace(s.after, loadMaze(s.afterPath));
  }
  std::map<std::string, const Maze*> specPtrs;
  for (const auto& [stem, m] : spec) specPtrs[stem] = &m;
  result.paper = evaluate("paper", lengthsOf(specPtrs), {}, 0);

  for (std::uint64_t k = 0; k < triples; ++k) {
    Rng rng = tripleStream(plan.generatorSeed, k);
    const MazeTriple triple = generateTriple(generator.frame, generator.params, rng);
    const std::string dir = out + "/mazes/" + std::to_string(k);
    writeTriple(dir, triple, k, plan.generatorSeed);
    const std::map<std::string, const Maze*> mazes{{"M1", &triple.m1}, {"M2", &triple.m2}, {"M3", &triple.m3}};
    std::vector<std::pair<std::string, std::vector<std::string>>> sets;
    for (const auto& s : scenarios)
      sets.push_back({s.scenario, {"maze.before=" + dir + "/" + s.before + ".maze", "maze.after=" + dir + "/" + s.after + ".maze"}});
    result.triples.push_back(evaluate(std::to_string(k), lengthsOf(mazes), sets, k + 1));
  }
  result.shares = claimShares(result.triples, 0.95);

  nlohmann::ordered_json m =
      studyManifest(ctx, "robustness to the lost Figure 1 (issue 4 item 7, A16)", plan.file, plan.sha256, claims);
  m["seeds"]["per"] = "triple";
  m["generator"] = {{"file", generator.file},
                    {"sha256", generator.sha256},
                    {"frame", generator.framePath},
                    {"seed", plan.generatorSeed},
                    {"stream", "makeStream(generator_seed, \"maze-generate\", \"triple\", k)"},
                    {"block_probability", generator.params.blockProbability},
                    {"reopen_probability", generator.params.reopenProbability}};
  m["triples"] = triples;
  m["shares"] = "share of generated triples whose verdict is reproduced; 95% Clopper-Pearson interval; the paper's "
                "own triple is OUT/paper and the last row of triples.csv, not counted in shares.csv";
  writeStudyTables(out, std::move(m), {{"triples.csv", triplesCsv(result)},
                                       {"shares.csv", sharesCsv(result.shares)},
                                       {"power.csv", powerCsv(result)}});
  return result;
}

}  // namespace twofacets::study
