// twofacets aa: calibration of every claim's test by A-vs-A comparisons (see claims/aa.hpp).
#include "claims/aa.hpp"
#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/parallel.hpp"
#include "claims/report.hpp"
#include "cli/commands.hpp"
#include "io/seal.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "run/output.hpp"

namespace twofacets::cli {

namespace {
struct AaOptions : ResultsFlags {
  std::size_t repeats = 1000;
  std::vector<std::string> families;
};
}  // namespace

Action addAa(CLI::App& app) {
  auto o = std::make_shared<AaOptions>();
  auto* cmd = app.add_subcommand(
      "aa", "A-vs-A calibration: each claim's test on its first agent split into two random halves of seeds");
  addResultsFlags(cmd, *o, "Output CSV, one row per claim", true);
  addNumberOption(cmd, "--repeats", o->repeats, "Random splits per claim")->capture_default_str();
  addThreadsFlag(cmd, o->threads, threadsOver("claims"));
  cmd->add_option("--family", o->families, "Calibrate this family's claims (paper, textbook; repeatable); default: paper");
  return [o]() -> int {
    const ResultsInputs in = resolveResultsFlags(*o, o->repeats, "--repeats", true);
    const int threads = in.threads;
    // The paper's claims unless --family says otherwise (the report's A-vs-A table is the paper's).
    const auto file = o->families.empty() ? claims::paperFamily(in.claims)
                                          : claims::onlyFamilies(in.claims, o->families, "--family");
    const std::uint64_t root = in.rootSeed;
    claims::TableCache cache(o->results, in.expected);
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
    InputsHash inputs;
    inputs.add("format", "twofacets aa v1").add("claims_sha256", file.sha256).add("root_seed", std::to_string(root));
    inputs.add("repeats", std::to_string(o->repeats));
    if (!o->families.empty())
      for (const auto& family : file.selectedFamilies) inputs.add("family", family);
    for (const auto& [path, sha] : cache.hashes()) {
      const bool steps = path.size() >= 9 && path.compare(path.size() - 9, 9, "steps.csv") == 0;
      inputs.add(steps ? "steps_sha256" : "epochs_sha256", sha);
    }
    createParentFolder(o->out, "--out");
    writeFileAtomic(o->out, claims::aaCsv(rows, file.family.alpha, inputs.hex()));
    return 0;
  };
}

}  // namespace twofacets::cli
