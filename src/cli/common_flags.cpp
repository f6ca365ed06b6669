#include "cli/common_flags.hpp"

#include <algorithm>
#include <filesystem>
#include <thread>

#include "claims/claims_file.hpp"
#include "claims/root_seed.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"

namespace twofacets::cli {

void addSpecFlag(CLI::App* cmd, std::string& spec, const char* help) { cmd->add_option("--spec", spec, help); }

std::string specDir(const std::string& specFlag) { return specFlag.empty() ? defaultSpecDir() : specFlag; }

void addClaimsFlag(CLI::App* cmd, std::string& claims, const char* help) { cmd->add_option("--claims", claims, help); }

std::string claimsPath(const std::string& claimsFlag, const std::string& specDir) {
  return claimsFlag.empty() ? specDir + "/claims.toml" : claimsFlag;
}

void addResultsFlag(CLI::App* cmd, std::string& results) {
  cmd->add_option("--results", results, "Results folder holding <scenario>/<agent>/epochs.csv")->required();
}

void addThreadsFlag(CLI::App* cmd, int& threads, const std::string& help) {
  cmd->add_option("--threads", threads, help)->capture_default_str();
}

std::string threadsOver(const std::string& what) {
  return "Worker threads over " + what + " (0: all cores); results do not depend on it";
}

int resolveThreads(int threads, const std::string& flag) {
  if (threads < 0) throw InputError(flag + " " + std::to_string(threads) + ": must be >= 0");
  if (threads == 0) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return threads;
}

void addPowerReplicatesFlag(CLI::App* cmd, std::size_t& replicates) {
  cmd->add_option("--power-replicates", replicates, "Simulated experiments per claim for the power estimate")
      ->capture_default_str();
}

void requireAtLeastOne(std::size_t value, const std::string& flag) {
  if (value < 1) throw InputError(flag + ": must be >= 1");
}

void createParentFolder(const std::string& file, const std::string& flag) {
  const auto parent = std::filesystem::path(file).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec || !std::filesystem::is_directory(parent))
    throw InputError(flag + " " + file + ": cannot create the folder " + parent.string());
}

void addResultsFlags(CLI::App* cmd, ResultsFlags& f, const char* outHelp, bool withClaims) {
  addResultsFlag(cmd, f.results);
  if (withClaims) addClaimsFlag(cmd, f.claims);
  cmd->add_option("--out", f.out, outHelp)->required();
  addSpecFlag(cmd, f.spec, kRootSeedSpecHelp);
}

ResultsInputs resolveResultsFlags(const ResultsFlags& f, std::size_t count, const std::string& countFlag,
                                  bool withClaims) {
  ResultsInputs in;
  in.threads = resolveThreads(f.threads, "--threads");
  requireAtLeastOne(count, countFlag);
  in.spec = specDir(f.spec);
  if (withClaims) in.claims = claims::readClaimsFile(claimsPath(f.claims, in.spec));
  in.rootSeed = claims::readRootSeed(in.spec);
  return in;
}

}  // namespace twofacets::cli
