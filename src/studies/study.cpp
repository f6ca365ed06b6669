#include "studies/study.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "claims/claims_file.hpp"
#include "claims/root_seed.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "run/chunks.hpp"
#include "run/plan.hpp"
#include "studies/entry.hpp"

namespace twofacets::study {

Files Study::plan(const TexFlags&) const { return {}; }

std::string specOf(const std::string& specFlag) { return specFlag.empty() ? defaultSpecDir() : specFlag; }

std::string claimsFileOf(const RunFlags& flags) {
  return flags.claims.empty() ? specOf(flags.spec) + "/claims.toml" : flags.claims;
}

claims::ClaimsFile paperClaimsOf(const RunFlags& flags, const std::string& family) {
  return claims::asExploratory(claims::paperFamily(claims::readClaimsFile(claimsFileOf(flags))), family);
}

namespace {

std::vector<std::string> withoutShard(const std::vector<std::string>& argv) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] == "--shard") ++i;
    else if (argv[i].rfind("--shard=", 0) != 0) out.push_back(argv[i]);
  }
  return out;
}

}  // namespace

StudyContext contextOf(const RunFlags& f, unsigned uses) {
  StudyContext ctx;
  ctx.specDir = specOf(f.spec);
  if (uses & kUsesFigures) ctx.plan = loadPlan(f.figures, ctx.specDir);
  ctx.threads = f.threads;
  ctx.rootSeed = claims::readRootSeed(ctx.specDir);
  ctx.powerReplicates = f.powerReplicates;
  ctx.argv = f.argv;
  ctx.study = f.study;
  ctx.replace = f.replace;
  if (!f.shard.empty()) {
    ctx.shard = std::make_shared<StudyShard>();
    ctx.shard->shard = parseShard(f.shard, "--shard");
    ctx.shard->command = f.argv.size() > 1 ? f.argv[1] : "study";
    ctx.argv = withoutShard(f.argv);
  }
  if (!std::filesystem::is_regular_file(f.plan)) throw InputError("--plan " + f.plan + ": cannot open file");
  return ctx;
}

StudyReporter stderrReporter() {
  const bool tty = ::isatty(2) != 0;
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  StudyReporter r;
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

}  // namespace twofacets::study
