#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "run/plan.hpp"
#include "run/sweep_job.hpp"

namespace twofacets::cli {

namespace {
struct SweepCommandOptions {
  std::string plan, out, seeds, shard = "0/1", spec;
  std::vector<std::string> sets;
  int threads = 0;
  std::uint64_t stopAfterChunks = 0;
};

std::string clock(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  return buf;
}

// The bar redraws at most ten times a second: a chunk of fast seeds would otherwise spend
// its time writing to the terminal.
class ProgressBar {
 public:
  void draw(const SweepProgress& p, bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!force && drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    drawn_ = true;
    constexpr int width = 30;
    const double frac = p.seedsTotal == 0 ? 1.0 : static_cast<double>(p.seedsDone) / static_cast<double>(p.seedsTotal);
    const auto filled = static_cast<int>(frac * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    const double rate = p.seconds > 0 ? static_cast<double>(p.seedsComputed) / p.seconds : 0;
    const std::string eta = rate > 0 ? clock(static_cast<double>(p.seedsTotal - p.seedsDone) / rate) : "?";
    std::fprintf(stderr, "\r[%s] %llu/%llu chunks, %llu/%llu seeds, %.1f seeds/s, ETA %s\x1b[K", bar.c_str(),
                 static_cast<unsigned long long>(p.chunksDone), static_cast<unsigned long long>(p.chunksTotal),
                 static_cast<unsigned long long>(p.seedsDone), static_cast<unsigned long long>(p.seedsTotal), rate,
                 eta.c_str());
    std::fflush(stderr);
  }
  void end() {
    if (drawn_) std::fprintf(stderr, "\n");
  }

 private:
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_;
};
}  // namespace

Action addSweep(CLI::App& app, const std::vector<std::string>& argv) {
  auto o = std::make_shared<SweepCommandOptions>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run every (scenario, agent) of a plan over its seeds as resumable chunk files (merge them with merge)");
  cmd->add_option("--plan", o->plan, "Plan file, e.g. reproduce/figures.toml")->required();
  cmd->add_option("--out", o->out, "Output folder: OUT/<scenario>/<agent>/{manifest.json,chunks/}")->required();
  cmd->add_option("--seeds", o->seeds, "Seed range A-B, inclusive, or 'test' (default: the plan's seeds)");
  cmd->add_option("--shard", o->shard, "Run only the chunks i, i+N, i+2N, ... of the plan (0 <= i < N)")
      ->capture_default_str();
  addThreadsFlag(cmd, o->threads);
  cmd->add_option("--set", o->sets, "Override a parameter for every pair, key=value; repeatable");
  addSpecFlag(cmd, o->spec);
  // For the tests: an interruption at a known point, as a kill would leave it.
  const CLI::Option* stopAfter = addNumberOption(cmd, "--stop-after-chunks", o->stopAfterChunks, "")->group("");
  return [o, argv, stopAfter]() -> int {
    const int threads = resolveThreads(o->threads, "--threads");
    if (stopAfter->count() > 0) requireAtLeastOne(o->stopAfterChunks, "--stop-after-chunks");  // 0 would be "never"
    SweepOptions s;
    s.specDir = specDir(o->spec);
    const Plan plan = loadPlan(o->plan, s.specDir);
    s.out = o->out;
    s.seeds = planSeeds(plan, o->seeds, "--seeds");
    s.shard = parseShard(o->shard, "--shard");
    s.threads = threads;
    s.sets = o->sets;
    s.argv = withoutShardFlag(argv);
    s.stopAfterChunks = o->stopAfterChunks;

    const bool tty = ::isatty(2) != 0;
    ProgressBar bar;
    SweepProgressFn progress;
    if (tty) progress = [&bar](const SweepProgress& p) { bar.draw(p, p.chunksDone == p.chunksTotal); };
    const SweepNoticeFn notice = [&bar, tty](const std::string& what) {
      if (tty) bar.end();
      std::fprintf(stderr, "twofacets: %s\n", what.c_str());
    };
    const SweepSummary r = runSweep(plan, s, progress, notice);
    bar.end();
    std::fprintf(stderr, "sweep: shard %s: %llu chunks of %zu pairs, %llu computed now (%llu seeds, %.1f s), %llu found\n",
                 o->shard.c_str(), static_cast<unsigned long long>(r.chunks), r.pairs,
                 static_cast<unsigned long long>(r.computed), static_cast<unsigned long long>(r.seedsComputed),
                 r.seconds, static_cast<unsigned long long>(r.found));
    if (r.stopped) {
      std::fprintf(stderr, "sweep: stopped after %llu chunks (--stop-after-chunks); run again to finish\n",
                   static_cast<unsigned long long>(r.computed));
      return 3;
    }
    return 0;
  };
}

}  // namespace twofacets::cli
