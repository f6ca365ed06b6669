#include "studies/robustness/plan.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/number.hpp"
#include "run/output.hpp"
#include "studies/robustness/statement_quotes.hpp"
#include "studies/plan_fields.hpp"

namespace twofacets::study {

GeneratorSpec loadGeneratorSpec(const std::string& specDir) {
  GeneratorSpec g;
  g.file = specDir + "/mazes/generator.toml";
  const toml::value root = parseTomlFile(g.file, g.file + ": cannot open the maze generator's parameters");
  const TomlTable t{root, g.file, "the generator file"};
  t.allowOnly({"frame", "block_probability", "reopen_probability", "max_attempts"});
  g.sha256 = sha256File(g.file);
  g.framePath = (std::filesystem::path(g.file).parent_path() / t.text("frame")).string();
  g.frame = loadMaze(g.framePath);
  g.params.blockProbability = t.number("block_probability", 0.0, 1.0);
  g.params.reopenProbability = t.number("reopen_probability", 0.0, 1.0);
  g.params.maxAttempts = static_cast<int>(t.integer("max_attempts", 1, 100'000'000));
  return g;
}

const char* derivedFieldName(DerivedField f) {
  switch (f) {
    case DerivedField::optimalSteps: return "optimal_steps";
    case DerivedField::threshold: return "threshold";
    case DerivedField::minEffect: return "min_effect";
  }
  return "?";
}

namespace {

const claims::Claim* findClaim(const claims::ClaimsFile& file, const std::string& id) {
  for (const auto& c : file.claims)
    if (c.id == id) return &c;
  return nullptr;
}

Derivation readDerivation(const TomlTable& t, const claims::ClaimsFile& claims, const std::vector<std::string>& stems) {
  t.allowOnly({"claim", "field", "maze", "percent", "quoted"});
  Derivation d;
  d.where = tomlWhere(t.value, t.file);
  d.claim = t.text("claim");
  const claims::Claim* c = findClaim(claims, d.claim);
  if (!c) t.fail(t.get("claim"), "claim '" + d.claim + "' is not in " + claims.path);
  const std::string field = t.text("field");
  if (field == "optimal_steps") d.field = DerivedField::optimalSteps;
  else if (field == "threshold") d.field = DerivedField::threshold;
  else if (field == "min_effect") d.field = DerivedField::minEffect;
  else t.fail(t.get("field"), "field must be optimal_steps, threshold or min_effect, not '" + field + "'");
  if (d.field == DerivedField::optimalSteps && c->summary != claims::Summary::adaptationEpoch)
    t.fail(t.get("field"), "claim " + d.claim + " has no optimal_steps (its summary is not adaptation_epoch)");
  if (d.field == DerivedField::threshold && c->kind != claims::Kind::threshold)
    t.fail(t.get("field"), "claim " + d.claim + " has no threshold (its kind is not threshold)");
  d.maze = t.text("maze");
  if (std::find(stems.begin(), stems.end(), d.maze) == stems.end()) {
    std::string list;
    for (const auto& s : stems) list += (list.empty() ? "" : ", ") + s;
    t.fail(t.get("maze"), "maze '" + d.maze + "' is used by no scenario of the plan (used: " + list + ")");
  }
  d.percent = t.integer("percent", 1, 1000);
  if (d.field == DerivedField::optimalSteps && d.percent != 100)
    t.fail(t.get("percent"), "optimal_steps is a path length: percent must be 100");
  if (t.has("quoted")) {
    d.quoted = t.text("quoted");
    d.quotedWhere = tomlWhere(t.get("quoted"), t.file);
  }
  return d;
}

}  // namespace

RobustnessPlan loadRobustnessPlan(const std::string& path, const claims::ClaimsFile& claims,
                                  const std::vector<std::string>& mazeStems) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the robustness plan"};
  t.allowOnly({"triples", "generator_seed", "seeds", "derive"});
  RobustnessPlan plan;
  plan.file = path;
  plan.sha256 = sha256File(path);
  plan.triples = static_cast<std::uint64_t>(t.integer("triples", 1, 1'000'000));
  plan.generatorSeed = static_cast<std::uint64_t>(t.integer("generator_seed", 0, INT64_MAX));
  plan.seeds = t.seedRange("seeds");
  std::set<std::string> seen;
  for (const auto* v : t.tables("derive")) {
    plan.derivations.push_back(readDerivation(TomlTable{*v, path, "[[derive]]"}, claims, mazeStems));
    const auto& d = plan.derivations.back();
    if (!seen.insert(d.claim + "." + derivedFieldName(d.field)).second)
      throw InputError(d.where + ": " + d.claim + "." + derivedFieldName(d.field) + " is derived twice");
  }
  locateQuotes(plan.derivations, claims);
  return plan;
}

claims::ClaimsFile deriveClaims(const claims::ClaimsFile& claims, const std::vector<Derivation>& derivations,
                                const std::map<std::string, int>& lengths,
                                std::vector<std::pair<std::string, std::string>>* applied) {
  claims::ClaimsFile out = claims;
  for (const auto& d : derivations) {
    const auto len = lengths.find(d.maze);
    if (len == lengths.end() || len->second <= 0)
      throw InputError(d.where + ": no shortest path length for maze " + d.maze);
    const std::int64_t scaled = static_cast<std::int64_t>(len->second) * d.percent;
    const double value = static_cast<double>(scaled) / 100.0;  // exact operands: correctly rounded
    for (auto& c : out.claims) {
      if (c.id != d.claim) continue;
      if (d.field == DerivedField::optimalSteps) c.optimalSteps = static_cast<int>(scaled / 100);
      else if (d.field == DerivedField::threshold) c.threshold = value;
      else c.minEffect = value;
    }
    if (applied) applied->emplace_back(d.claim + "." + derivedFieldName(d.field), formatDouble(value));
  }
  for (auto& c : out.claims) {
    std::string statement = quotedStatement(c, derivations, lengths);
    if (statement == c.statement) continue;
    c.statement = std::move(statement);
    if (applied) applied->emplace_back(c.id + ".statement", c.statement);
  }
  return out;
}

}  // namespace twofacets::study
