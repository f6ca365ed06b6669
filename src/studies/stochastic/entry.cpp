// twofacets stochastic: the claims, the paper's Figure 8 and the detectors' false alarms in
// slippery mazes, one point per slip probability of reproduce/stochastic.toml (issue 15 item 1).
#include <chrono>
#include <cstdio>

#include "io/csv_table.hpp"
#include "io/latex.hpp"
#include "run/plan.hpp"
#include "studies/entry.hpp"
#include "studies/manifest.hpp"
#include "studies/stochastic/plan.hpp"
#include "studies/stochastic/study.hpp"
#include "studies/stochastic/tex.hpp"

namespace twofacets::study {
namespace {

class Stochastic final : public Study {
 public:
  std::string_view name() const override { return "stochastic"; }
  std::string_view summary() const override {
    return "The figures plan's pairs in slippery mazes (E3) at each slip of the plan: the claims, Figure 8 and the "
           "detectors' false alarms";
  }
  unsigned uses() const override { return kUsesFigures | kUsesClaims | kUsesShard | kUsesPower | kUsesSeeds; }

  void run(const RunFlags& f) const override {
    StudyContext ctx = contextOf(f, uses());
    ctx.seeds = planSeeds(ctx.plan, f.seeds, "--seeds");
    const auto claimsFile = paperClaimsOf(f, std::string(name()));
    auto plan = loadStochasticPlan(f.plan, ctx);
    if (f.powerGiven) plan.powerReplicates = ctx.powerReplicates;
    const auto start = std::chrono::steady_clock::now();
    const auto r = runStochastic(ctx, plan, claimsFile, f.out, stderrReporter());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%-8s %10s %14s %12s\n", "slip", "reproduced", "not_reproduced", "inconclusive");
    for (const auto& p : r.points)
      std::printf("%-8s %10d %14d %12d\n", p.slip.text.c_str(), p.counts.reproduced, p.counts.notReproduced,
                  p.counts.inconclusive);
    std::fprintf(stderr, "stochastic: %zu points, %llu seeds each, %.1f s; tables in %s\n", r.points.size(),
                 static_cast<unsigned long long>(ctx.seeds.count()), seconds, f.out.c_str());
  }

  Files tex(const TexFlags& f) const override {
    const auto t = tex::stochasticTex(readStudyTable(f.study, "table.csv"), readStudyTable(f.study, "verdicts.csv"),
                                      readStudyTable(f.study, "alarms.csv"));
    Files files;
    files["stochastic.tex"] = tex::header("Stochastic mazes", f.study) + t.defs;
    files["stochastic-verdicts.tex"] = tex::header("Rows: verdicts at each slip", f.study + "/verdicts.csv") + t.verdicts;
    files["stochastic-alarms.tex"] = tex::header("Rows: false alarms", f.study + "/alarms.csv") + t.alarms;
    files["stochastic-counts.tex"] = tex::header("Rows: the five verdicts' counts at each slip", f.study + "/verdicts.csv") + t.counts;
    return files;
  }
};

}  // namespace

const Study& stochasticStudy() {
  static const Stochastic study;
  return study;
}

}  // namespace twofacets::study
