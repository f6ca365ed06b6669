// twofacets sensitivity: the claims family under each alternative reading of the ambiguity
// register (reproduce/sensitivity.toml), and the post hoc best combination (issue 4 item 6).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "claims/claims_file.hpp"
#include "claims/root_seed.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "cli/study_flags.hpp"
#include "core/error.hpp"
#include "run/chunks.hpp"
#include "study/sensitivity.hpp"

namespace twofacets::cli {

// Progress on stderr: one line per finished point; on a terminal also a status line redrawn at
// most ten times a second.
study::StudyReporter studyReporter() {
  const bool tty = ::isatty(2) != 0;
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  study::StudyReporter r;
  r.line = [tty](const std::string& text) { std::fprintf(stderr, "%s%s\n", tty ? "\r\x1b[K" : "", text.c_str()); };
  if (tty)
    r.progress = [last](const std::string& point, std::size_t index, std::size_t total, std::size_t pair,
                        std::size_t pairs, std::uint64_t done, std::uint64_t seeds) {
      const auto now = std::chrono::steady_clock::now();
      if (done != seeds && now - *last < std::chrono::milliseconds(100)) return;
      *last = now;
      std::fprintf(stderr, "\r[%zu/%zu] %s: pair %zu/%zu, %llu/%llu seeds\x1b[K", index + 1, total, point.c_str(),
                   pair + 1, pairs, static_cast<unsigned long long>(done), static_cast<unsigned long long>(seeds));
      std::fflush(stderr);
    };
  return r;
}

study::StudyContext studyContext(const StudyFlags& f, const std::vector<std::string>& argv) {
  study::StudyContext ctx;
  ctx.specDir = specDir(f.spec);
  ctx.plan = loadPlan(f.figures, ctx.specDir);
  ctx.threads = resolveThreads(f.threads, "--threads");
  ctx.rootSeed = claims::readRootSeed(ctx.specDir);
  requireAtLeastOne(f.powerReplicates, "--power-replicates");
  ctx.powerReplicates = f.powerReplicates;
  ctx.argv = argv;
  if (!f.shard.empty()) {
    ctx.shard = std::make_shared<study::StudyShard>();
    ctx.shard->shard = parseShard(f.shard, "--shard");
    ctx.shard->command = argv.size() > 1 ? argv[1] : "study";
    ctx.argv = withoutShardFlag(argv);
  }
  if (!std::filesystem::is_regular_file(f.plan)) throw InputError("--plan " + f.plan + ": cannot open file");
  return ctx;
}

void addStudyFlags(CLI::App* cmd, StudyFlags& f, const char* planHelp) {
  cmd->add_option("--plan", f.plan, planHelp)->required();
  cmd->add_option("--figures", f.figures, "Figures plan whose (scenario, agent) pairs are run, e.g. reproduce/figures.toml")
      ->required();
  cmd->add_option("--claims", f.claims, "Claims file, e.g. spec/claims.toml")->required();
  cmd->add_option("--out", f.out, "Output folder")->required();
  cmd->add_option("--seeds", f.seeds, "Seed range A-B, inclusive, or 'test' (the figures plan's test_seeds)");
  addThreadsFlag(cmd, f.threads);
  addSpecFlag(cmd, f.spec);
  addPowerReplicatesFlag(cmd, f.powerReplicates);
  cmd->add_option("--shard", f.shard,
                  "Compute only the points i, i+N, i+2N, ... in the study's order and stop where the rest need their "
                  "results; the same command without --shard then finishes the study (0 <= i < N)");
}

Action addSensitivity(CLI::App& app, const std::vector<std::string>& argv) {
  auto f = std::make_shared<StudyFlags>();
  auto* cmd = app.add_subcommand("sensitivity",
                                 "Rerun the claims under each alternative reading of spec/ambiguities.md and the post hoc "
                                 "combination that reproduces the most claims");
  addStudyFlags(cmd, *f, "Readings file, e.g. reproduce/sensitivity.toml");
  auto confirmSeeds = std::make_shared<std::string>();
  cmd->add_option("--confirm-seeds", *confirmSeeds,
                  "Seeds A-B for the confirmation of the singled-out readings (default: the plan's [confirm] seeds, "
                  "or its test_seeds with --seeds test); must not overlap --seeds");
  return [f, argv, confirmSeeds]() -> int {
    study::StudyContext ctx = studyContext(*f, argv);
    ctx.seeds = planSeeds(ctx.plan, f->seeds, "--seeds");
    const auto claimsFile = claims::asExploratory(claims::paperFamily(claims::readClaimsFile(f->claims)), "sensitivity");
    const auto plan = study::loadSensitivityPlan(f->plan, ctx);
    const SeedRange fresh = !confirmSeeds->empty() ? parseSeedRange(*confirmSeeds, "--confirm-seeds")
                            : f->seeds == "test"   ? plan.confirm.testSeeds
                                                   : plan.confirm.seeds;
    const auto start = std::chrono::steady_clock::now();
    const auto r = study::runSensitivity(ctx, plan, claimsFile, f->out, studyReporter(), fresh);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-16s %10s %14s %12s  settings\n", "reading", "reproduced", "not_reproduced", "inconclusive");
    for (const auto& row : r.rows) {
      std::string sets;
      for (const auto& s : row.sets) sets += (sets.empty() ? "" : ";") + s;
      std::printf("%-16s %10d %14d %12d  %s\n", row.id.c_str(), row.counts.reproduced, row.counts.notReproduced,
                  row.counts.inconclusive, sets.c_str());
    }
    std::printf("confirmation on seeds %llu-%llu (exploratory reproduced -> confirmatory):\n",
                static_cast<unsigned long long>(r.confirmSeeds.first), static_cast<unsigned long long>(r.confirmSeeds.last));
    for (std::size_t i = 0; i < r.confirmed.size(); ++i) {
      int before = 0;
      for (const auto& row : r.rows)
        if (row.id == r.confirmed[i].id) before = row.counts.reproduced;
      std::printf("%-16s %10d -> %d\n", r.confirmed[i].id.c_str(), before, r.confirmed[i].counts.reproduced);
    }
    std::printf("note: %s\n", study::kPostHocNote);
    std::fprintf(stderr, "sensitivity: %zu readings, %llu seeds each, %.1f s; tables in %s\n", plan.readings.size(),
                 static_cast<unsigned long long>(ctx.seeds.count()), seconds, f->out.c_str());
    return 0;
  };
}

}  // namespace twofacets::cli
