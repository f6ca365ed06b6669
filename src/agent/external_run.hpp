#pragma once
// `run --agent-cmd` (P6): the seeds of one scenario played by an external agent, over
// `threads` agent processes that each serve seeds in turn, written as the same epochs.csv (or
// steps.csv, P5) and manifest.json a preset's run writes. A deterministic agent (one that
// reseeds from agent_seed at every start) gives the same bytes whatever the thread count.
#include <string>
#include <vector>

#include "agent/command.hpp"
#include "agent/session.hpp"
#include "config/spec.hpp"
#include "run/sweep.hpp"

namespace twofacets::agent {

struct ExternalAgentOptions {
  std::string command;    // --agent-cmd
  std::string agentFile;  // --agent-file, or "" (agent/command.hpp's rule)
  std::string name;       // --agent-name, or "": the agent file's stem
  SessionOptions session;
};

struct ExternalRunConfig {
  RunConfig config;  // config.external set; config.agentLayer holds learning.gamma alone
  AgentCommand command;
};

// The scenario as resolveRun resolves it; the agent's layer is spec/agents/base.toml's
// learning.gamma with the scenario's [agent.*] keys and --set over it. --set of any other agent
// key, an agent name that is not a name of R1 or that a preset already has, are InputErrors.
ExternalRunConfig resolveExternalRun(const std::string& specDir, const std::string& scenarioArg,
                                     const ExternalAgentOptions& options, const std::vector<std::string>& sets);

struct ExternalResults {
  std::vector<SeedResult> seeds;            // in seed order
  std::vector<std::vector<double>> extras;  // per seed, epochs x columns
  std::vector<std::string> columns;         // the extra columns the agent declared
};

// Plays the seeds. The agents' stderr goes to logDir/agent-K.log, K = 1.. in the order the
// processes start (the folder is created; such logs already in it are removed first).
ExternalResults runExternalSeeds(const Scenario& scenario, const ExternalRunConfig& run, const SessionOptions& options,
                                 const std::string& logDir, SeedRange seeds, int threads,
                                 const ProgressFn& progress = {});

struct RunFiles {
  std::string dataName;  // epochs.csv, or steps.csv under the time-step budget
  std::string data;      // sealed
  std::string manifest;  // sealed
};
// The run's two files as `run` writes them for a preset (O1, O2, O9), from its results.
RunFiles externalRunFiles(const Scenario& scenario, ExternalRunConfig& run, const ExternalResults& results,
                          SeedRange seeds, int threads, const std::vector<std::string>& argv);

}  // namespace twofacets::agent
