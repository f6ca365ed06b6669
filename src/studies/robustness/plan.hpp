#pragma once
// reproduce/robustness.toml (the robustness study to the lost Figure 1, A16) and
// spec/mazes/generator.toml (the generator's distribution, G1-G3).
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "claims/claim.hpp"
#include "maze/generate.hpp"
#include "maze/maze.hpp"
#include "run/sweep.hpp"

namespace twofacets::study {

struct GeneratorSpec {
  std::string file, sha256;
  GeneratorParams params;
  std::string framePath;  // the maze whose size, start and goal every triple has
  Maze frame;
};
// Reads SPECDIR/mazes/generator.toml. Throws InputError naming file:line:col.
GeneratorSpec loadGeneratorSpec(const std::string& specDir);

// Y2 (spec/algorithms.md): one constant of spec/claims.toml written from the paper's mazes, as
// `percent` % of the shortest path of the maze named `maze` (a file stem: M1, M2, M3).
enum class DerivedField { optimalSteps, threshold, minEffect };
struct Derivation {
  std::string claim;
  DerivedField field = DerivedField::threshold;
  std::string maze;
  std::int64_t percent = 100;
  std::string where;
  // The words of the claim's statement that quote this constant, as a template with {value},
  // {steps}, {factor} and {bound} (study/statement_quotes.hpp); empty when the statement does
  // not quote it. quotedAt/quotedReference: where the template, filled with claims.toml's
  // values, stands in the statement, and that text (set when the plan is loaded).
  std::string quoted;
  std::string quotedWhere;
  std::size_t quotedAt = 0;
  std::string quotedReference;
};
const char* derivedFieldName(DerivedField f);

struct RobustnessPlan {
  std::string file, sha256;
  std::uint64_t triples = 0;
  std::uint64_t generatorSeed = 0;
  SeedRange seeds;  // per triple
  std::vector<Derivation> derivations;
};

// Reads and checks the plan against the claims file and the maze stems the scenarios use
// (`mazeStems`): unknown keys, claims or fields, a field the claim does not have, a maze no
// scenario uses, a claim/field derived twice, optimal_steps not at 100%, a `quoted` text the
// statement does not hold or a derived constant the statement quotes outside one: InputErrors
// with file:line:col.
RobustnessPlan loadRobustnessPlan(const std::string& path, const claims::ClaimsFile& claims,
                                  const std::vector<std::string>& mazeStems);

// The claims with every derivation applied for shortest paths `lengths` (stem -> steps):
// value = steps * percent / 100, computed as an exact quotient of integers so that the paper's
// mazes give back the very doubles claims.toml holds, and each statement's quoted texts
// written with the values tested (identical text on the paper's mazes). `applied` gets
// "C7.threshold" -> value, and "C7.statement" -> text for every statement that changed.
claims::ClaimsFile deriveClaims(const claims::ClaimsFile& claims, const std::vector<Derivation>& derivations,
                                const std::map<std::string, int>& lengths,
                                std::vector<std::pair<std::string, std::string>>* applied = nullptr);

}  // namespace twofacets::study
