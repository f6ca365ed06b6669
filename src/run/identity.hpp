#pragma once
// O5 (spec/algorithms.md): what makes two runs' rows the same rows. Every sweep chunk and every
// epochs.csv is sealed with it (core/seal.hpp), and every run's and sweep's manifest records it,
// so rows made with other parameters are never merged with, or read as, these.
#include <string>

#include "config/spec.hpp"

namespace twofacets {

// SHA-256 (hex) of: the scenario and agent names, the root seed, every resolved agent and
// scenario parameter (key=value, as the manifest's values are formatted), the maze parameters
// as the maze's stem and the SHA-256 of its file. Not in it, because the rows do not depend on
// them: the thread count, the seed range (each row names its seed), the command line, the code
// version (recorded in the manifest, not compared; docs/sweep.md) and where the spec
// folder or the maze files are.
std::string runParamsSha256(const RunConfig& config);

}  // namespace twofacets
