#pragma once
#include <cstdint>
#include <string>

namespace twofacets::claims {

// run.root_seed from SPECDIR/run.toml (spec/algorithms.md R1), the root of every stream the
// statistics use. Throws InputError.
std::uint64_t readRootSeed(const std::string& specDir);

}  // namespace twofacets::claims
