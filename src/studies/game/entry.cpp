// twofacets game: the coordination game of the paper's reference [9] (issue 15 item 2,
// spec/algorithms.md W1-W9): every agent of reproduce/game.toml against the switching opponent,
// the per-round curves, per-seed summaries, claims and manifest (run); the report's LaTeX and
// the figure's panel scripts from them (tex).
#include <filesystem>

#include "claims/root_seed.hpp"
#include "core/error.hpp"
#include "studies/entry.hpp"
#include "studies/game/study.hpp"
#include "studies/game/tex.hpp"
#include "tex/figures.hpp"

namespace twofacets::study {
namespace {

class Game final : public Study {
 public:
  std::string_view name() const override { return "game"; }
  std::string_view summary() const override {
    return "The repeated coordination game against a switching opponent (W1-W9): rounds.csv, seeds.csv, claims.csv, "
           "manifest.json in --out";
  }
  unsigned uses() const override { return kUsesPower | kUsesSeeds; }

  void run(const RunFlags& f) const override {
    const std::string spec = specOf(f.spec);
    const game::GamePlan plan = game::loadGamePlan(f.plan, spec);
    const SeedRange seeds = f.seeds.empty()      ? plan.seeds
                            : f.seeds == "test" ? plan.testSeeds
                                                : parseSeedRange(f.seeds, "--seeds");
    if (seeds.count() < 2) throw InputError("--seeds " + f.seeds + ": at least 2 seeds (the bands are over seeds)");
    const auto refuseHeld = [&f]() {
      if (!f.replace && std::filesystem::exists(f.out + "/manifest.json"))
        throw InputError("--out " + f.out + ": holds a study (manifest.json); use --replace to replace it");
    };
    refuseHeld();
    game::StudyOptions options{claims::readRootSeed(spec), f.threads, f.powerReplicates};
    std::vector<game::AgentResult> results;
    for (const auto& name : plan.agents)
      results.push_back(game::playAgent(plan, game::resolveGameAgent(spec, name, plan.game), seeds, options));
    writeFiles(f.out, game::gameStudyFiles(plan, results, options, seeds, f.argv, spec), refuseHeld);
  }

  Files tex(const TexFlags& f) const override {
    const game::GamePlan plan = game::loadGamePlan(f.plan, specOf(f.spec));
    return game::gameTexFiles(plan, f.study, tex::readLegends(f.legends), f.legends);
  }
};

}  // namespace

const Study& gameStudy() {
  static const Game study;
  return study;
}

}  // namespace twofacets::study
