#pragma once
// A range of seeds, the unit every run, study and claim counts in (R1: one stream per seed).
#include <cstdint>
#include <string>

namespace twofacets {

struct SeedRange {
  std::uint64_t first = 0;
  std::uint64_t last = 0;  // inclusive
  std::uint64_t count() const { return last - first + 1; }
};
// "A-B" or "A" (A <= B, both >= 0, at most kMaxSeeds seeds). Throws InputError naming `flag`.
inline constexpr std::uint64_t kMaxSeeds = 10'000'000;
SeedRange parseSeedRange(const std::string& text, const std::string& flag);

}  // namespace twofacets
