#include "run/sweep.hpp"

#include <charconv>
#include <mutex>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace twofacets {

namespace {

// Runs `seedJob(i)` for i in [0, n) on `threads` threads, each index once (core/parallel.hpp:
// an exception in any thread reaches the caller); the only shared write besides the pool's is
// the progress count under its lock.
template <class SeedJob>
void forEachSeed(std::uint64_t n, int threads, const ProgressFn& progress, const SeedJob& seedJob) {
  std::uint64_t done = 0;
  std::mutex progressLock;
  forEachIndex(static_cast<std::size_t>(n), threads, [&](std::size_t i) {
    seedJob(i);
    if (progress) {
      std::lock_guard lock(progressLock);  // counted under the lock: reports arrive in order
      progress(++done, n);
    }
  });
}

SeedResult runOne(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed, std::uint64_t seed) {
  return {seed, runSeed(scenario, agent, makeStream(rootSeed, scenario.params.name, agent.name, seed))};
}

}  // namespace

std::vector<SeedResult> runSeeds(const Scenario& scenario, const AgentParams& agent,
                                 std::uint64_t rootSeed, SeedRange seeds, int threads,
                                 const ProgressFn& progress) {
  std::vector<SeedResult> out(seeds.count());
  forEachSeed(seeds.count(), threads, progress,
              [&](std::uint64_t i) { out[i] = runOne(scenario, agent, rootSeed, seeds.first + i); });
  return out;
}

std::vector<std::string> runSeedsFormatted(const Scenario& scenario, const AgentParams& agent,
                                           std::uint64_t rootSeed, SeedRange seeds, int threads,
                                           const SeedFormatFn& format, const ProgressFn& progress) {
  std::vector<std::string> out(seeds.count());
  forEachSeed(seeds.count(), threads, progress,
              [&](std::uint64_t i) { out[i] = format(runOne(scenario, agent, rootSeed, seeds.first + i)); });
  return out;
}

}  // namespace twofacets
