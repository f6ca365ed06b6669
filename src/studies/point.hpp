#pragma once
// One point of a study (a reading of the ambiguity register, or a generated maze triple): every
// (scenario, agent) of a figures plan run over the seeds in memory with a list of --set
// overrides, the whole claims family evaluated on those per-seed results by the code
// `twofacets claims` uses, and the verdicts written as FOLDER/claims.csv (+ claims.json) with a
// FOLDER/manifest.json. No epochs.csv is written: a point's results live only in memory.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "claims/claim.hpp"
#include "claims/epochs_table.hpp"
#include "config/spec.hpp"
#include "run/plan.hpp"
#include "run/sweep.hpp"
#include "studies/shard.hpp"

namespace twofacets::study {

// What every point of one study shares.
struct StudyContext {
  Plan plan;
  std::string specDir;
  SeedRange seeds;
  int threads = 1;
  std::uint64_t rootSeed = 0;       // spec/run.toml, for the claims' bootstrap and power streams
  std::size_t powerReplicates = 2000;
  std::vector<std::string> argv;    // recorded in manifests, not compared (without --shard, O11)
  std::string study;                // the study's name (its command), recorded in its manifest (O11a)
  bool replace = false;             // --replace: a complete point of other inputs is computed again (O11a)
  // O11a: the SHA-256 of the inputs of every point the study met, by folder (copies of the
  // context share it); the study's manifest records them under "point_inputs", and `verify` compares
  // each point's manifest with its record.
  std::shared_ptr<std::map<std::string, std::string>> points = std::make_shared<std::map<std::string, std::string>>();
  std::shared_ptr<StudyShard> shard;  // null: the whole study (and its tables) in this process
};

// One point: where it is written, its overrides, the claims (possibly with substituted
// constants) and anything else its result depends on, as (key, value) text recorded in the
// manifest's "inputs" and compared on resume. The study file itself is not an input (a
// comment edited in it recomputes nothing): what a point takes from it is in sets and extra.
struct PointSpec {
  std::string folder;
  std::string name;
  std::vector<std::string> sets;
  claims::ClaimsFile claims;
  std::vector<std::pair<std::string, std::string>> extraInputs;
  // Folders of points that may hold the same inputs (the sensitivity search's combinations):
  // if one does, its outputs are copied instead of computed again.
  std::vector<std::string> reuseFrom;
  // Extra overrides for the pairs of one scenario only (the robustness study's mazes), applied
  // after `sets`.
  std::vector<std::pair<std::string, std::vector<std::string>>> scenarioSets;
  // Extra overrides for the pairs of one agent only (the mechanism study's temperature floor),
  // applied after `sets` and `scenarioSets`; recorded in the inputs when not empty.
  std::vector<std::pair<std::string, std::vector<std::string>>> agentSets = {};
  // How a pair's seeds are run (empty: runSeeds). The mechanism study runs them probed and
  // keeps what its own tables need; the results must be runSeeds' (its extraInputs say how).
  std::function<std::vector<SeedResult>(const PlanPair&, const RunConfig&, const Scenario&, SeedRange, int threads,
                                        const ProgressFn&)>
      runPair = {};
  // Extra files of the point (name, content), asked for once every pair has run, written
  // before the manifest and recorded in its outputs like claims.csv. The caller seals them.
  std::function<std::vector<std::pair<std::string, std::string>>()> extraOutputs = {};
};

// The fields of one claims.csv row the studies report, as written (the exact text).
struct ClaimRow {
  std::string claim, verdict, effect, ciLow, ciHigh, pAdjusted, power;
};
struct VerdictCounts {
  int reproduced = 0, notReproduced = 0, inconclusive = 0;
};
VerdictCounts countVerdicts(const std::vector<ClaimRow>& rows);

// Called with (pair index, pairs, seeds done, seeds of this pair) while a point runs.
using PointProgressFn = std::function<void(std::size_t, std::size_t, std::uint64_t, std::uint64_t)>;

struct PointOutcome {
  std::vector<ClaimRow> rows;
  bool computed = false;  // false: the folder already held it under the same inputs
  // A shard's point left to another shard (O11): rows are placeholders (every claim
  // inconclusive, numbers nan), the folder holds nothing, and the study may only count them
  // until its next awaitEarlierPoints or its tables' manifest, where the shard stops.
  bool deferred = false;
};

// A study calls this before the first point whose inputs depend on earlier points' results (the
// sensitivity search, the mechanism's confirmation). Without --shard it does nothing; in a shard
// that left points to other shards it ends the shard's part (throws ShardFinished), since what
// follows would be chosen from placeholders.
void awaitEarlierPoints(const StudyContext& ctx);

// Resolves every pair of the plan under `sets` (unknown keys, bad values and bad maze files
// throw InputError at once, before anything runs).
void checkSets(const StudyContext& ctx, const std::vector<std::string>& sets,
               const std::vector<std::pair<std::string, std::vector<std::string>>>& agentSets = {});

// Where the studies report: one line per finished point, and progress within a point.
struct StudyReporter {
  std::function<void(const std::string&)> line;
  std::function<void(const std::string& point, std::size_t index, std::size_t total, std::size_t pair,
                     std::size_t pairs, std::uint64_t done, std::uint64_t seeds)>
      progress;
};
// Runs ensurePoint and reports "NAME: R reproduced, N not reproduced, I inconclusive (how)".
PointOutcome runPoint(const StudyContext& ctx, const PointSpec& point, std::size_t index, std::size_t total,
                      const StudyReporter& reporter);

// Reuses FOLDER's outputs if its manifest records the same inputs, else computes and writes
// them (each file atomically, the manifest last, so a half-finished point is recomputed).
PointOutcome ensurePoint(const StudyContext& ctx, const PointSpec& point, const PointProgressFn& progress = {});

// The in-memory table of one (scenario, agent): what readEpochTable would read back from the
// epochs.csv of these results (the CSV's numbers round-trip exactly).
claims::EpochTable epochTableOf(const std::string& path, const std::string& scenario, const std::string& agent,
                                const std::vector<SeedResult>& results);

// Reads FOLDER/claims.csv (RFC 4180). Throws InputError naming the file.
std::vector<ClaimRow> readClaimRows(const std::string& path);

}  // namespace twofacets::study
