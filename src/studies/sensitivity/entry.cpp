// twofacets sensitivity: the claims family under each alternative reading of the ambiguity
// register (reproduce/sensitivity.toml), and the post hoc best combination (issue 4 item 6).
#include <chrono>
#include <cstdio>

#include "io/csv_table.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "run/plan.hpp"
#include "studies/entry.hpp"
#include "studies/manifest.hpp"
#include "studies/sensitivity/plan.hpp"
#include "studies/sensitivity/study.hpp"
#include "studies/sensitivity/tex.hpp"
#include "io/latex.hpp"

namespace twofacets::study {
namespace {

class Sensitivity final : public Study {
 public:
  std::string_view name() const override { return "sensitivity"; }
  std::string_view summary() const override {
    return "The claims under each alternative reading of spec/ambiguities.md and the post hoc combination that "
           "reproduces the most claims, confirmed on fresh seeds";
  }
  unsigned uses() const override { return kUsesFigures | kUsesClaims | kUsesShard | kUsesPower | kUsesSeeds; }
  std::vector<StudyOption> options() const override {
    return {{"--confirm-seeds",
             "Seeds A-B for the confirmation of the singled-out readings (default: the plan's [confirm] seeds, or its "
             "test_seeds with --seeds test); must not overlap --seeds"}};
  }

  void run(const RunFlags& f) const override {
    StudyContext ctx = contextOf(f, uses());
    ctx.seeds = planSeeds(ctx.plan, f.seeds, "--seeds");
    const auto claimsFile = paperClaimsOf(f, std::string(name()));
    const auto plan = loadSensitivityPlan(f.plan, ctx);
    const auto given = f.options.find("--confirm-seeds");
    const SeedRange fresh = given != f.options.end() ? parseSeedRange(given->second, "--confirm-seeds")
                            : f.seeds == "test"      ? plan.confirm.testSeeds
                                                     : plan.confirm.seeds;
    const auto start = std::chrono::steady_clock::now();
    const auto r = runSensitivity(ctx, plan, claimsFile, f.out, stderrReporter(), fresh);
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
    std::printf("note: %s\n", kPostHocNote);
    std::fprintf(stderr, "sensitivity: %zu readings, %llu seeds each, %.1f s; tables in %s\n", plan.readings.size(),
                 static_cast<unsigned long long>(ctx.seeds.count()), seconds, f.out.c_str());
  }

  Files tex(const TexFlags& f) const override {
    Files files;
    const auto t = tex::sensitivityTex(readStudyTable(f.study, "readings.csv"), readStudyTable(f.study, "table.csv"));
    files["sensitivity.tex"] = tex::header("Sensitivity study", f.study) + t.defs;
    files["sensitivity-table.tex"] = tex::header("Rows: readings", f.study + "/readings.csv") + t.table;
    const auto c = tex::confirmTex(readStudyTable(f.study, "confirm.csv"), readStudyTable(f.study, "confirm-verdicts.csv"));
    files["sensitivity-confirm.tex"] =
        tex::header("Rows: readings confirmed on fresh seeds (Y1a)", f.study + "/confirm.csv") + c.table;
    files["sensitivity.tex"] += c.defs;
    // gnuplot reads it; the Makefile verifies it first, like every table the figures read.
    InputsHash inputs;
    inputs.add("format", "twofacets tex sensitivity v1");
    for (const char* table : {"/readings.csv", "/table.csv"}) inputs.add("table_sha256", sha256File(f.study + table));
    files["fig/sensitivity.csv"] = sealCsv(t.heatmap, inputs.hex());
    return files;
  }
};

}  // namespace

const Study& sensitivityStudy() {
  static const Sensitivity study;
  return study;
}

}  // namespace twofacets::study
