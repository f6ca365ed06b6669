#include "studies/point.hpp"

#include "claims/verdict.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "run/identity.hpp"
#include "run/output.hpp"
#include "io/csv_table.hpp"
#include "studies/manifest.hpp"
#include "studies/shard.hpp"
#include "io/manifest.hpp"

namespace twofacets::study {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

struct ResolvedPair {
  PlanPair pair;
  RunConfig config;
};

using PerName = std::vector<std::pair<std::string, std::vector<std::string>>>;

std::vector<ResolvedPair> resolvePairs(const StudyContext& ctx, const std::vector<std::string>& sets,
                                       const PerName& scenarioSets = {}, const PerName& agentSets = {}) {
  std::vector<ResolvedPair> out;
  for (const auto& pair : ctx.plan.pairs()) {
    std::vector<std::string> all = sets;
    for (const auto& [scenario, extra] : scenarioSets)
      if (scenario == pair.scenario) all.insert(all.end(), extra.begin(), extra.end());
    for (const auto& [agent, extra] : agentSets)
      if (agent == pair.agent) all.insert(all.end(), extra.begin(), extra.end());
    out.push_back({pair, resolveRun(ctx.specDir, pair.scenario, pair.agent, all)});
  }
  return out;
}

// Every claim must read a pair the plan runs: there is no results folder to fall back on.
void requirePairsOfClaims(const claims::ClaimsFile& file, const std::vector<PlanPair>& pairs, const std::string& plan) {
  for (const auto& c : file.claims)
    for (const auto& a : c.agents) {
      bool found = false;
      for (const auto& p : pairs) found = found || (p.scenario == c.scenario && p.agent == a);
      if (!found)
        throw InputError(c.where + ": claim " + c.id + " reads (" + c.scenario + ", " + a + "), which " + plan +
                         " does not run");
    }
}

// Everything a point's verdicts depend on. Two points with equal inputs have equal outputs.
ordered_json inputsJson(const StudyContext& ctx, const PointSpec& point, const std::vector<ResolvedPair>& pairs) {
  ordered_json j;
  j["sets"] = point.sets;
  ordered_json perScenario = ordered_json::object();
  for (const auto& [scenario, extra] : point.scenarioSets) perScenario[scenario] = extra;
  j["scenario_sets"] = perScenario;
  if (!point.agentSets.empty()) {  // only when used: the other studies' inputs stay as they were
    ordered_json perAgent = ordered_json::object();
    for (const auto& [agent, extra] : point.agentSets) perAgent[agent] = extra;
    j["agent_sets"] = perAgent;
  }
  j["seeds"] = {{"first", ctx.seeds.first}, {"last", ctx.seeds.last}, {"count", ctx.seeds.count()}};
  j["root_seed"] = ctx.rootSeed;
  j["power_replicates"] = ctx.powerReplicates;
  j["plan"] = {{"file", ctx.plan.file}, {"sha256", sha256File(ctx.plan.file)}};
  j["claims"] = {{"file", point.claims.path}, {"sha256", point.claims.sha256}};
  ordered_json extra = ordered_json::object();
  for (const auto& [k, v] : point.extraInputs) extra[k] = v;
  j["extra"] = extra;
  std::set<std::string> files;
  for (const auto& p : pairs) files.insert(p.config.files.begin(), p.config.files.end());
  ordered_json hashes = ordered_json::object();
  for (const auto& f : files) hashes[f] = sha256File(f);
  j["spec_files_sha256"] = hashes;
  return j;
}

// An absent file reads as empty: the callers treat it as "no point here".
std::string readText(const std::string& path) { return readFileIfPresent(path).value_or(std::string()); }

// True when FOLDER holds a complete point (manifest written last, outputs' hashes recorded)
// under the same inputs (under any inputs when `inputs` is null).
bool reusable(const std::string& folder, const ordered_json& inputs) {
  const std::string text = readText(folder + "/manifest.json");
  if (text.empty()) return false;
  try {
    const auto m = unsealJson(text, folder + "/manifest.json");
    if (!inputs.is_null() && m.at("inputs") != inputs) return false;
    for (const auto& [file, sha] : m.at("outputs").items())
      if (!fs::exists(folder + "/" + file) || sha256File(folder + "/" + file) != sha.get<std::string>()) return false;
    return true;
  } catch (const nlohmann::json::exception&) {
    return false;
  } catch (const InputError&) {
    return false;  // a damaged point is computed again, never trusted
  }
}

// The first leaf where two inputs documents differ, as "key.key: got, expected want".
std::string firstDifference(const ordered_json& got, const ordered_json& want, const std::string& at = "") {
  if (got.is_object() && want.is_object()) {
    for (const auto& [k, v] : want.items()) {
      const std::string key = at.empty() ? k : at + "." + k;
      if (!got.contains(k)) return key + ": absent, expected " + v.dump();
      if (got.at(k) != v) return firstDifference(got.at(k), v, key);
    }
    for (const auto& [k, v] : got.items())
      if (!want.contains(k)) return (at.empty() ? k : at + "." + k) + ": " + v.dump() + ", expected none";
  }
  return (at.empty() ? std::string("inputs") : at) + ": " + got.dump() + ", expected " + want.dump();
}

// O11a: a complete point made with other inputs is not this study's to change in place.
void refuseOtherPoint(const StudyContext& ctx, const std::string& folder, const ordered_json& inputs) {
  if (ctx.replace || !reusable(folder, ordered_json())) return;
  const std::string path = folder + "/manifest.json";
  const auto m = unsealJson(readText(path), path);
  throw InputError(path + ": a point made with other inputs (" + firstDifference(m.at("inputs"), inputs) +
                   "); --replace computes it again, or use another --out (spec/algorithms.md O11a)");
}

// Copies a complete point with the same inputs into `folder` (manifest last, renamed).
void copyPoint(const std::string& from, const std::string& folder, const std::string& name) {
  auto m = unsealJson(readText(from + "/manifest.json"), from + "/manifest.json");
  for (const auto& [file, sha] : m.at("outputs").items()) writeFileAtomic(folder + "/" + file, readText(from + "/" + file));
  m["point"] = name;
  m["copied_from"] = from;
  writeFileAtomic(folder + "/manifest.json", sealJson(std::move(m)));
}

void createFolder(const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) throw InputError("--out: cannot create the folder " + folder);
}

// A point's manifest starts like the study's, in a shard too.
ordered_json pointManifestHead(const StudyContext& ctx) {
  ordered_json m = twofacets::manifestHead("twofacets");
  m["command"] = ctx.argv;
  m["threads"] = ctx.threads;
  return m;
}

std::string shardText(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

// How far a shard got: its closing line on stderr (exit 0).
ShardFinished shardFinished(const StudyShard& s, const std::string& where) {
  return {s.command + " --shard " + shardText(s.shard) + ": points: " + std::to_string(s.computed) + " computed, " +
          std::to_string(s.found) + " found complete, " + std::to_string(s.left) + " left to other shards; stopped " +
          where + " (the same command without --shard finishes the study, spec/algorithms.md O11)"};
}

// Every claim inconclusive, numbers nan: what a study may count for a point another shard computes.
std::vector<ClaimRow> placeholderRows(const claims::ClaimsFile& file) {
  std::vector<ClaimRow> rows;
  const std::string verdict = claims::verdictName(claims::Verdict::inconclusive);
  for (const auto& c : file.claims) rows.push_back({c.id, verdict, "nan", "nan", "nan", "nan", "nan"});
  return rows;
}

}  // namespace

ordered_json manifestHead(const StudyContext& ctx) {
  if (ctx.shard) throw shardFinished(*ctx.shard, "before the study's tables");
  return pointManifestHead(ctx);
}

void awaitEarlierPoints(const StudyContext& ctx) {
  if (ctx.shard && ctx.shard->left > 0) throw shardFinished(*ctx.shard, "where the study needs every earlier point");
}

FolderLock lockStudyFolder(const StudyContext& ctx, const std::string& out) {
  if (!ctx.shard) return lockStudyFolder(out);
  createFolder(out);
  const Shard& s = ctx.shard->shard;
  FolderLock study = FolderLock::take(out, "study", FolderLock::Mode::shared,
                                      out + ": a study without --shard is writing into this folder; wait for it");
  ctx.shard->shardLock = FolderLock::take(
      out, "study-shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count), FolderLock::Mode::exclusive,
      out + ": shard " + shardText(s) + " of this study is already running into this folder");
  return study;
}

FolderLock lockStudyFolder(const std::string& out) {
  createFolder(out);
  return FolderLock::take(out, "study", FolderLock::Mode::exclusive,
                          out + ": another study is writing into this folder; wait for it or use another --out");
}

void writeStudyTables(const std::string& out, ordered_json manifest,
                      const std::vector<std::pair<std::string, std::string>>& tables,
                      const std::vector<std::string>& written) {
  if (manifest.contains("point_inputs")) {  // O11a: by folder relative to OUT, where `verify` finds them
    ordered_json points = ordered_json::object();
    for (const auto& [folder, sha] : manifest.at("point_inputs").items())
      points[fs::path(folder).lexically_relative(out).generic_string()] = sha;
    manifest["point_inputs"] = points;
  }
  const std::string inputs = studyInputs(manifest);
  StagedFiles staged(out);
  ordered_json outputs = ordered_json::object();
  for (const auto& name : written) {
    const std::string path = out + "/" + name;
    outputs[name] = unsealCsv(readFileText(path), path).seal.sha256;
  }
  for (const auto& [name, body] : tables) {
    std::string sealed = sealCsv(body, inputs);
    outputs[name] = unsealCsv(sealed, name).seal.sha256;
    staged.add(name, std::move(sealed));
  }
  manifest["inputs_sha256"] = inputs;
  manifest["outputs"] = outputs;
  staged.add("manifest.json", sealJson(std::move(manifest)));
  staged.commit();
}

CsvTable readStudyTable(const std::string& folder, const std::string& name) {
  const std::string path = folder + "/" + name, mpath = folder + "/manifest.json";
  requireNoInterruptedCommit(folder);
  const auto mtext = readFileIfPresent(mpath);
  if (!mtext) throw InputError(mpath + ": missing: a study's tables are read with the manifest its run wrote beside them");
  const ordered_json m = unsealJson(*mtext, mpath);
  const std::string text = readFileText(path);
  const Unsealed u = unsealCsv(text, path);
  if (!m.contains("outputs") || !m.at("outputs").is_object() || !m.at("outputs").contains(name))
    throw InputError(path + ": " + mpath + " records no " + name + " (not a table of this study's run)");
  const auto& recorded = m.at("outputs").at(name);
  if (!recorded.is_string() || recorded.get<std::string>() != u.seal.sha256)
    throw InputError(path + ": not the " + name + " " + mpath + " records (its seal's sha256 is " + u.seal.sha256 +
                     ", the manifest's " + (recorded.is_string() ? recorded.get<std::string>() : recorded.dump()) +
                     ": a table of another run, spec/algorithms.md O11a)");
  return csvTableOf(std::string(u.body), path);
}

std::string studyInputs(const ordered_json& manifest) {
  ordered_json m = manifest;
  // "name" (O11a) says whose folder it is, the description in "study" already counts; "point_inputs"
  // (O11a) follow from the plan, seeds and files the manifest records.
  for (const char* key : {"tool", "version", "git_commit", "command", "threads", "outputs", "inputs_sha256", "name",
                          "point_inputs"})
    m.erase(key);
  InputsHash h;
  h.add("format", "twofacets study v1").add("manifest", m.dump());
  return h.hex();
}

ordered_json studyManifest(const StudyContext& ctx, const std::string& study, const std::string& planFile,
                           const std::string& planSha256, const claims::ClaimsFile& claims) {
  ordered_json m = manifestHead(ctx);
  m["name"] = ctx.study;  // O11a: whose folder this is
  m["study"] = study;
  m["plan"] = {{"file", planFile}, {"sha256", planSha256}};
  m["figures"] = {{"file", ctx.plan.file}, {"sha256", sha256File(ctx.plan.file)}};
  m["claims"] = {{"file", claims.path}, {"sha256", claims.sha256}};
  m["seeds"] = {{"first", ctx.seeds.first}, {"last", ctx.seeds.last}, {"count", ctx.seeds.count()}};
  m["root_seed"] = ctx.rootSeed;
  m["power_replicates"] = ctx.powerReplicates;
  // Every point met so far, by folder; writeStudyTables makes the folders relative to OUT.
  ordered_json points = ordered_json::object();
  for (const auto& [folder, sha] : *ctx.points) points[folder] = sha;
  m["point_inputs"] = points;
  return m;
}

void requireStudyFolder(const std::string& out, const std::string& study, bool replace) {
  const std::string path = out + "/manifest.json";
  const auto text = readFileIfPresent(path);
  if (replace || !text) return;
  std::string held;
  try {
    const auto m = unsealJson(*text, path);
    if (m.value("name", std::string()) == study) return;
    if (m.contains("name")) held = "the " + m.at("name").get<std::string>() + " study";
    else if (m.contains("study")) held = "a study (" + m.at("study").dump() + ")";
    else if (m.contains("scenario") && m.contains("agent"))
      held = "a run of " + m.at("scenario").get<std::string>() + "/" + m.at("agent").get<std::string>();
    else held = "another command's output";
  } catch (const nlohmann::json::exception&) {
    held = "a manifest.json that is not a study's";
  }
  throw InputError(path + ": the folder holds " + held + ", not a " + study +
                   " study; --replace writes over it, or use another --out (spec/algorithms.md O11a)");
}

VerdictCounts countVerdicts(const std::vector<ClaimRow>& rows) {
  VerdictCounts c;
  for (const auto& r : rows) {
    if (r.verdict == claims::verdictName(claims::Verdict::reproduced)) ++c.reproduced;
    else if (claims::threeWayClass(r.verdict) == "not_reproduced") ++c.notReproduced;
    else ++c.inconclusive;
  }
  return c;
}

void checkSets(const StudyContext& ctx, const std::vector<std::string>& sets, const PerName& agentSets) {
  for (const auto& p : resolvePairs(ctx, sets, {}, agentSets)) (void)buildScenario(p.config.scenario);
}

claims::EpochTable epochTableOf(const std::string& path, const std::string& scenario, const std::string& agent,
                                const std::vector<SeedResult>& results) {
  claims::EpochTable t;
  t.path = path;
  t.scenario = scenario;
  t.agent = agent;
  t.sha256 = "in memory (no epochs.csv was written)";
  t.epochs = results.empty() ? 0 : static_cast<int>(results.front().epochs.size());
  for (const auto& r : results) {
    if (static_cast<int>(r.epochs.size()) != t.epochs) throw InputError(path + ": seeds with different epoch counts");
    t.seeds.push_back(r.seed);
    for (const auto& e : r.epochs) {
      t.steps.push_back(e.steps);
      t.reachedGoal.push_back(e.reachedGoal ? 1 : 0);
      t.estimationError.push_back(e.estimationError);
    }
  }
  return t;
}

PointOutcome ensurePoint(const StudyContext& ctx, const PointSpec& point, const PointProgressFn& progress) {
  const auto pairs = resolvePairs(ctx, point.sets, point.scenarioSets, point.agentSets);
  std::vector<PlanPair> planPairs;
  for (const auto& p : pairs) planPairs.push_back(p.pair);
  requirePairsOfClaims(point.claims, planPairs, ctx.plan.file);
  const ordered_json inputs = inputsJson(ctx, point, pairs);
  (*ctx.points)[point.folder] = pointInputsSha256(inputs);
  const std::string csvPath = point.folder + "/claims.csv";
  // O11: numbered whether or not it is complete, so that every shard numbers alike.
  StudyShard* shard = ctx.shard.get();
  const bool mine = !shard || shard->shard.takes(shard->next++);
  if (shard) shard->inputsOf[point.folder] = inputs.dump();
  if (reusable(point.folder, inputs)) {
    if (shard) ++shard->found;
    return {readClaimRows(csvPath), false};
  }
  refuseOtherPoint(ctx, point.folder, inputs);
  std::optional<FolderLock> pointLock;
  if (shard && mine) {
    if (!shard->shardLock)
      throw InputError(point.folder + ": this study takes its folder lock without its context (lockStudyFolder(out)); "
                       "it cannot run as a shard");
    createFolder(point.folder);
    // Another process computing it (a shard of another count): leave it, and trust it once complete.
    pointLock = FolderLock::tryTake(point.folder, "point", FolderLock::Mode::exclusive);
    if (pointLock && reusable(point.folder, inputs)) {
      ++shard->found;
      return {readClaimRows(csvPath), false};
    }
  }
  // Copied or computed, a point's claims.json differs (it names its folder). The unsharded run
  // copies it from an earlier point of the same inputs, which it has finished; a shard waits for
  // that point (every point the study asked for before, this process has seen, and their inputs).
  const auto mayBeCopiedFrom = [&](const std::string& f) {
    if (f == point.folder) return false;
    const auto seen = shard->inputsOf.find(f);
    return (seen == shard->inputsOf.end() || seen->second == inputs.dump()) && !reusable(f, ordered_json());
  };
  if (shard && pointLock && std::any_of(point.reuseFrom.begin(), point.reuseFrom.end(), mayBeCopiedFrom)) pointLock.reset();
  if (shard && !pointLock) {
    ++shard->left;
    return {placeholderRows(point.claims), false, true};
  }
  createFolder(point.folder);
  std::error_code ec;
  fs::remove(point.folder + "/manifest.json", ec);  // the outputs below are not this manifest's
  for (const auto& other : point.reuseFrom)
    if (other != point.folder && reusable(other, inputs)) {
      copyPoint(other, point.folder, point.name);
      if (shard) ++shard->computed;
      return {readClaimRows(csvPath), false};
    }

  claims::TableCache cache(point.folder);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    const Scenario scenario = buildScenario(p.config.scenario);
    const ProgressFn seedProgress = [&](std::uint64_t done, std::uint64_t total) {
      if (progress) progress(i, pairs.size(), done, total);
    };
    const auto results =
        point.runPair ? point.runPair(p.pair, p.config, scenario, ctx.seeds, ctx.threads, seedProgress)
                      : runSeeds(scenario, p.config.agent, p.config.rootSeed, ctx.seeds, ctx.threads, seedProgress);
    auto table = epochTableOf(claims::epochsPath(point.folder, p.pair.scenario, p.pair.agent), p.pair.scenario,
                              p.pair.agent, results);
    // The hash the epochs.csv of these rows would have, so that the claims table's seal names
    // the same inputs as `twofacets claims` on a run of the same seeds (O5).
    table.sha256 = sha256Hex(sealCsv(epochsCsv(scenario, p.config.agent, results), runParamsSha256(p.config)));
    cache.put(std::move(table));
  }
  claims::EvaluateOptions options;
  options.rootSeed = ctx.rootSeed;
  options.powerReplicates = ctx.powerReplicates;
  options.threads = ctx.threads;
  // The studies report verdict counts and the power at the stated alternative, not the MDE:
  // skipping its search keeps a point's claims at one test per power replicate (issue 13).
  options.mde = false;
  const auto ev = claims::evaluateClaims(point.claims, cache, options);
  writeFileAtomic(claims::sidecarPath(csvPath), claims::claimsJson(ev));
  writeFileAtomic(csvPath, claims::claimsCsv(ev));
  ordered_json outputs = {{"claims.csv", sha256File(csvPath)}, {"claims.json", sha256File(claims::sidecarPath(csvPath))}};
  if (point.extraOutputs)
    for (const auto& [name, content] : point.extraOutputs()) {
      writeFileAtomic(point.folder + "/" + name, content);
      outputs[name] = sha256Hex(content);
    }

  ordered_json m = pointManifestHead(ctx);
  m["point"] = point.name;
  m["note"] = "per-seed results were kept in memory only (no epochs.csv); inputs are compared on resume";
  m["inputs"] = inputs;
  m["outputs"] = outputs;
  writeFileAtomic(point.folder + "/manifest.json", sealJson(std::move(m)));
  if (shard) ++shard->computed;
  return {readClaimRows(csvPath), true};
}

std::vector<ClaimRow> readClaimRows(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path + ": cannot read the claims table");
  const CsvTable t = readCsvTable(path);
  t.expectHeader(claims::kClaimsHeader, "a claims table");
  std::vector<ClaimRow> rows;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    rows.push_back({t.text(r, "claim"), t.text(r, "verdict"), t.text(r, "effect"), t.text(r, "ci_low"),
                    t.text(r, "ci_high"), t.text(r, "p_adjusted"), t.text(r, "power")});
  return rows;
}


PointOutcome runPoint(const StudyContext& ctx, const PointSpec& point, std::size_t index, std::size_t total,
                      const StudyReporter& reporter) {
  const auto start = std::chrono::steady_clock::now();
  const PointProgressFn progress = [&](std::size_t pair, std::size_t pairs, std::uint64_t done, std::uint64_t seeds) {
    if (reporter.progress) reporter.progress(point.name, index, total, pair, pairs, done, seeds);
  };
  PointOutcome out = ensurePoint(ctx, point, progress);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (reporter.line) {
    const auto c = countVerdicts(out.rows);
    char text[512];
    std::snprintf(text, sizeof text, "[%zu/%zu] %s: %d reproduced, %d not reproduced, %d inconclusive (", index + 1,
                  total, point.name.c_str(), c.reproduced, c.notReproduced, c.inconclusive);
    std::string line = text;
    if (out.deferred) {
      std::snprintf(text, sizeof text, "[%zu/%zu] %s: left to another shard", index + 1, total, point.name.c_str());
      line = text;
    } else if (out.computed) {
      std::snprintf(text, sizeof text, "computed in %.1f s)", seconds);
      line += text;
    } else {
      line += "found in " + point.folder + ")";
    }
    reporter.line(line);
  }
  return out;
}

}  // namespace twofacets::study
