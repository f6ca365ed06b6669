// twofacets curves: per-epoch mean, median and IQM with bootstrap bands, for the figures.
#include <filesystem>

#include "claims/curves.hpp"
#include "cli/commands.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "run/output.hpp"

namespace twofacets::cli {

namespace {
struct CurvesOptions : ResultsFlags {
  std::size_t replicates = 2000;
};
}  // namespace

Action addCurves(CLI::App& app) {
  auto o = std::make_shared<CurvesOptions>();
  auto* cmd = app.add_subcommand(
      "curves", "Per-epoch mean, median and IQM of steps and estimation error with 95% bootstrap bands over seeds");
  // The bootstrap's replicates stand between --out and --spec in the help, as they always have.
  addResultsFlag(cmd, o->results);
  cmd->add_option("--out", o->out, "Output folder: <scenario>/<agent>/curves.csv")->required();
  addNumberOption(cmd, "--replicates", o->replicates, "Bootstrap replicates")->capture_default_str();
  addSpecFlag(cmd, o->spec, kRootSeedSpecHelp);
  addExpectedSetsFlag(cmd, *o);
  addThreadsFlag(cmd, o->threads, threadsOver("epochs"));
  return [o]() -> int {
    const ResultsInputs in = resolveResultsFlags(*o, o->replicates, "--replicates", false);
    const int threads = in.threads;
    const std::uint64_t root = in.rootSeed;
    const auto found = claims::findResults(o->results);
    if (found.empty()) throw InputError("--results " + o->results + ": no <scenario>/<agent>/epochs.csv found");
    claims::CurveOptions options;
    options.replicates = o->replicates;
    options.threads = threads;
    // Every pair's curves.csv, or (when one pair fails) none of them.
    StagedFiles staged(o->out);
    for (const auto& [scenario, agent] : found) {
      const auto table = claims::readEpochTable(claims::epochsPath(o->results, scenario, agent), scenario, agent, in.expected);
      // Stream: makeStream(root, "curves", "<scenario>/<agent>", 0).
      Rng rng = makeStream(root, "curves", scenario + "/" + agent, 0);
      const auto rows = claims::computeCurves(table, options, rng);
      InputsHash inputs;
      inputs.add("format", "twofacets curves v1").add("epochs_sha256", table.sha256);
      inputs.add("root_seed", std::to_string(root)).add("replicates", std::to_string(o->replicates));
      staged.add(scenario + "/" + agent + "/curves.csv", claims::curvesCsv(rows, inputs.hex()));
    }
    staged.commit();
    return 0;
  };
}

}  // namespace twofacets::cli
