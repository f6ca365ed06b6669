// twofacets <study> run|tex|plan: one subcommand per study of the registry
// (src/studies/registry.cpp), every one with the same flags (a study takes those of the shared
// ones it reads, src/studies/study.hpp Uses, and its own).
#include <deque>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "io/staged_files.hpp"
#include "studies/study.hpp"

namespace twofacets::cli {
namespace {

struct StudyCommand {
  const study::Study* study = nullptr;
  CLI::App *run = nullptr, *tex = nullptr, *plan = nullptr;
  study::RunFlags runFlags;
  study::TexFlags texFlags;
  // The bound storage of the study's own flags (a map's elements do not move as it grows).
  std::map<std::string, std::string> options;
  std::map<std::string, std::vector<std::string>> lists;
  std::map<std::string, bool> switches;
  std::vector<std::pair<study::StudyOption, CLI::Option*>> optionFlags;
  CLI::Option* power = nullptr;
};

void addTexFlags(CLI::App* cmd, study::TexFlags& t, unsigned uses, const std::string& name, bool planStep) {
  t.plan = "reproduce/" + name + ".toml";
  t.legends = "report/legends.toml";
  t.figures = "reproduce/figures.toml";
  cmd->add_option("--plan", t.plan, "The study's plan")->capture_default_str();
  if (!planStep) cmd->add_option("--study", t.study, "The folder `twofacets " + name + " run` wrote")->required();
  if ((uses & study::kUsesResults) && !planStep)
    cmd->add_option("--results", t.results, "The results folder of the main job")->required();
  if (uses & study::kUsesFigures) cmd->add_option("--figures", t.figures, "The figures plan")->capture_default_str();
  cmd->add_option("--legends", t.legends, "Legend labels per agent preset")->capture_default_str();
  cmd->add_option("--out", t.out, "Folder of the generated LaTeX (the report's gen/)")->required();
  addSpecFlag(cmd, t.spec);
}

}  // namespace

Action addStudies(CLI::App& app, const std::vector<std::string>& argv) {
  // A deque: the flags are bound to its elements' members, which must not move as it grows.
  auto commands = std::make_shared<std::deque<StudyCommand>>();
  for (const study::Study* s : study::studies()) {
    const std::string name(s->name());
    const unsigned uses = s->uses();
    commands->push_back({});
    StudyCommand& c = commands->back();
    c.study = s;
    auto* cmd = app.add_subcommand(name, std::string(s->summary()));
    cmd->require_subcommand(1);
    c.run = cmd->add_subcommand("run", "Compute the study into --out: its points, tables and manifest");
    study::RunFlags& f = c.runFlags;
    f.plan = "reproduce/" + name + ".toml";
    f.figures = "reproduce/figures.toml";
    c.run->add_option("--plan", f.plan, "The study's plan")->capture_default_str();
    if (uses & study::kUsesFigures)
      c.run->add_option("--figures", f.figures, "Figures plan whose (scenario, agent) pairs are run")->capture_default_str();
    if (uses & study::kUsesClaims) addClaimsFlag(c.run, f.claims);
    if (uses & study::kUsesResults)
      c.run->add_option("--results", f.results, "Results folder holding the runs of the study's pairs")->required();
    c.run->add_option("--out", f.out, "The study's folder")->required();
    if (uses & study::kUsesSeeds)
      c.run->add_option("--seeds", f.seeds, "Seed range A-B, inclusive, or 'test' (the plan's small set)");
    c.run->add_flag("--replace", f.replace,
                    "Write over what the --out folder holds: another study, or points made with other inputs "
                    "(spec/algorithms.md O11a)");
    addThreadsFlag(c.run, f.threads);
    if (uses & study::kUsesPower) {
      addPowerReplicatesFlag(c.run, f.powerReplicates);
      c.power = c.run->get_option("--power-replicates");
    }
    if (uses & study::kUsesShard)
      c.run->add_option("--shard", f.shard,
                        "Compute only the points i, i+N, i+2N, ... in the study's order and stop where the rest need "
                        "their results; the same command without --shard then finishes the study (0 <= i < N)");
    addSpecFlag(c.run, f.spec);
    for (const auto& o : s->options()) {
      CLI::Option* added = o.kind == study::StudyOption::kList     ? c.run->add_option(o.flag, c.lists[o.flag], o.help)
                           : o.kind == study::StudyOption::kSwitch ? c.run->add_flag(o.flag, c.switches[o.flag], o.help)
                                                                   : c.run->add_option(o.flag, c.options[o.flag], o.help);
      c.optionFlags.emplace_back(o, added);
    }
    for (const auto& [o, added] : c.optionFlags)
      if (!o.needs.empty()) added->needs(c.run->get_option(o.needs));
    c.tex = cmd->add_subcommand("tex", "Write the report's generated files for the study from the folder `run` wrote");
    addTexFlags(c.tex, c.texFlags, uses, name, false);
    if (uses & study::kUsesPlanStep) {
      c.plan = cmd->add_subcommand("plan", "Write the make variables of the runs the study reads, for Makefile.paper");
      addTexFlags(c.plan, c.texFlags, uses, name, true);
    }
  }
  return [commands, argv]() -> int {
    for (auto& c : *commands) {
      if (c.run->parsed()) {
        study::RunFlags f = c.runFlags;
        f.threads = resolveThreads(f.threads, "--threads");
        if (c.power) {
          requireAtLeastOne(f.powerReplicates, "--power-replicates");
          f.powerGiven = c.power->count() > 0;
        }
        for (const auto& [o, option] : c.optionFlags) {
          if (option->count() == 0) continue;
          if (o.kind == study::StudyOption::kList) f.lists[o.flag] = c.lists.at(o.flag);
          else f.options[o.flag] = o.kind == study::StudyOption::kSwitch ? std::string() : c.options.at(o.flag);
        }
        f.argv = argv;
        f.study = std::string(c.study->name());
        study::requireStudyFolder(f.out, f.study, f.replace);
        c.study->run(f);
        return 0;
      }
      if (c.tex->parsed()) {
        writeFiles(c.texFlags.out, c.study->tex(c.texFlags));
        return 0;
      }
      if (c.plan && c.plan->parsed()) {
        writeFiles(c.texFlags.out, c.study->plan(c.texFlags));
        return 0;
      }
    }
    return -1;  // not a study's command
  };
}

Action addStudiesList(CLI::App& app) {
  struct Flags {
    std::string out;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = app.add_subcommand("studies", "Write gen/studies.mk and gen/studies.tex: the registry's studies, in the "
                                            "report's order, for Makefile.paper and report.tex");
  cmd->add_option("--out", f->out, "Folder of the generated files (the report's gen/)")->required();
  return [f, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    writeFiles(f->out, study::registryFiles());
    return 0;
  };
}

}  // namespace twofacets::cli
