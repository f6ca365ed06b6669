#pragma once
// One results file, DIR/<scenario>/<agent>/epochs.csv (written by `twofacets run`, columns in
// run/output.hpp kEpochsHeader), held as dense per-seed, per-epoch arrays.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "run/results_check.hpp"

namespace twofacets::claims {

struct EpochTable {
  std::string path, scenario, agent;
  std::string sha256;                // of the file's bytes as read
  std::vector<std::uint64_t> seeds;  // ascending, distinct
  int epochs = 0;                    // every seed has exactly the epochs 1..epochs
  // Seed-major: index seedIndex * epochs + (epoch - 1).
  std::vector<std::int32_t> steps;
  std::vector<std::uint8_t> reachedGoal;
  std::vector<double> estimationError;

  std::size_t index(std::size_t seedIndex, int epoch) const {
    return seedIndex * static_cast<std::size_t>(epochs) + static_cast<std::size_t>(epoch - 1);
  }
  // steps, estimation_error, or capped (1 if reached_goal == 0 else 0).
  double value(Metric metric, std::size_t seedIndex, int epoch) const;
};

std::string epochsPath(const std::string& resultsDir, const std::string& scenario, const std::string& agent);

// Reads and checks the file: its seal and the manifest.json beside it (run/results_check.hpp,
// O6), header columns present, every row well formed, scenario and agent
// columns equal to the expected names, no duplicate (seed, epoch), every seed with the same
// complete run of epochs 1..E, and exactly the seeds and epochs the manifest records; unless
// `expected` is empty, made with the run it resolves (O6a). Throws a one-line InputError ("path:line: ...").
EpochTable readEpochTable(const std::string& path, const std::string& scenario, const std::string& agent,
                          const ExpectedRuns& expected = {});

// "0-999" or "0-4,7,9-12": a sorted seed list in ranges, for reports.
std::string seedRanges(const std::vector<std::uint64_t>& seeds);

}  // namespace twofacets::claims
