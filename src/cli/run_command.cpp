#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"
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
};
}  // namespace

Action addRun(CLI::App& app, const std::vector<std::string>& argv) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run seeds of one agent on one scenario; write epochs.csv (steps.csv under a time-step budget) and manifest.json");
  cmd->add_option("--scenario", o->scenario, "Scenario name in spec/scenarios (S1, S2, blocking, shortcut) or a .toml file")->required();
  cmd->add_option("--agent", o->agent, "Agent preset in spec/agents (q_tmin0.05, q_tmin1.5, q_tmin2, rbe, dae, rbdae, egreedy_q, dynaq, dynaq_plus, action_bonus) or a .toml file")->required();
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
    const RunConfig config = resolveRun(specDir(o->spec), o->scenario, o->agent, o->sets);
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
