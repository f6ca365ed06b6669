// twofacets claims: the verdict on every claim of spec/claims.toml from a results folder.
#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "io/staged_files.hpp"
#include "run/output.hpp"

namespace twofacets::cli {

namespace {
struct ClaimsOptions : ResultsFlags {
  std::size_t powerReplicates = 2000;
  bool noMde = false;
  std::vector<std::string> families;
};
}  // namespace

Action addClaims(CLI::App& app) {
  auto o = std::make_shared<ClaimsOptions>();
  auto* cmd = app.add_subcommand("claims", "Test every claim of spec/claims.toml on a results folder; write the verdicts");
  addResultsFlags(cmd, *o, "Verdicts CSV; a .json sidecar with the details is written next to it", true);
  addThreadsFlag(cmd, o->threads, threadsOver("claims"));
  addPowerReplicatesFlag(cmd, o->powerReplicates);
  cmd->add_flag("--no-mde", o->noMde,
                "Skip the minimal-detectable-effect search (mde nan, informative 'not computed'), as the studies do");
  cmd->add_option("--family", o->families,
                  "Evaluate only this family of claims (paper, textbook; repeatable); default: every claim of the file");
  return [o]() -> int {
    ResultsInputs in = resolveResultsFlags(*o, o->powerReplicates, "--power-replicates", true);
    if (!o->families.empty()) in.claims = claims::onlyFamilies(in.claims, o->families, "--family");
    // A claim's scenario decides which file it reads (steps.csv under a time-step budget).
    claims::checkClaimScenarios(in.claims, in.spec);
    claims::EvaluateOptions options;
    options.rootSeed = in.rootSeed;
    options.expected = in.expected;
    options.powerReplicates = o->powerReplicates;
    options.threads = in.threads;
    options.mde = !o->noMde;
    options.aggregates = !o->noMde;  // like the MDE, a view the studies skip
    const auto ev = claims::evaluateClaims(in.claims, o->results, options);
    createParentFolder(o->out, "--out");
    writeFilesTogether( {{o->out, claims::claimsCsv(ev)}, {claims::sidecarPath(o->out), claims::claimsJson(ev)}});
    return 0;
  };
}

}  // namespace twofacets::cli
