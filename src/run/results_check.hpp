#pragma once
// O6 (spec/algorithms.md): an epochs.csv as every command that reads results takes it: its own
// seal intact, and the manifest.json beside it sealed, of the same scenario and agent, and
// recording exactly this file (its seal, its seeds, its epochs). A file that fails any of these
// is refused with a one-line InputError naming it and what is wrong; nothing reads it.
#include <cstddef>
#include <string>
#include <string_view>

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

CheckedEpochs readCheckedEpochs(const std::string& epochsPath, const std::string& scenario, const std::string& agent);

// The manifest.json of the folder holding `epochsPath`.
std::string manifestPathOf(const std::string& epochsPath);

}  // namespace twofacets
