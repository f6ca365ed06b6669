// twofacets stochastic: the claims, the paper's Figure 8 and the detectors' false alarms in
// slippery mazes, one point per slip probability of reproduce/stochastic.toml (issue 15 item 1).
#include <chrono>
#include <cstdio>

#include "claims/claims_file.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "cli/study_flags.hpp"
#include "core/error.hpp"
#include "study/stochastic.hpp"

namespace twofacets::cli {

Action addStochastic(CLI::App& app, const std::vector<std::string>& argv) {
  auto f = std::make_shared<StudyFlags>();
  auto* cmd = app.add_subcommand("stochastic",
                                 "Run the figures plan's pairs in slippery mazes (E3) at each slip of the plan: the "
                                 "claims, Figure 8 and the detectors' false alarms");
  addStudyFlags(cmd, *f, "Stochastic plan, e.g. reproduce/stochastic.toml");
  const CLI::Option* powerFlag = cmd->get_option("--power-replicates");
  return [f, argv, powerFlag]() -> int {
    study::StudyContext ctx = studyContext(*f, argv);
    ctx.seeds = planSeeds(ctx.plan, f->seeds, "--seeds");
    const auto claimsFile = claims::asExploratory(claims::paperFamily(claims::readClaimsFile(f->claims)), "stochastic");
    auto plan = study::loadStochasticPlan(f->plan, ctx);
    if (powerFlag->count() > 0) plan.powerReplicates = ctx.powerReplicates;
    const auto start = std::chrono::steady_clock::now();
    const auto r = study::runStochastic(ctx, plan, claimsFile, f->out, studyReporter());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-8s %10s %14s %12s\n", "slip", "reproduced", "not_reproduced", "inconclusive");
    for (const auto& p : r.points)
      std::printf("%-8s %10d %14d %12d\n", p.slip.text.c_str(), p.counts.reproduced, p.counts.notReproduced,
                  p.counts.inconclusive);
    std::fprintf(stderr, "stochastic: %zu points, %llu seeds each, %.1f s; tables in %s\n", r.points.size(),
                 static_cast<unsigned long long>(ctx.seeds.count()), seconds, f->out.c_str());
    return 0;
  };
}

}  // namespace twofacets::cli
