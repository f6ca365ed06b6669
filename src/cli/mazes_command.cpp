// twofacets maze generate: maze triples drawn by the generator of spec/algorithms.md G1-G3.
#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "io/staged_files.hpp"
#include "studies/robustness/study.hpp"

namespace twofacets::cli {
namespace {

// The suite's own names (locks, an interrupted write's staging folder) start with '.'.
void refuseFolderWithFiles(const std::string& out) {
  std::error_code ec;
  if (!std::filesystem::exists(out, ec)) return;
  if (!std::filesystem::is_directory(out, ec)) throw InputError("--out " + out + ": not a folder");
  for (const auto& e : std::filesystem::directory_iterator(out, ec))
    if (e.path().filename().string().rfind('.', 0) != 0)
      throw InputError("--out " + out + ": the folder already holds " + e.path().filename().string() +
                       "; maze generate writes only into a new or empty folder (choose another, or empty it)");
  if (ec) throw InputError("--out " + out + ": cannot list the folder: " + ec.message());
}

}  // namespace

MazeGenerate addMazeGenerate(CLI::App* maze) {
  struct Flags {
    std::int64_t count = 0;
    std::uint64_t seed = 0;
    std::int64_t size = 0;
    std::string out, spec;
  };
  auto f = std::make_shared<Flags>();
  auto* cmd = maze->add_subcommand("generate", "Write N generated (M1, M2, M3) triples as OUT/<k>/{M1,M2,M3}.maze");
  addNumberOption(cmd, "--count", f->count, "Number of triples")->required();
  addNumberOption(cmd, "--seed", f->seed, "Generator seed; triple k depends only on it and k")->required();
  const CLI::Option* sizeFlag = addNumberOption(
      cmd, "--size", f->size, "Side N of an N x N frame (G4: odd, 7-63; default: the frame of generator.toml)");
  cmd->add_option("--out", f->out, "Output folder")->required();
  addSpecFlag(cmd, f->spec, "Spec folder holding mazes/generator.toml (default: $TWOFACETS_SPEC_DIR or spec/)");
  return {cmd, [f, sizeFlag]() -> int {
            if (f->count < 1) throw InputError("--count " + std::to_string(f->count) + ": must be >= 1");
            const bool sized = sizeFlag->count() > 0;
            if (sized) (void)squareFrame(f->size, "--size");  // G4: a bad side is refused before anything is drawn
            const int side = static_cast<int>(f->size);
            const auto g = study::loadGeneratorSpec(specDir(f->spec));
            refuseFolderWithFiles(f->out);
            // Every triple is drawn and checked (G6) before the first file is written.
            std::vector<MazeTriple> triples;
            for (std::int64_t k = 0; k < f->count; ++k) {
              const auto index = static_cast<std::uint64_t>(k);
              if (sized) {
                triples.push_back(generateSizedTriple(side, g.params, f->seed, index));
              } else {
                Rng rng = tripleStream(f->seed, index);
                triples.push_back(generateTriple(g.frame, g.params, rng));
                requireGeneratorRules(g.frame, triples.back(), "generated triple " + std::to_string(k));
              }
            }
            // Every triple or none, into a folder that holds none yet: triples already there (of
            // another seed or count) are never overwritten, in part or whole.
            StagedFiles staged(f->out);
            for (std::size_t k = 0; k < triples.size(); ++k)
              for (auto& [name, text] : study::tripleFiles(triples[k], k, f->seed))
                staged.add(std::to_string(k) + "/" + name, std::move(text));
            staged.commit([&] { refuseFolderWithFiles(f->out); });
            std::fprintf(stderr, "maze generate: %lld triples in %s (generator %s)\n", static_cast<long long>(f->count),
                         f->out.c_str(), g.file.c_str());
            return 0;
          }};
}

}  // namespace twofacets::cli
