#pragma once
// `twofacets cross run --agent-cmd` (issue 24 item 3): every claim of the cross-comparison's
// scenarios that names RBE, DAE or RB-DAE (reproduce/cross.toml's stand_for), tested again with
// an external agent (docs/agent-protocol.md) in that agent's place, as the exploratory family
// "cross" (Holm over it alone). The external agent plays the paper agents' seeds, scenario
// parameters and root seed, read from their manifests: a compare claim pairs the two seed by
// seed, and rows made under other parameters are never compared with the paper agent's.
#include <string>
#include <vector>

#include "agent/external_run.hpp"
#include "claims/claim.hpp"
#include "io/csv_table.hpp"
#include "studies/cross/study.hpp"
#include "studies/study.hpp"

namespace twofacets::study {

// The cross study's own flags for the external agent: --agent-cmd and those that need it.
std::vector<StudyOption> crossAgentOptions();
// Whether `run` was given --agent-cmd.
bool crossWithAgent(const RunFlags& flags);

// crossClaims with the external agent `name` as the plan's one learner; every claim in the
// exploratory family "cross". Ids as there: "C7:dae=boltzmann_q".
claims::ClaimsFile agentCrossClaims(const claims::ClaimsFile& paper, const CrossPlan& plan, const std::string& name);

struct CrossAgentOptions {
  agent::ExternalAgentOptions agent;
  std::vector<std::string> sets;  // --set, as for `run --agent-cmd`
  std::string seeds;              // --seeds: "" takes the paper agents'; else it must equal them
  int threads = 1;
  bool replace = false;           // --agent-replace: play again where the agent's results are present
};

// One scenario's run of the external agent: RESULTS/<scenario>/<name>/ (epochs.csv,
// manifest.json, agent-logs/), the seeds it plays, whether the results there were reused.
struct CrossAgentRun {
  std::string scenario, folder;
  SeedRange seeds;
  bool reused = false;
};

// Everything is checked before any seed is played: every paper agent the substituted claims
// read on a scenario has a manifest in resultsDir, they agree on seeds, root seed and scenario
// parameters, and the external run (resolveExternalRun with `sets`) has the same. A folder that
// already holds this agent's results with the same parameters (params_sha256, with the command's
// identity and the agent file's SHA-256) and seeds is reused; one holding other results is
// refused unless `replace`. Then the runs, scenario by scenario, in the claims' order.
std::vector<CrossAgentRun> runCrossAgent(const std::string& specDir, const std::string& resultsDir,
                                         const claims::ClaimsFile& swapped, const std::string& name,
                                         const CrossAgentOptions& options, const std::vector<std::string>& argv);

// The whole `cross run --agent-cmd`: the runs where missing, then --out's cross.csv and
// cross.json (family cross), and on standard output each verdict beside the paper agent's (from
// RESULTS/claims.csv, when the main job's claims are there). Nothing is written to --out when
// anything fails before the verdicts.
void runCrossWithAgent(const RunFlags& flags, const CrossPlan& plan, const std::string& specDir);

// The name of the one external agent a cross.csv substitutes, or "" when its substituted names
// are the plan's learners (the textbook comparison). Anything else is an InputError.
std::string externalAgentOf(const CrossPlan& plan, const twofacets::CsvTable& cross);

// The report card's table (cross-agent-table.tex): a row per substituted claim, the paper agent's
// verdict and effect (claims.csv, `paper`) beside the external agent's (`cross`), and the statement.
std::string agentCrossTableTex(const std::string& name, const twofacets::CsvTable& paper,
                               const twofacets::CsvTable& cross);

}  // namespace twofacets::study
