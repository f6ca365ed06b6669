// twofacets cross: the cross-comparison of issue 14 (reproduce/cross.toml): the paper's claims
// on S1 and S2 with a textbook learner in the place of RBE, DAE or RB-DAE.
#include <optional>

#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "claims/claims_file.hpp"
#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "study/cross.hpp"

namespace twofacets::cli {

namespace {
struct CrossOptions : ResultsFlags {
  std::string plan = "reproduce/cross.toml", verdicts, tex;
  std::size_t powerReplicates = 2000;
};
}  // namespace

Action addCross(CLI::App& app) {
  auto o = std::make_shared<CrossOptions>();
  auto* cmd = app.add_subcommand(
      "cross", "The paper's claims with a textbook learner in place of RBE, DAE or RB-DAE (reproduce/cross.toml)");
  cmd->add_option("--plan", o->plan, "The cross-comparison plan")->capture_default_str();
  addResultsFlags(cmd, *o, "Verdicts CSV of the substituted claims; a .json sidecar is written next to it", true);
  cmd->add_option("--verdicts", o->verdicts, "The paper's claims.csv, for the table's paper column (with --tex)");
  cmd->add_option("--tex", o->tex, "Also write the report's table (needs --verdicts)");
  addThreadsFlag(cmd, o->threads, threadsOver("the substituted claims"));
  addPowerReplicatesFlag(cmd, o->powerReplicates);
  return [o]() -> int {
    if (!o->tex.empty() && o->verdicts.empty()) throw InputError("--tex " + o->tex + ": needs --verdicts (the paper's claims.csv)");
    const ResultsInputs in = resolveResultsFlags(*o, o->powerReplicates, "--power-replicates", true);
    const study::CrossPlan plan = study::loadCrossPlan(o->plan, specDir(o->spec));
    const claims::ClaimsFile swapped = claims::asExploratory(study::crossClaims(in.claims, plan), "cross");
    std::optional<twofacets::CsvTable> paper;
    if (!o->verdicts.empty()) paper = twofacets::readCsvTable(o->verdicts);  // before any work: a bad file fails fast
    claims::EvaluateOptions options;
    options.rootSeed = in.rootSeed;
    options.powerReplicates = o->powerReplicates;
    options.threads = in.threads;
    options.mde = false;  // exploratory: the power at the stated alternative is enough
    const auto ev = claims::evaluateClaims(swapped, o->results, options);
    const std::string csv = claims::claimsCsv(ev);
    std::string table;  // made before anything is written: a bad --verdicts leaves no output
    if (paper) table = study::crossTableTex(plan, *paper, twofacets::csvTableOf(std::string(unsealCsv(csv, o->out).body), o->out));
    createParentFolder(o->out, "--out");
    if (!o->tex.empty()) createParentFolder(o->tex, "--tex");
    writeFilesTogether({{o->out, csv}, {claims::sidecarPath(o->out), claims::claimsJson(ev)}});
    // The report's table may live in another folder (the report's gen/); it is written last, so
    // a table on disk always has its cross.csv beside the results.
    if (paper) writeFileAtomic(o->tex, table);
    return 0;
  };
}

}  // namespace twofacets::cli
