// twofacets curves: per-epoch mean, median and IQM with bootstrap bands, for the figures.
#include <filesystem>

#include "claims/curves.hpp"
#include "claims/root_seed.hpp"
#include "cli/commands.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "run/output.hpp"

namespace twofacets::cli {

namespace {
struct CurvesOptions {
  std::string results, out, spec;
  int threads = 0;
  std::size_t replicates = 2000;
};
}  // namespace

Action addCurves(CLI::App& app) {
  auto o = std::make_shared<CurvesOptions>();
  auto* cmd = app.add_subcommand(
      "curves", "Per-epoch mean, median and IQM of steps and estimation error with 95% bootstrap bands over seeds");
  cmd->add_option("--results", o->results, "Results folder holding <scenario>/<agent>/epochs.csv")->required();
  cmd->add_option("--out", o->out, "Output folder: <scenario>/<agent>/curves.csv")->required();
  cmd->add_option("--replicates", o->replicates, "Bootstrap replicates")->capture_default_str();
  cmd->add_option("--spec", o->spec, "Spec folder for run.toml's root seed (default: $TWOFACETS_SPEC_DIR or the source tree's spec/)");
  cmd->add_option("--threads", o->threads, "Worker threads over epochs (0: all cores); results do not depend on it")->capture_default_str();
  return [o]() -> int {
    const int threads = resolveThreads(o->threads, "--threads");
    if (o->replicates < 1) throw InputError("--replicates: must be >= 1");
    const std::string spec = o->spec.empty() ? defaultSpecDir() : o->spec;
    const std::uint64_t root = claims::readRootSeed(spec);
    const auto found = claims::findResults(o->results);
    if (found.empty()) throw InputError("--results " + o->results + ": no <scenario>/<agent>/epochs.csv found");
    claims::CurveOptions options;
    options.replicates = o->replicates;
    options.threads = threads;
    for (const auto& [scenario, agent] : found) {
      const auto table = claims::readEpochTable(claims::epochsPath(o->results, scenario, agent), scenario, agent);
      // Stream: makeStream(root, "curves", "<scenario>/<agent>", 0).
      Rng rng = makeStream(root, "curves", scenario + "/" + agent, 0);
      const auto rows = claims::computeCurves(table, options, rng);
      const std::string folder = o->out + "/" + scenario + "/" + agent;
      std::error_code ec;
      std::filesystem::create_directories(folder, ec);
      if (ec || !std::filesystem::is_directory(folder)) throw InputError("--out " + o->out + ": cannot create " + folder);
      writeFileAtomic(folder + "/curves.csv", claims::curvesCsv(rows));
    }
    return 0;
  };
}

}  // namespace twofacets::cli
