#pragma once
// O1-O2 (spec/algorithms.md): what a run writes. Files are written to a temporary name in the
// same folder and renamed, so a failed run never leaves a half-written file.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "config/spec.hpp"
#include "io/files.hpp"
#include "run/sweep.hpp"

namespace twofacets {

inline constexpr const char* kEpochsHeader =
    "scenario,agent,seed,epoch,maze,steps,reached_goal,estimation_error,detections,temperature,"
    "learning_rate";

// A run of `seeds` x `epochs` rows must give an epochs.csv the suite can read back
// (kResultsFileLimit of core/files.hpp, 16 GiB): a row is at least 22 bytes (eleven one-character
// fields, ten commas, the line's end), so more than 780,903,144 rows could not possibly fit and
// are refused before any is computed: "FLAG A-B: N seeds x M epochs ...". Below that, memory that
// runs out ends the command with main.cpp's one line "out of memory: ..." (exit 1).
void requireResultsFit(const SeedRange& seeds, int epochs, const std::string& flag);
// The check itself, for any results file of `rowsPerSeed` rows a seed and rows of at least
// `minRowBytes`: "FLAG A-B: N seeds x M <unit> is more than the R rows <file> of at most ... bytes can hold".
void requireRowsFit(const SeedRange& seeds, std::uint64_t rowsPerSeed, std::uint64_t minRowBytes, const char* unit,
                    const char* file, const std::string& flag);

// epochs.csv's header and rows; the file as written is this sealed with the run's parameters
// (sealCsv(body, runParamsSha256(config)), core/seal.hpp).
std::string epochsCsv(const Scenario& scenario, const AgentParams& agent,
                      const std::vector<SeedResult>& results);
// The same for an external agent (P6): the columns it declared follow learning_rate, `extras[i]`
// holding seed i's values epoch by epoch; what it did not report is an empty field (NaN, or
// detections below 0).
std::string epochsCsv(const Scenario& scenario, const AgentParams& agent, const std::vector<SeedResult>& results,
                      const std::vector<std::string>& extraColumns, const std::vector<std::vector<double>>& extras);
// One seed's lines of epochs.csv (no header): epochsCsv is the header and these in seed order.
// `extras`: the seed's extra columns, epochs x columns row-major (P6), or none.
std::string epochsCsvLines(const Scenario& scenario, const AgentParams& agent, const SeedResult& result,
                           std::span<const double> extras = {});
// runSeeds and epochsCsv in one, each seed's lines formatted by the thread that ran it: the
// same bytes as epochsCsv(runSeeds(...)), with no serial formatting pass after the seeds.
std::string runEpochsCsv(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed,
                         SeedRange seeds, int threads, const ProgressFn& progress = {});

// The manifest of `run`: every resolved parameter, seeds, spec file hashes, commit, compiler,
// version, params_sha256 (run/identity.hpp) and, under "outputs", the seal of epochs.csv with its
// seeds and epoch count (O6); sealed itself (O7). `sealedEpochs` is the epochs.csv it describes.
std::string manifestJson(const RunConfig& config, SeedRange seeds, int threads,
                         const std::vector<std::string>& argv, std::string_view sealedEpochs);


}  // namespace twofacets
