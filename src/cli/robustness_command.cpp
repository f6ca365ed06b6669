// twofacets robustness: the claims family on generated maze triples in place of the lost
// Figure 1 (reproduce/robustness.toml, issue 4 item 7).
#include <chrono>
#include <cstdio>

#include "claims/claims_file.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "cli/study_flags.hpp"
#include "core/error.hpp"
#include "study/robustness.hpp"

namespace twofacets::cli {

Action addRobustness(CLI::App& app, const std::vector<std::string>& argv) {
  auto f = std::make_shared<StudyFlags>();
  auto triples = std::make_shared<std::int64_t>(0);
  auto* cmd = app.add_subcommand("robustness",
                                 "Rerun the claims on generated (M1, M2, M3) triples; share of triples reproducing each claim");
  addStudyFlags(cmd, *f, "Robustness plan, e.g. reproduce/robustness.toml");
  const CLI::Option* triplesFlag =
      addNumberOption(cmd, "--triples", *triples, "Number of generated triples, >= 1 (default: the plan's)");
  return [f, triples, triplesFlag, argv]() -> int {
    // Given or not, not a sentinel: --triples 0 is refused, not read as the plan's count.
    const bool given = triplesFlag->count() > 0;
    if (given && *triples < 1) throw InputError("--triples " + std::to_string(*triples) + ": must be >= 1");
    study::StudyContext ctx = studyContext(*f, argv);
    const auto claimsFile = claims::asExploratory(claims::paperFamily(claims::readClaimsFile(f->claims)), "robustness");
    const auto scenarios = study::scenarioMazes(ctx);
    const auto plan = study::loadRobustnessPlan(f->plan, claimsFile, study::mazeStems(scenarios));
    if (f->seeds.empty()) ctx.seeds = plan.seeds;
    else ctx.seeds = planSeeds(ctx.plan, f->seeds, "--seeds");
    const std::uint64_t n = given ? static_cast<std::uint64_t>(*triples) : plan.triples;
    const auto generator = study::loadGeneratorSpec(ctx.specDir);
    const auto start = std::chrono::steady_clock::now();
    const auto r = study::runRobustness(ctx, plan, generator, claimsFile, n, f->out, studyReporter());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-6s %7s %10s %14s %12s %7s  95%% CI       paper\n", "claim", "triples", "reproduced", "not_reproduced",
                "inconclusive", "share");
    for (std::size_t i = 0; i < r.shares.size(); ++i) {
      const auto& s = r.shares[i];
      std::printf("%-6s %7d %10d %14d %12d %7.3f  [%.3f, %.3f]  %s\n", s.claim.c_str(), s.triples, s.reproduced,
                  s.notReproduced, s.inconclusive, s.share, s.ciLow, s.ciHigh, r.paper.rows.at(i).verdict.c_str());
    }
    std::fprintf(stderr, "robustness: %llu triples, %llu seeds each, %.1f s; tables in %s\n",
                 static_cast<unsigned long long>(n), static_cast<unsigned long long>(ctx.seeds.count()), seconds,
                 f->out.c_str());
    return 0;
  };
}

}  // namespace twofacets::cli
