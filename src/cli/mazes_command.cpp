// twofacets maze generate: maze triples drawn by the generator of spec/algorithms.md G1-G3.
#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "study/robustness.hpp"

namespace twofacets::cli {

MazeGenerate addMazeGenerate(CLI::App* maze) {
  struct Flags {
    std::int64_t count = 0;
    std::uint64_t seed = 0;
    std::string out, spec;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = maze->add_subcommand("generate", "Write N generated (M1, M2, M3) triples as OUT/<k>/{M1,M2,M3}.maze");
  addNumberOption(cmd, "--count", f->count, "Number of triples")->required();
  addNumberOption(cmd, "--seed", f->seed, "Generator seed; triple k depends only on it and k")->required();
  cmd->add_option("--out", f->out, "Output folder")->required();
  addSpecFlag(cmd, f->spec, "Spec folder holding mazes/generator.toml (default: $TWOFACETS_SPEC_DIR or spec/)");
  return {cmd, [f]() -> int {
            if (f->count < 1) throw InputError("--count " + std::to_string(f->count) + ": must be >= 1");
            const auto g = study::loadGeneratorSpec(specDir(f->spec));
            for (std::int64_t k = 0; k < f->count; ++k) {
              Rng rng = tripleStream(f->seed, static_cast<std::uint64_t>(k));
              const MazeTriple t = generateTriple(g.frame, g.params, rng);
              study::writeTriple(f->out + "/" + std::to_string(k), t, static_cast<std::uint64_t>(k), f->seed);
            }
            std::fprintf(stderr, "maze generate: %lld triples in %s (generator %s)\n", static_cast<long long>(f->count),
                         f->out.c_str(), g.file.c_str());
            return 0;
          }};
}

}  // namespace twofacets::cli
