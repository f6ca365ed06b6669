#pragma once
// Merging a sweep's chunk files into one epochs.csv per (scenario, agent). The merge trusts
// nothing: it reads every file in the pair's chunks/ folder (not just the ones the partition
// names), so a missing, duplicated, stray or short seed is found and reported rather than
// silently dropped or counted twice.
#include <cstdint>
#include <string>

#include "run/plan.hpp"
#include "run/sweep.hpp"

namespace twofacets {

// The pair's folder inside a sweep's output folder: out/<scenario>/<agent>.
std::string pairDir(const std::string& out, const PlanPair& pair);

// What merge needs from the pair's manifest.json: the epoch count the sweep ran with (so that
// a sweep run with --set epoch.count=N merges without repeating the flag) and its seeds (to
// hint at --seeds when they differ from the merge's). The manifest's seal is checked. Throws
// InputError.
struct PairManifest {
  int epochs = 0;
  SeedRange seeds;
  std::string paramsSha256;  // every chunk must be sealed with it
  std::string document;      // the manifest without its seal and outputs (compact JSON)
};
PairManifest readPairManifest(const std::string& pairFolder, const PlanPair& pair);
// The same for the pair of the sweep folder `out`, checked against out/sweep.json when there is
// one: made with the parameters the sweep recorded for the pair (not a pair folder of another
// sweep). What merge and `verify` check (O6a).
PairManifest readSweptPair(const std::string& out, const PlanPair& pair);

// The text of the pair's epochs.csv: one header, then every seed of `seeds` in order, each
// with epochs 1..epochs, sealed with `paramsSha256`. It is byte-identical to what `twofacets
// run` writes for the same seeds because each chunk is epochsCsv of its own seeds. Throws
// InputError naming the pair and the chunk whose seal is broken or made with other parameters,
// or the first seed that is missing, duplicated, outside `seeds` or short.
std::string mergeChunks(const std::string& pairFolder, const PlanPair& pair, SeedRange seeds, int epochs,
                        const std::string& paramsSha256);

struct MergeSummary {
  std::size_t pairs = 0;
  std::uint64_t rows = 0;
};
// Writes out/<scenario>/<agent>/epochs.csv and its manifest.json (now recording it) for every
// pair of the plan, all of them or, at the first pair that does not merge, none
// (core/staged_files.hpp). Refused while a sweep is writing into `out`.
MergeSummary mergePlan(const Plan& plan, const std::string& out, SeedRange seeds);

}  // namespace twofacets
