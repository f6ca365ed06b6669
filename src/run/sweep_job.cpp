#include "run/sweep_job.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/spec.hpp"
#include "core/error.hpp"
#include "io/folder_lock.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "run/identity.hpp"
#include "run/manifest_document.hpp"
#include "run/merge.hpp"
#include "run/output.hpp"

namespace twofacets {
namespace fs = std::filesystem;
namespace {

using nlohmann::ordered_json;

// The first key whose value differs between two objects, as "key (a before, b now)".
std::string firstDifference(const ordered_json& before, const ordered_json& now) {
  for (const auto& [k, v] : now.items())
    if (!before.contains(k)) return "'" + k + "' is new";
    else if (before[k] != v) return "'" + k + "' was " + before[k].dump() + ", now " + v.dump();
  for (const auto& [k, v] : before.items())
    if (!now.contains(k)) return "'" + k + "' is gone";
  return "";
}

// The maze files' hashes by file name. The TOML files are not compared: what they set is in
// the parameters, so an edited comment does not invalidate a sweep.
ordered_json mazeHashes(const ordered_json& manifest) {
  ordered_json out = ordered_json::object();
  for (const auto& [path, hash] : manifest.at("spec_files_sha256").items())
    if (fs::path(path).extension() != ".toml") out[fs::path(path).filename().string()] = hash;
  return out;
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct ResolvedPair {
  RunConfig config;
  Scenario scenario;
  std::string folder;
  std::string params;  // runParamsSha256
};

std::string pairKey(const RunConfig& c) { return c.scenario.name + "/" + c.agent.name; }

// OUT/sweep.json: the parameters of every pair of every plan swept into OUT. A sweep with other
// settings is refused here even when it would touch none of the pairs this shard writes, so
// that one folder never holds pairs of two settings (claims compares pairs with each other).
void claimSweepFolder(const Plan& plan, const SweepOptions& o, const std::vector<ResolvedPair>& pairs) {
  const std::string path = o.out + "/sweep.json";
  const FolderLock lock = FolderLock::wait(o.out, kCommitLock, FolderLock::Mode::exclusive);
  ordered_json record = {{"tool", "twofacets"}, {"pairs", ordered_json::object()}};
  if (const auto existing = readFileIfPresent(path)) {
    try {
      record = unsealJson(*existing, path);
      (void)record.at("pairs").items();
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + "; this folder's sweep record is damaged: use another --out");
    } catch (const nlohmann::json::exception&) {
      throw InputError(path + ": not a sweep record; use another --out");
    }
  }
  bool changed = !fs::exists(path);
  auto& known = record["pairs"];
  for (const auto& p : pairs) {
    const std::string key = pairKey(p.config);
    if (!known.contains(key)) {
      known[key] = p.params;
      changed = true;
    } else if (known[key] != p.params) {
      // The pair's manifest, if it is there, says which parameter differs.
      const std::string manifest = p.folder + "/manifest.json";
      if (const auto existing = readFileIfPresent(manifest)) {
        const std::string conflict = manifestConflict(*existing, sweepManifestJson(plan, o, p.config));
        if (!conflict.empty())
          throw InputError(manifest + ": this folder holds a sweep with other settings (" + conflict +
                           "); use another --out");
      }
      throw InputError(path + ": this folder holds a sweep of " + key +
                       " with other parameters (see its manifest.json); use another --out");
    }
  }
  if (changed) writeFileAtomic(path, sealJson(record));
}

// Writes the pair's manifest unless one is there from a sweep with other settings, whose
// chunks this sweep would otherwise mix with its own.
void claimFolder(const Plan& plan, const SweepOptions& o, const ResolvedPair& p) {
  const std::string path = p.folder + "/manifest.json";
  const FolderLock lock = FolderLock::wait(p.folder, kCommitLock, FolderLock::Mode::exclusive);
  const std::string fresh = sweepManifestJson(plan, o, p.config);
  if (const auto existing = readFileIfPresent(path)) {
    const std::string conflict = manifestConflict(*existing, fresh);
    if (!conflict.empty())
      throw InputError(path + ": this folder holds a sweep with other settings (" + conflict +
                       "); use another --out");
  }
  writeFileAtomic(path, fresh);
}

}  // namespace

std::string sweepManifestJson(const Plan& plan, const SweepOptions& o, const RunConfig& config) {
  auto j = manifestDocument(config, o.seeds, o.threads, o.argv);
  j["plan"] = {{"file", plan.file},
               {"sha256", sha256File(plan.file, kSpecFileLimit)},
               {"chunk_seeds", plan.chunkSeeds}};  // no shard: every shard writes this same manifest (O11)
  return sealJson(std::move(j));
}

std::string manifestConflict(const std::string& existing, const std::string& fresh) {
  ordered_json before, now = unsealJson(fresh, "manifest.json");
  try {
    before = unsealJson(existing, "manifest.json");
    if (before.at("root_seed") != now.at("root_seed")) return "root_seed differs";
    for (const char* key : {"agent_parameters", "scenario_parameters"})
      if (auto d = firstDifference(before.at(key), now.at(key)); !d.empty()) return std::string(key) + ": " + d;
    if (auto d = firstDifference(mazeHashes(before), mazeHashes(now)); !d.empty()) return "maze file " + d;
    if (before.at("plan").at("chunk_seeds") != now.at("plan").at("chunk_seeds")) return "chunk_seeds differs";
    if (!before.contains("params_sha256") || before.at("params_sha256") != now.at("params_sha256"))
      return "params_sha256 differs";
  } catch (const nlohmann::json::exception&) {
    return "its manifest.json is not a sweep manifest";
  } catch (const InputError& e) {
    return std::string(e.what()).substr(std::string_view("manifest.json: ").size());
  }
  return "";
}

SweepSummary runSweep(const Plan& plan, const SweepOptions& o, const SweepProgressFn& progress,
                      const SweepNoticeFn& notice) {
  const auto pairs = plan.pairs();
  const auto jobs = shardJobs(pairs.size(), o.seeds, plan.chunkSeeds, o.shard);
  // Every pair is resolved before anything runs, so a bad --set fails at once, not hours in.
  std::vector<ResolvedPair> resolved;
  for (const auto& pair : pairs) {
    RunConfig config = resolveRun(o.specDir, pair.scenario, pair.agent, o.sets);
    requireResultsFit(o.seeds, config.scenario.epochs, "--seeds");  // the merged epochs.csv
    Scenario scenario = buildScenario(config.scenario);
    std::string params = runParamsSha256(config);
    resolved.push_back({std::move(config), std::move(scenario), pairDir(o.out, pair), std::move(params)});
  }
  std::error_code mkdirError;
  fs::create_directories(o.out, mkdirError);
  if (mkdirError || !fs::is_directory(o.out)) throw InputError("--out " + o.out + ": cannot create the folder");
  // Shards of one sweep run side by side (shared); merge and run take it alone (exclusive).
  const FolderLock sweeping = FolderLock::take(o.out, kSweepLock, FolderLock::Mode::shared,
                                               o.out + ": a merge is writing into this folder; sweep after it has finished");
  const std::string shardName = std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count);
  const FolderLock shardLock = FolderLock::take(
      o.out, "shard-" + std::to_string(o.shard.index) + "-of-" + std::to_string(o.shard.count), FolderLock::Mode::exclusive,
      o.out + ": shard " + shardName + " of a sweep is already running into this folder");
  claimSweepFolder(plan, o, resolved);
  SweepSummary summary;
  summary.chunks = jobs.size();
  std::vector<bool> used(pairs.size(), false);
  SweepProgress state;
  state.chunksTotal = jobs.size();
  for (const auto& job : jobs) {
    state.seedsTotal += job.seeds.count();
    if (used[job.pair]) continue;
    used[job.pair] = true;
    ++summary.pairs;
    const auto& p = resolved[job.pair];
    std::error_code ec;
    fs::create_directories(p.folder + "/chunks", ec);
    if (ec) throw InputError("--out " + o.out + ": cannot create " + p.folder + "/chunks: " + ec.message());
    claimFolder(plan, o, p);
  }

  std::optional<std::chrono::steady_clock::time_point> start;
  auto report = [&] {
    if (start) state.seconds = secondsSince(*start);
    if (progress) progress(state);
  };
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const auto& job = jobs[i];
    const auto& p = resolved[job.pair];
    const std::string path = p.folder + "/chunks/" + chunkFileName(job.seeds);
    if (const auto text = readFileIfPresent(path)) {
      const ChunkSpec spec{p.config.scenario.name, p.config.agent.name, job.seeds, p.config.scenario.epochs, p.params};
      const std::string problem = chunkProblem(*text, spec);
      if (problem.empty()) {
        ++summary.found;
        ++state.chunksDone;
        state.seedsDone += job.seeds.count();
        report();
        continue;
      }
      if (notice) notice(path + ": " + problem + "; computing it again");
    }
    if (!start) start = std::chrono::steady_clock::now();
    const std::uint64_t doneBefore = state.seedsDone, computedBefore = state.seedsComputed;
    const ProgressFn seedProgress = [&](std::uint64_t done, std::uint64_t) {
      state.seedsDone = doneBefore + done;
      state.seedsComputed = computedBefore + done;
      report();
    };
    writeFileAtomic(path, sealCsv(runEpochsCsv(p.scenario, p.config.agent, p.config.rootSeed, job.seeds, o.threads,
                                               seedProgress),
                                  p.params));
    ++state.chunksDone;
    ++summary.computed;
    report();
    if (o.stopAfterChunks != 0 && summary.computed == o.stopAfterChunks && i + 1 < jobs.size()) {
      summary.stopped = true;
      break;
    }
  }
  summary.seedsComputed = state.seedsComputed;
  summary.seconds = start ? secondsSince(*start) : 0;
  return summary;
}

}  // namespace twofacets
