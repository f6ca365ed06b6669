// twofacets mechanism: the claims, the steps over the shortest path and the mechanism probe
// over a grid of temperature floor x gamma (reproduce/mechanism.toml, issue 13 item 3), and the
// most paper-like point confirmed on fresh seeds.
#include <chrono>
#include <cstdio>

#include "io/csv_table.hpp"
#include "io/files.hpp"
#include "io/latex.hpp"
#include "io/seal.hpp"
#include "run/plan.hpp"
#include "studies/entry.hpp"
#include "studies/manifest.hpp"
#include "studies/mechanism/plan.hpp"
#include "studies/mechanism/study.hpp"
#include "studies/mechanism/tex.hpp"

namespace twofacets::study {
namespace {

class Mechanism final : public Study {
 public:
  std::string_view name() const override { return "mechanism"; }
  std::string_view summary() const override {
    return "Count the claims and probe the Boltzmann choice at the floor over a grid of temperature floor x gamma; "
           "confirm the most paper-like point on fresh seeds";
  }
  unsigned uses() const override { return kUsesFigures | kUsesClaims | kUsesShard | kUsesPower | kUsesSeeds; }

  void run(const RunFlags& f) const override {
    StudyContext ctx = contextOf(f, uses());
    ctx.seeds = planSeeds(ctx.plan, f.seeds, "--seeds");
    const auto claimsFile = paperClaimsOf(f, std::string(name()));
    auto plan = loadMechanismPlan(f.plan, ctx);
    // The plan's power replicates unless the flag is given: the study shows counts, which the
    // power does not change.
    if (f.powerGiven) plan.powerReplicates = ctx.powerReplicates;
    const SeedRange fresh = f.seeds == "test" ? plan.confirmTestSeeds : plan.confirmSeeds;
    const auto start = std::chrono::steady_clock::now();
    const auto r = runMechanism(ctx, plan, claimsFile, f.out, stderrReporter(), fresh);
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
                 static_cast<unsigned long long>(ctx.seeds.count()), seconds, f.out.c_str());
  }

  Files tex(const TexFlags& f) const override {
    const auto t = tex::mechanismTex(readStudyTable(f.study, "grid.csv"), readStudyTable(f.study, "pairs.csv"));
    Files files;
    files["mechanism.tex"] = tex::header("Mechanism study", f.study) + t.defs;
    InputsHash inputs;  // gnuplot reads it; the Makefile verifies it first
    inputs.add("format", "twofacets tex mechanism v1");
    for (const char* table : {"/grid.csv", "/pairs.csv"}) inputs.add("table_sha256", sha256File(f.study + table));
    files["fig/mechanism.csv"] = sealCsv(t.heatmap, inputs.hex());
    files["fig/mechanism-panels.gp"] = t.panels;
    return files;
  }
};

}  // namespace

const Study& mechanismStudy() {
  static const Mechanism study;
  return study;
}

}  // namespace twofacets::study
