#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "agent/external_run.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"
#include "io/number.hpp"
#include "run/output.hpp"
#include "run/run_folder.hpp"
#include "run/steps_output.hpp"
#include "run/sweep.hpp"

namespace twofacets::cli {

namespace {
struct RunOptions {
  std::string scenario, agent, seeds = "0-0", out = ".", spec;
  std::vector<std::string> sets;
  int threads = 0;
  bool replace = false;
  std::string agentCmd, agentFile, agentName;  // P6: an external agent (docs/agent-protocol.md)
  double agentTimeout = 30;
};

agent::ExternalAgentOptions externalOptions(const RunOptions& o) {
  agent::SessionOptions session;
  session.timeout = agent::agentTimeout(o.agentTimeout);
  return {o.agentCmd, o.agentFile, o.agentName, session};
}
}  // namespace

Action addRun(CLI::App& app, const std::vector<std::string>& argv) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run seeds of one agent on one scenario; write epochs.csv (steps.csv under a time-step budget) and manifest.json");
  cmd->add_option("--scenario", o->scenario, "Scenario name in spec/scenarios (S1, S2, blocking, shortcut) or a .toml file")->required();
  auto* preset = cmd->add_option("--agent", o->agent, "Agent preset in spec/agents (q_tmin0.05, q_tmin1.5, q_tmin2, rbe, dae, rbdae, egreedy_q, dynaq, dynaq_plus, action_bonus) or a .toml file");
  auto* external = cmd->add_option("--agent-cmd", o->agentCmd,
                                   "Instead of --agent: a command that plays through the agent protocol "
                                   "(docs/agent-protocol.md), e.g. 'python3 examples/agents/boltzmann_q.py'");
  preset->excludes(external);
  cmd->add_option("--agent-file", o->agentFile, "With --agent-cmd: the file whose SHA-256 the manifest records (default: the program if it is a path, else the first word naming a file)")->needs(external);
  cmd->add_option("--agent-name", o->agentName, "With --agent-cmd: the agent's name in the rows and streams (default: the agent file's stem)")->needs(external);
  addNumberOption(cmd, "--agent-timeout", o->agentTimeout, "With --agent-cmd: seconds the agent may take for one answer")
      ->capture_default_str()->needs(external);
  cmd->add_option("--set", o->sets, "Override a parameter, key=value (keys: spec/agents/base.toml, spec/scenarios/base.toml); repeatable");
  cmd->add_option("--seeds", o->seeds, "Seed range A-B, inclusive")->capture_default_str();
  addThreadsFlag(cmd, o->threads, "Worker threads, 0 to 1024 (0: all cores)");
  cmd->add_option("--out", o->out, "Output folder (created if missing; refused if it holds results, unless --replace)")
      ->capture_default_str();
  cmd->add_flag("--replace", o->replace, "Replace the results the --out folder already holds (both files, or neither)");
  addSpecFlag(cmd, o->spec);
  return [o, argv]() -> int {
    const int threads = resolveThreads(o->threads, "--threads");
    const SeedRange seeds = parseSeedRange(o->seeds, "--seeds");
    if (o->agent.empty() && o->agentCmd.empty()) throw InputError("run: give an agent, --agent PRESET or --agent-cmd COMMAND");
    std::optional<agent::ExternalAgentOptions> externalAgent;
    std::optional<agent::ExternalRunConfig> externalRun;
    if (!o->agentCmd.empty()) {
      externalAgent = externalOptions(*o);
      externalRun = agent::resolveExternalRun(specDir(o->spec), o->scenario, *externalAgent, o->sets);
    }
    const RunConfig config = externalRun ? externalRun->config : resolveRun(specDir(o->spec), o->scenario, o->agent, o->sets);
    const bool budget = config.scenario.timeBudget();  // P5: steps.csv instead of epochs.csv (O9)
    if (budget) requireStepsFit(seeds, config.scenario.budgetSteps, "--seeds");
    else requireResultsFit(seeds, config.scenario.epochs, "--seeds");
    const Scenario scenario = buildScenario(config.scenario);
    std::error_code ec;
    std::filesystem::create_directories(o->out, ec);
    if (ec || !std::filesystem::is_directory(o->out))
      throw InputError("--out " + o->out + ": cannot create the folder");
    prepareRunFolder(o->out, o->replace, "--out");
    const bool tty = ::isatty(2) != 0;
    ProgressFn progress;
    if (tty)
      progress = [](std::uint64_t done, std::uint64_t total) {
        std::fprintf(stderr, "\r%llu/%llu seeds", static_cast<unsigned long long>(done),
                     static_cast<unsigned long long>(total));
        if (done == total) std::fprintf(stderr, "\n");
      };
    if (externalRun) {
      const std::string logs = (std::filesystem::path(o->out) / "agent-logs").string();
      const auto results = agent::runExternalSeeds(scenario, *externalRun, externalAgent->session, logs, seeds, threads, progress);
      auto files = agent::externalRunFiles(scenario, *externalRun, results, seeds, threads, argv);
      writeRunFolder(o->out, o->replace, "--out", files.dataName, std::move(files.data), std::move(files.manifest));
      return 0;
    }
    const std::string params = runParamsSha256(config);
    std::string csv = budget ? sealCsv(runStepsCsv(scenario, config.agent, config.rootSeed, seeds, threads, progress), params)
                             : sealCsv(runEpochsCsv(scenario, config.agent, config.rootSeed, seeds, threads, progress), params);
    std::string manifest = budget ? stepsManifestJson(config, seeds, threads, argv, csv)
                                  : manifestJson(config, seeds, threads, argv, csv);
    writeRunFolder(o->out, o->replace, "--out", budget ? "steps.csv" : "epochs.csv", std::move(csv), std::move(manifest));
    return 0;
  };
}

}  // namespace twofacets::cli
