#pragma once
// O6 (spec/algorithms.md): an epochs.csv as every command that reads results takes it: its own
// seal intact, and the manifest.json beside it sealed, of the same scenario and agent, and
// recording exactly this file (its seal, its seeds, its epochs). A file that fails any of these
// is refused with a one-line InputError naming it and what is wrong; nothing reads it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/seal.hpp"
#include "run/sweep.hpp"

namespace twofacets {

struct CheckedEpochs {
  std::string text;            // the whole file, seal line included
  std::size_t bodySize = 0;    // the header and the rows: text.substr(0, bodySize)
  SeedRange seeds;             // as the manifest records them: every seed in [first, last]
  int epochs = 0;              // every seed has the epochs 1..epochs
  std::string paramsSha256;    // the run's parameters (run/identity.hpp)
  std::string_view body() const { return std::string_view(text).substr(0, bodySize); }
};

// How a results file and the manifest beside it are named in messages (O6 epochs.csv, O9 steps.csv).
struct ResultsKind {
  const char* file;          // "epochs.csv": the file, and its key under the manifest's "outputs"
  const char* countKey;      // "epochs": the per-seed count the record holds
  const char* writers;       // "`run` or `merge`": what writes such a manifest
  const char* manifestKind;  // "a run's or merge's"
  const char* noRecordHint;  // why a manifest may record no such file
};
inline constexpr ResultsKind kEpochsKind{"epochs.csv", "epochs", "`run` or `merge`", "a run's or merge's",
                                         "a sweep folder that was not merged since its last sweep?"};
inline constexpr ResultsKind kStepsKind{"steps.csv", "steps", "`run`", "a run's", "not a run under a time-step budget?"};

// O6a (spec/algorithms.md): the identity a reader expects of the results it reads, computed from
// its own spec: every (scenario, agent) resolved from `specDir` under `sets` (the reader's
// --set, none by default), so its root seed and every resolved parameter (run/identity.hpp).
// An empty specDir states no identity (integrity only: the unit tests' fixtures, and readers of
// a single folder that report what it holds rather than evaluate it).
struct ExpectedRuns {
  std::string specDir;
  std::vector<std::string> sets;
  bool empty() const { return specDir.empty(); }
};

// What the manifest beside a results file records of it, once checked: the manifest sealed, of
// `scenario`/`agent`, recording exactly `seal` and made with its parameters, its seeds and count
// in range, and (unless `expected` is empty) made with the parameters `expected` resolves, O6a.
// Otherwise a one-line InputError naming the manifest (or the results file, for O6a).
struct RecordedResults {
  SeedRange seeds;
  std::int64_t count = 0;    // epochs or time steps a seed
  std::string paramsSha256;  // the run's parameters (run/identity.hpp)
};
RecordedResults checkRecordedResults(const std::string& path, const Seal& seal, const ResultsKind& kind,
                                     const std::string& scenario, const std::string& agent,
                                     const ExpectedRuns& expected = {});

CheckedEpochs readCheckedEpochs(const std::string& epochsPath, const std::string& scenario, const std::string& agent,
                                const ExpectedRuns& expected = {});

// The manifest.json of the folder holding `epochsPath`.
std::string manifestPathOf(const std::string& epochsPath);

}  // namespace twofacets
