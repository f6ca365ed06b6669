// twofacets scale: the figures plan's agents on generated N x N mazes with the protocol scaled
// to the side, and the pre-registered claims at scale (reproduce/scale.toml, issue 15 item 3).
#include <chrono>
#include <cstdio>

#include "claims/claims_file.hpp"
#include "core/error.hpp"
#include "run/plan.hpp"
#include "studies/entry.hpp"
#include "studies/robustness/study.hpp"
#include "studies/scale/plan.hpp"
#include "studies/scale/study.hpp"
#include "studies/scale/tex.hpp"
#include "tex/figures.hpp"

namespace twofacets::study {
namespace {

std::vector<std::pair<std::string, std::string>> afterStems(const StudyContext& ctx) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : scenarioMazes(ctx)) out.emplace_back(s.scenario, s.after);
  return out;
}

class Scale final : public Study {
 public:
  std::string_view name() const override { return "scale"; }
  std::string_view summary() const override {
    return "The figures plan's agents on generated N x N mazes with the protocol scaled to the side, and the claims "
           "at scale";
  }
  unsigned uses() const override { return kUsesFigures | kUsesClaims | kUsesShard | kUsesPower | kUsesSeeds; }

  void run(const RunFlags& f) const override {
    // Each side has its own seeds in the plan; only the small set may be asked for instead.
    if (!f.seeds.empty() && f.seeds != "test")
      throw InputError("--seeds " + f.seeds + ": the scale study takes its seeds per side from the plan; only --seeds test");
    StudyContext ctx = contextOf(f, uses());
    const auto family = claims::readClaimsFile(claimsFileOf(f)).family;  // alpha, bootstrap, confidence
    const auto plan = loadScalePlan(f.plan, ctx.plan, afterStems(ctx));
    const auto generator = loadGeneratorSpec(ctx.specDir);
    const auto start = std::chrono::steady_clock::now();
    const auto r = runScale(ctx, plan, generator, family, f.seeds == "test", f.out, stderrReporter());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "scale: %zu runs in %.1f s; tables in %s\n", r.runs.size(), seconds, f.out.c_str());
  }

  Files tex(const TexFlags& f) const override {
    StudyContext ctx;
    ctx.specDir = specOf(f.spec);
    ctx.plan = loadPlan(f.figures, ctx.specDir);
    const auto plan = loadScalePlan(f.plan, ctx.plan, afterStems(ctx));
    return scaleTex(plan, ctx.plan, tex::readLegends(f.legends), f.legends, f.study);
  }
};

}  // namespace

const Study& scaleStudy() {
  static const Scale study;
  return study;
}

}  // namespace twofacets::study
