// twofacets game, game-tex: the coordination game of the paper's reference [9] (issue 15 item 2,
// spec/algorithms.md W1-W9): every agent of reproduce/game.toml against the switching opponent,
// the per-round curves, per-seed summaries, claims and manifest (game); the report's LaTeX and
// the figure's panel scripts from them (game-tex).
#include <filesystem>

#include "claims/root_seed.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "io/staged_files.hpp"
#include "game/study.hpp"
#include "game/tex.hpp"
#include "tex/figures.hpp"

namespace twofacets::cli {

namespace {

struct GameOptions {
  std::string plan = "reproduce/game.toml", legends = "report/legends.toml";
  std::string out, results, seeds, spec;
  int threads = 0;
  std::size_t powerReplicates = 2000;
  bool replace = false;
};

}  // namespace

Action addGame(CLI::App& app, const std::vector<std::string>& argv) {
  auto o = std::make_shared<GameOptions>();
  auto* cmd = app.add_subcommand("game", "The repeated coordination game against a switching opponent (W1-W9): "
                                         "rounds.csv, seeds.csv, claims.csv, manifest.json in --out");
  cmd->add_option("--plan", o->plan, "The game plan")->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder (created if missing; refused if it holds a study, unless --replace)")
      ->required();
  cmd->add_option("--seeds", o->seeds, "Seeds A-B, or 'test' for the plan's test_seeds (default: the plan's seeds)");
  cmd->add_flag("--replace", o->replace, "Replace the study the --out folder already holds (all files, or none)");
  addThreadsFlag(cmd, o->threads);
  addPowerReplicatesFlag(cmd, o->powerReplicates);
  addSpecFlag(cmd, o->spec);
  return [o, argv]() -> int {
    const std::string spec = specDir(o->spec);
    const game::GamePlan plan = game::loadGamePlan(o->plan, spec);
    const SeedRange seeds = o->seeds.empty()      ? plan.seeds
                            : o->seeds == "test" ? plan.testSeeds
                                                 : parseSeedRange(o->seeds, "--seeds");
    if (seeds.count() < 2) throw InputError("--seeds " + o->seeds + ": at least 2 seeds (the bands are over seeds)");
    requireAtLeastOne(o->powerReplicates, "--power-replicates");
    const auto refuseHeld = [o]() {
      if (!o->replace && std::filesystem::exists(o->out + "/manifest.json"))
        throw InputError("--out " + o->out + ": holds a study (manifest.json); use --replace to replace it");
    };
    refuseHeld();
    game::StudyOptions options{claims::readRootSeed(spec), resolveThreads(o->threads, "--threads"), o->powerReplicates};
    std::vector<game::AgentResult> results;
    for (const auto& name : plan.agents)
      results.push_back(game::playAgent(plan, game::resolveGameAgent(spec, name, plan.game), seeds, options));
    writeFiles(o->out, game::gameStudyFiles(plan, results, options, seeds, argv, spec), refuseHeld);
    return 0;
  };
}

Action addGameTex(CLI::App& app) {
  auto o = std::make_shared<GameOptions>();
  auto* cmd = app.add_subcommand("game-tex", "game.tex, game-claims-table.tex and fig/game-<panel>.gp from a game study");
  cmd->add_option("--plan", o->plan, "The game plan")->capture_default_str();
  cmd->add_option("--legends", o->legends, "Legend labels per agent preset")->capture_default_str();
  cmd->add_option("--results", o->results, "The study folder `twofacets game` wrote")->required();
  cmd->add_option("--out", o->out, "Output folder (the report's gen/)")->required();
  addSpecFlag(cmd, o->spec);
  return [o]() -> int {
    const game::GamePlan plan = game::loadGamePlan(o->plan, specDir(o->spec));
    const auto files = game::gameTexFiles(plan, o->results, tex::readLegends(o->legends), o->legends);
    writeFiles(o->out, files);
    return 0;
  };
}

}  // namespace twofacets::cli
