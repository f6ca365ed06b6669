#pragma once
// The flags several commands share, each added by one function with one help text, and the
// checks that turn their values into settings. A bad value throws InputError naming the flag
// (main.cpp prints it as one line and exits with status 2). The study commands' whole set is in
// study_flags.hpp, built from these.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

#include "claims/claim.hpp"

namespace twofacets::cli {

inline constexpr const char* kSpecHelp = "Spec folder (default: $TWOFACETS_SPEC_DIR or the source tree's spec/)";
inline constexpr const char* kRootSeedSpecHelp =
    "Spec folder for run.toml's root seed (default: $TWOFACETS_SPEC_DIR or the source tree's spec/)";
inline constexpr const char* kClaimsHelp = "Claims file (default: spec/claims.toml)";
inline constexpr const char* kThreadsHelp = "Worker threads (0: all cores); the results do not depend on it";

// --spec; specDir is its folder, or the default one (config/spec.hpp defaultSpecDir) if empty.
void addSpecFlag(CLI::App* cmd, std::string& spec, const char* help = kSpecHelp);
std::string specDir(const std::string& specFlag);

// --claims; claimsPath is the file, or SPEC/claims.toml if empty.
void addClaimsFlag(CLI::App* cmd, std::string& claims, const char* help = kClaimsHelp);
std::string claimsPath(const std::string& claimsFlag, const std::string& specDir);

// --results, required: a folder holding <scenario>/<agent>/epochs.csv.
void addResultsFlag(CLI::App* cmd, std::string& results);

// --threads with its default shown. threadsOver(what) is the help of a command whose threads
// share `what` ("claims", "epochs"). resolveThreads: "FLAG N: must be >= 0"; 0 means all cores.
void addThreadsFlag(CLI::App* cmd, int& threads, const std::string& help = kThreadsHelp);
std::string threadsOver(const std::string& what);
int resolveThreads(int threads, const std::string& flag);

// --power-replicates with its default shown.
void addPowerReplicatesFlag(CLI::App* cmd, std::size_t& replicates);

// A count that must be positive: "FLAG: must be >= 1".
void requireAtLeastOne(std::size_t value, const std::string& flag);

// Creates the folder of an output file if missing: "FLAG FILE: cannot create the folder P".
void createParentFolder(const std::string& file, const std::string& flag);

// The commands that read a results folder and write one output (claims, aa, curves).
struct ResultsFlags {
  std::string results, claims, out, spec;
  int threads = 0;
};
// --results, --claims (withClaims), --out (required, outHelp), --spec (for the root seed), in
// this order, the order their help lists them in.
void addResultsFlags(CLI::App* cmd, ResultsFlags& f, const char* outHelp, bool withClaims);

struct ResultsInputs {
  int threads = 1;
  std::string spec;
  claims::ClaimsFile claims;  // withClaims only
  std::uint64_t rootSeed = 0;
};
// Checks in this order (the first bad one is the error): --threads, the command's own count
// (`count` of flag `countFlag`, >= 1), then reads the claims file (withClaims) and run.toml's
// root seed from the spec folder.
ResultsInputs resolveResultsFlags(const ResultsFlags& f, std::size_t count, const std::string& countFlag,
                                  bool withClaims);

}  // namespace twofacets::cli
