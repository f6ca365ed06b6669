#pragma once
// A sweep: every (scenario, agent) of a plan over a seed range, written as chunk files that
// are each complete or absent (temporary file, then rename). A chunk file that exists and
// holds what it should is not recomputed, so a sweep killed at any moment and restarted
// loses and duplicates no seed, and, because each seed has its own stream, it ends with the
// same bytes as a sweep that was never interrupted, whatever the threads or shards.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "config/spec.hpp"
#include "run/chunks.hpp"
#include "run/plan.hpp"
#include "run/sweep.hpp"

namespace twofacets {

struct SweepOptions {
  std::string out;
  std::string specDir;
  SeedRange seeds;
  Shard shard;
  int threads = 1;
  std::vector<std::string> sets;  // --set, the same for every pair
  std::vector<std::string> argv;  // for the manifests
  std::uint64_t stopAfterChunks = 0;  // 0: never; else stop once this many chunks were computed
};

struct SweepProgress {
  std::uint64_t chunksDone = 0, chunksTotal = 0;  // this shard's chunks, found or computed
  std::uint64_t seedsDone = 0, seedsTotal = 0;
  std::uint64_t seedsComputed = 0;  // by this process, for the rate
  double seconds = 0;               // since the first computed seed began
};
using SweepProgressFn = std::function<void(const SweepProgress&)>;
// Called for a chunk file that exists but fails its checks, before it is recomputed.
using SweepNoticeFn = std::function<void(const std::string&)>;

struct SweepSummary {
  std::size_t pairs = 0;           // pairs with at least one chunk in this shard
  std::uint64_t chunks = 0;        // this shard's chunks
  std::uint64_t computed = 0;      // chunks computed now
  std::uint64_t found = 0;         // chunks already there and valid
  std::uint64_t seedsComputed = 0;
  bool stopped = false;            // stopAfterChunks was reached before the end
  double seconds = 0;
};

// The lock every shard of a sweep holds shared and merge takes alone (core/folder_lock.hpp):
// OUT/.twofacets-sweep.lock.
inline constexpr const char* kSweepLock = "sweep";

// Refused before anything runs: a folder that another sweep with other settings claimed
// (OUT/sweep.json, each pair's manifest.json), the same shard running into it already, or a
// merge writing into it.
SweepSummary runSweep(const Plan& plan, const SweepOptions& options, const SweepProgressFn& progress = {},
                      const SweepNoticeFn& notice = {});

// The pair's manifest: manifestJson's, with the plan (file, SHA-256, chunk_seeds) and shard.
std::string sweepManifestJson(const Plan& plan, const SweepOptions& options, const RunConfig& config);

// "" if chunks written under the manifest `existing` can be reused under `fresh`: the same
// root seed, parameters, spec file contents and chunk size; else what differs.
std::string manifestConflict(const std::string& existing, const std::string& fresh);

}  // namespace twofacets
