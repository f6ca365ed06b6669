// twofacets aa: calibration of every claim's test by A-vs-A comparisons (see claims/aa.hpp).
#include "claims/aa.hpp"
#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/parallel.hpp"
#include "claims/report.hpp"
#include "claims/root_seed.hpp"
#include "cli/commands.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "run/output.hpp"

namespace twofacets::cli {

namespace {
struct AaOptions {
  std::string results, claims, out, spec;
  int threads = 0;
  std::size_t repeats = 1000;
};
}  // namespace

Action addAa(CLI::App& app) {
  auto o = std::make_shared<AaOptions>();
  auto* cmd = app.add_subcommand(
      "aa", "A-vs-A calibration: each claim's test on its first agent split into two random halves of seeds");
  cmd->add_option("--results", o->results, "Results folder holding <scenario>/<agent>/epochs.csv")->required();
  cmd->add_option("--claims", o->claims, "Claims file (default: spec/claims.toml)");
  cmd->add_option("--out", o->out, "Output CSV, one row per claim")->required();
  cmd->add_option("--spec", o->spec, "Spec folder for run.toml's root seed (default: $TWOFACETS_SPEC_DIR or the source tree's spec/)");
  cmd->add_option("--repeats", o->repeats, "Random splits per claim")->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads over claims (0: all cores); results do not depend on it")->capture_default_str();
  return [o]() -> int {
    const int threads = resolveThreads(o->threads, "--threads");
    if (o->repeats < 1) throw InputError("--repeats: must be >= 1");
    const std::string spec = o->spec.empty() ? defaultSpecDir() : o->spec;
    const auto file = claims::readClaimsFile(o->claims.empty() ? spec + "/claims.toml" : o->claims);
    const std::uint64_t root = claims::readRootSeed(spec);
    claims::TableCache cache(o->results);
    cache.preload(file.claims, threads);
    std::vector<claims::AaRow> rows;
    std::vector<std::vector<double>> samples;
    for (const auto& c : file.claims) {
      auto group = std::move(claims::claimGroups(c, cache).front());
      if (group.values.size() < 4)
        throw InputError(group.file + ": claim " + c.id + ": A-vs-A needs at least 4 seeds");
      rows.push_back({&c, group.agent, {}});
      samples.push_back(std::move(group.values));
    }
    // Stream of claim X: makeStream(root, "aa", X, 0).
    claims::forEachIndex(rows.size(), threads, [&](std::size_t i) {
      Rng rng = makeStream(root, "aa", rows[i].claim->id, 0);
      rows[i].outcome = claims::aaCheck(*rows[i].claim, samples[i], file.family.alpha, o->repeats, rng);
    });
    createParentFolder(o->out, "--out");
    writeFileAtomic(o->out, claims::aaCsv(rows, file.family.alpha));
    return 0;
  };
}

}  // namespace twofacets::cli
