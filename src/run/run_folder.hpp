#pragma once
// O8 (spec/algorithms.md): what `run --out DIR` leaves in DIR: epochs.csv (or steps.csv, O9) and
// manifest.json, both new or both as they were (core/staged_files.hpp), never one of each.
#include <string>

namespace twofacets {

// Refuses (InputError naming `flag` and the folder) a folder that already holds a run's results
// unless `replace`; checked once before the run (so that nothing is computed in vain) and again
// under the folder's commit lock (two runs into one new folder at once: the second is refused).
void checkRunFolder(const std::string& dir, bool replace, const std::string& flag);
// Before the run: finishes a commit that a kill interrupted in `dir` (O8), then checkRunFolder,
// so that a run killed after its commit point is completed by the next run into its folder.
void prepareRunFolder(const std::string& dir, bool replace, const std::string& flag);
// `dataName` is epochs.csv, or steps.csv under the time-step budget (O9); the other one, left by
// a run this one replaces, is removed in the same commit.
void writeRunFolder(const std::string& dir, bool replace, const std::string& flag, const std::string& dataName,
                    std::string sealedData, std::string manifest);

}  // namespace twofacets
