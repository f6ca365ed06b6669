#pragma once
// P4 (spec/algorithms.md): many seeds of one (scenario, agent), spread over threads. Each seed
// has its own stream and its own slot in the result, so the output never depends on the
// thread count or on the order in which threads finish.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/seed_range.hpp"
#include "run/runner.hpp"

namespace twofacets {

struct SeedResult {
  std::uint64_t seed;
  std::vector<EpochRecord> epochs;
};

using ProgressFn = std::function<void(std::uint64_t done, std::uint64_t total)>;

std::vector<SeedResult> runSeeds(const Scenario& scenario, const AgentParams& agent,
                                 std::uint64_t rootSeed, SeedRange seeds, int threads,
                                 const ProgressFn& progress = {});

// The same seeds, each turned into text by `format` in the worker thread that ran it (so that
// work which grows with the seeds, such as writing their output lines, is spread over the
// threads too); the texts are returned in seed order. `format` is called from several threads
// at once and must not touch shared mutable state.
using SeedFormatFn = std::function<std::string(const SeedResult&)>;
std::vector<std::string> runSeedsFormatted(const Scenario& scenario, const AgentParams& agent,
                                           std::uint64_t rootSeed, SeedRange seeds, int threads,
                                           const SeedFormatFn& format, const ProgressFn& progress = {});

}  // namespace twofacets
