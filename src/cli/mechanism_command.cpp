// twofacets mechanism: the claims, the steps over the shortest path and the mechanism probe
// over a grid of temperature floor x gamma (reproduce/mechanism.toml, issue 13 item 3), and the
// most paper-like point confirmed on fresh seeds.
#include <chrono>
#include <cstdio>

#include "claims/claims_file.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "cli/study_flags.hpp"
#include "core/error.hpp"
#include "study/mechanism.hpp"

namespace twofacets::cli {

Action addMechanism(CLI::App& app, const std::vector<std::string>& argv) {
  auto f = std::make_shared<StudyFlags>();
  auto* cmd = app.add_subcommand("mechanism",
                                 "Count the claims and probe the Boltzmann choice at the floor over a grid of temperature "
                                 "floor x gamma; confirm the most paper-like point on fresh seeds");
  addStudyFlags(cmd, *f, "Mechanism plan, e.g. reproduce/mechanism.toml");
  const CLI::Option* powerFlag = cmd->get_option("--power-replicates");
  return [f, argv, powerFlag]() -> int {
    study::StudyContext ctx = studyContext(*f, argv);
    ctx.seeds = planSeeds(ctx.plan, f->seeds, "--seeds");
    const auto claimsFile = claims::asExploratory(claims::paperFamily(claims::readClaimsFile(f->claims)), "mechanism");
    auto plan = study::loadMechanismPlan(f->plan, ctx);
    // The plan's power replicates unless the flag is given: the study shows counts, which the
    // power does not change.
    if (powerFlag->count() > 0) plan.powerReplicates = ctx.powerReplicates;
    const SeedRange fresh = f->seeds == "test" ? plan.confirmTestSeeds : plan.confirmSeeds;
    const auto start = std::chrono::steady_clock::now();
    const auto r = study::runMechanism(ctx, plan, claimsFile, f->out, studyReporter(), fresh);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-18s %10s %14s %12s\n", "point", "reproduced", "not_reproduced", "inconclusive");
    for (std::size_t i = 0; i < r.grid.size(); ++i) {
      const auto& g = r.grid[i];
      std::printf("%-18s %10d %14d %12d%s\n", g.id.c_str(), g.counts.reproduced, g.counts.notReproduced,
                  g.counts.inconclusive, i == r.paperLike ? "  (most paper-like)" : "");
    }
    std::printf("%-18s %10d %14d %12d  (confirmatory: %s on seeds %llu-%llu)\n", "confirm", r.confirm.counts.reproduced,
                r.confirm.counts.notReproduced, r.confirm.counts.inconclusive, r.grid[r.paperLike].id.c_str(),
                static_cast<unsigned long long>(fresh.first), static_cast<unsigned long long>(fresh.last));
    std::fprintf(stderr, "mechanism: %zu points, %llu seeds each, %.1f s; tables in %s\n", r.grid.size(),
                 static_cast<unsigned long long>(ctx.seeds.count()), seconds, f->out.c_str());
    return 0;
  };
}

}  // namespace twofacets::cli
