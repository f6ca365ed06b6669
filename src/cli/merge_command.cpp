#include <cstdio>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "run/merge.hpp"
#include "run/plan.hpp"

namespace twofacets::cli {

namespace {
struct MergeCommandOptions {
  std::string plan, out, seeds, spec;
};
}  // namespace

Action addMerge(CLI::App& app) {
  auto o = std::make_shared<MergeCommandOptions>();
  auto* cmd = app.add_subcommand(
      "merge", "Check a sweep's chunk files and concatenate them into OUT/<scenario>/<agent>/epochs.csv");
  cmd->add_option("--plan", o->plan, "The plan the sweep ran, e.g. reproduce/figures.toml")->required();
  cmd->add_option("--out", o->out, "The sweep's output folder")->required();
  cmd->add_option("--seeds", o->seeds, "Seed range A-B, inclusive, or 'test' (default: the plan's seeds)");
  addSpecFlag(cmd, o->spec);
  return [o]() -> int {
    const Plan plan = loadPlan(o->plan, specDir(o->spec));
    const SeedRange seeds = planSeeds(plan, o->seeds, "--seeds");
    const MergeSummary r = mergePlan(plan, o->out, seeds);
    std::fprintf(stderr, "merge: %zu pairs, seeds %llu-%llu, %llu rows\n", r.pairs,
                 static_cast<unsigned long long>(seeds.first), static_cast<unsigned long long>(seeds.last),
                 static_cast<unsigned long long>(r.rows));
    return 0;
  };
}

}  // namespace twofacets::cli
