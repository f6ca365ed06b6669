// twofacets claims: the verdict on every claim of spec/claims.toml from a results folder.
#include <filesystem>
#include <thread>

#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "claims/root_seed.hpp"
#include "cli/commands.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "run/output.hpp"

namespace twofacets::cli {

namespace {
struct ClaimsOptions {
  std::string results, claims, out, spec;
  int threads = 0;
  std::size_t powerReplicates = 2000;
};
}  // namespace

int resolveThreads(int threads, const std::string& flag) {
  if (threads < 0) throw InputError(flag + " " + std::to_string(threads) + ": must be >= 0");
  if (threads == 0) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return threads;
}

void createParentFolder(const std::string& file, const std::string& flag) {
  const auto parent = std::filesystem::path(file).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec || !std::filesystem::is_directory(parent))
    throw InputError(flag + " " + file + ": cannot create the folder " + parent.string());
}

Action addClaims(CLI::App& app) {
  auto o = std::make_shared<ClaimsOptions>();
  auto* cmd = app.add_subcommand("claims", "Test every claim of spec/claims.toml on a results folder; write the verdicts");
  cmd->add_option("--results", o->results, "Results folder holding <scenario>/<agent>/epochs.csv")->required();
  cmd->add_option("--claims", o->claims, "Claims file (default: spec/claims.toml)");
  cmd->add_option("--out", o->out, "Verdicts CSV; a .json sidecar with the details is written next to it")->required();
  cmd->add_option("--spec", o->spec, "Spec folder for run.toml's root seed (default: $TWOFACETS_SPEC_DIR or the source tree's spec/)");
  cmd->add_option("--threads", o->threads, "Worker threads over claims (0: all cores); results do not depend on it")->capture_default_str();
  cmd->add_option("--power-replicates", o->powerReplicates, "Simulated experiments per claim for the power estimate")->capture_default_str();
  return [o]() -> int {
    const int threads = resolveThreads(o->threads, "--threads");
    if (o->powerReplicates < 1) throw InputError("--power-replicates: must be >= 1");
    const std::string spec = o->spec.empty() ? defaultSpecDir() : o->spec;
    const std::string claimsPath = o->claims.empty() ? spec + "/claims.toml" : o->claims;
    const auto file = claims::readClaimsFile(claimsPath);
    claims::EvaluateOptions options;
    options.rootSeed = claims::readRootSeed(spec);
    options.powerReplicates = o->powerReplicates;
    options.threads = threads;
    const auto ev = claims::evaluateClaims(file, o->results, options);
    createParentFolder(o->out, "--out");
    writeFileAtomic(claims::sidecarPath(o->out), claims::claimsJson(ev));
    writeFileAtomic(o->out, claims::claimsCsv(ev));
    return 0;
  };
}

}  // namespace twofacets::cli
