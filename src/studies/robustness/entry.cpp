// twofacets robustness: the claims family on generated maze triples in place of the lost
// Figure 1 (reproduce/robustness.toml, issue 4 item 7).
#include <charconv>
#include <chrono>
#include <cstdio>

#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "io/latex.hpp"
#include "studies/entry.hpp"
#include "studies/manifest.hpp"
#include "studies/robustness/plan.hpp"
#include "studies/robustness/study.hpp"
#include "studies/robustness/tex.hpp"

namespace twofacets::study {
namespace {

class Robustness final : public Study {
 public:
  std::string_view name() const override { return "robustness"; }
  std::string_view summary() const override {
    return "The claims on generated (M1, M2, M3) triples; the share of triples reproducing each claim";
  }
  unsigned uses() const override { return kUsesFigures | kUsesClaims | kUsesShard | kUsesPower | kUsesSeeds; }
  std::vector<StudyOption> options() const override {
    return {{"--triples", "Number of generated triples, >= 1 (default: the plan's)"}};
  }

  void run(const RunFlags& f) const override {
    std::uint64_t triples = 0;
    const auto given = f.options.find("--triples");
    if (given != f.options.end()) {
      // Given or not, not a sentinel: --triples 0 is refused, not read as the plan's count.
      const std::string& t = given->second;
      const auto r = std::from_chars(t.data(), t.data() + t.size(), triples);
      if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
        throw InputError("--triples " + t + ": expected a whole number >= 1");
      if (triples < 1) throw InputError("--triples " + t + ": must be >= 1");
    }
    StudyContext ctx = contextOf(f, uses());
    const auto claimsFile = paperClaimsOf(f, std::string(name()));
    const auto scenarios = scenarioMazes(ctx);
    const auto plan = loadRobustnessPlan(f.plan, claimsFile, mazeStems(scenarios));
    ctx.seeds = f.seeds.empty() ? plan.seeds : planSeeds(ctx.plan, f.seeds, "--seeds");
    const std::uint64_t n = triples > 0 ? triples : plan.triples;
    const auto generator = loadGeneratorSpec(ctx.specDir);
    const auto start = std::chrono::steady_clock::now();
    const auto r = runRobustness(ctx, plan, generator, claimsFile, n, f.out, stderrReporter());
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
                 f.out.c_str());
  }

  Files tex(const TexFlags& f) const override {
    return {{"robustness.tex",
             tex::header("Robustness study", f.study) + tex::robustnessTex(readStudyTable(f.study, "shares.csv"))}};
  }
};

}  // namespace

const Study& robustnessStudy() {
  static const Robustness study;
  return study;
}

}  // namespace twofacets::study
