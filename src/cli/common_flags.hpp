#pragma once
// The flags several commands share, each added by one function with one help text, and the
// checks that turn their values into settings. A bad value throws InputError naming the flag
// (main.cpp prints it as one line and exits with status 2). The study commands' whole set is in
// study_flags.hpp, built from these.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>
#include <type_traits>

#include "claims/claim.hpp"
#include "run/results_check.hpp"
#include "run/sweep.hpp"

namespace twofacets::cli {

inline constexpr const char* kSpecHelp = "Spec folder (default: $TWOFACETS_SPEC_DIR or the source tree's spec/)";
inline constexpr const char* kRootSeedSpecHelp =
    "Spec folder for run.toml's root seed (default: $TWOFACETS_SPEC_DIR or the source tree's spec/)";
inline constexpr const char* kClaimsHelp = "Claims file (default: spec/claims.toml)";
// More threads than this are refused as bad input (exit 2): more than the hardware threads of
// the largest two-socket servers (2 x 192 cores x 2 = 768), and with 8 MiB stacks 8 GiB of
// address space, which any 64-bit machine can map. Threads within it that still cannot be
// created are a ResourceError (exit 1). kThreadsHelp and threadsOver say the same number.
inline constexpr int kMaxThreads = 1024;
inline constexpr const char* kThreadsHelp =
    "Worker threads, 0 to 1024 (0: all cores); the results do not depend on it";

// --spec; specDir is its folder, or the default one (config/spec.hpp defaultSpecDir) if empty.
void addSpecFlag(CLI::App* cmd, std::string& spec, const char* help = kSpecHelp);
std::string specDir(const std::string& specFlag);

// --claims; claimsPath is the file, or SPEC/claims.toml if empty.
void addClaimsFlag(CLI::App* cmd, std::string& claims, const char* help = kClaimsHelp);
std::string claimsPath(const std::string& claimsFlag, const std::string& specDir);

// --results, required: a folder holding <scenario>/<agent>/epochs.csv.
void addResultsFlag(CLI::App* cmd, std::string& results);

// --threads with its default shown. threadsOver(what) is the help of a command whose threads
// share `what` ("claims", "epochs"). resolveThreads: "FLAG N: must be from 0 to 1024"; 0 means
// all cores (at most kMaxThreads).
void addThreadsFlag(CLI::App* cmd, int& threads, const std::string& help = kThreadsHelp);
std::string threadsOver(const std::string& what);
int resolveThreads(int threads, const std::string& flag);

// Every numeric option is added through this. CLI11 2.1 reads numbers with strtoll / strtoull
// in base 0 and keeps what they return: "99999999999999999999" becomes the type's maximum, "-1"
// for an unsigned option 2^64 - 1, "010" octal 8, and 1e-400 a double 0. The check added here
// accepts only decimal text whose value fits T (finite for a double) and hands CLI11 that value
// in a form it reads exactly; anything else is "FLAG: ..." (exit 2). The command's own checks
// (ranges such as "must be >= 1") come after it.
CLI::Validator wholeNumberCheck(long long lo, long long hi);
CLI::Validator unsignedNumberCheck(unsigned long long hi);
CLI::Validator finiteNumberCheck();
CLI::Option* withNumberCheck(CLI::Option* option, const CLI::Validator& check);
template <class T>
CLI::Option* addNumberOption(CLI::App* cmd, const std::string& name, T& value, const std::string& help) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  CLI::Validator check;
  if constexpr (std::is_floating_point_v<T>) {
    static_assert(std::is_same_v<T, double>);
    check = finiteNumberCheck();
  } else if constexpr (std::is_signed_v<T>) {
    check = wholeNumberCheck(std::numeric_limits<T>::min(), std::numeric_limits<T>::max());
  } else {
    check = unsignedNumberCheck(std::numeric_limits<T>::max());
  }
  return withNumberCheck(cmd->add_option(name, value, help), check);
}


// An empty value never stands for a default (`--spec ''` used to mean the source tree's spec/,
// `--aa ''` no A-vs-A table): every option of `app` and its subcommands that takes a value
// refuses an empty one, "FLAG: an empty value is not allowed". Called once all are added.
void refuseEmptyValues(CLI::App& app);

// --power-replicates with its default shown.
void addPowerReplicatesFlag(CLI::App* cmd, std::size_t& replicates);

// A count that must be positive: "FLAG: must be >= 1".
void requireAtLeastOne(std::size_t value, const std::string& flag);

// argv without `--shard X` / `--shard=X`: what the manifests of a sweep or a study record, since
// the shard decides which process computes a chunk or point, never what it holds (O11), and a
// pair's manifest is written by whichever shard comes first.
std::vector<std::string> withoutShardFlag(const std::vector<std::string>& argv);

// Creates the folder of an output file if missing: "FLAG FILE: cannot create the folder P".
void createParentFolder(const std::string& file, const std::string& flag);

// The commands that read a results folder and write one output (claims, aa, curves).
struct ResultsFlags {
  std::string results, claims, out, spec;
  std::vector<std::string> sets;  // --set: the overrides the results were run with (O6a)
  bool anyRun = false;            // --any-run: no identity expected (hand-made or synthetic results)
  int threads = 0;
};
// --results, --claims (withClaims), --out (required, outHelp), --spec (for the root seed), --set,
// in this order, the order their help lists them in.
void addResultsFlags(CLI::App* cmd, ResultsFlags& f, const char* outHelp, bool withClaims);
// --set of a command that reads results: the overrides every pair it reads was run with (O6a);
// and --any-run, which states no identity (results that no preset made: the tests' fixtures).
void addExpectedSetsFlag(CLI::App* cmd, ResultsFlags& f);

struct ResultsInputs {
  int threads = 1;
  std::string spec;
  claims::ClaimsFile claims;  // withClaims only
  std::uint64_t rootSeed = 0;
  // O6a: what every results file read must have been made with: the spec's presets under
  // --set (none: as they are), under its root seed.
  ExpectedRuns expected;
};
// Checks in this order (the first bad one is the error): --threads, the command's own count
// (`count` of flag `countFlag`, >= 1), then reads the claims file (withClaims) and run.toml's
// root seed from the spec folder.
ResultsInputs resolveResultsFlags(const ResultsFlags& f, std::size_t count, const std::string& countFlag,
                                  bool withClaims);

}  // namespace twofacets::cli
