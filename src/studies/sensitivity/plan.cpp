#include "studies/sensitivity/plan.hpp"

#include <algorithm>
#include <set>

#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "run/output.hpp"
#include "run/sweep.hpp"
#include "io/register.hpp"
#include "studies/plan_fields.hpp"

namespace twofacets::study {

bool isExcludedSwitch(const std::string& key) {
  return key == "--seeds" || key == "maze.before" || key == "maze.after" || key.rfind("--", 0) == 0;
}

std::vector<std::string> setKeys(const std::vector<std::string>& sets) {
  std::vector<std::string> keys;
  for (const auto& s : sets) keys.push_back(s.substr(0, s.find('=')));
  return keys;
}

namespace {

const RegisterEntry* findEntry(const std::vector<RegisterEntry>& entries, const std::string& id) {
  for (const auto& e : entries)
    if (e.id == id) return &e;
  return nullptr;
}

bool isRegisterSwitch(const std::vector<RegisterEntry>& entries, const std::string& key) {
  return std::any_of(entries.begin(), entries.end(), [&](const RegisterEntry& e) {
    return std::find(e.switches.begin(), e.switches.end(), key) != e.switches.end();
  });
}

Reading readReading(const TomlTable& t, const std::vector<RegisterEntry>& entries, const StudyContext& ctx) {
  t.allowOnly({"id", "ambiguity", "label", "set"});
  Reading r;
  r.where = tomlWhere(t.value, t.file);
  r.id = t.text("id");
  if (!isFileNameSafe(r.id) || r.id == "default" || r.id == "best" || r.id == "search" || r.id == "paper")
    t.fail(t.get("id"), "reading id '" + r.id +
                            "' must be file-name safe (letters, digits, '.', '_', '-') and not default, best, search or paper");
  r.ambiguity = t.text("ambiguity");
  const RegisterEntry* entry = findEntry(entries, r.ambiguity);
  if (!entry) t.fail(t.get("ambiguity"), "ambiguity '" + r.ambiguity + "' is not an entry of spec/ambiguities.md");
  r.label = t.text("label");
  if (r.label.empty() || r.label.find_first_of("\r\n") != std::string::npos)
    t.fail(t.get("label"), "label must be one non-empty line");
  std::set<std::string> keys;
  for (const auto& [assignment, at] : t.texts("set", false)) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
      t.fail(*at, "'" + assignment + "' is not key=value");
    const std::string key = assignment.substr(0, eq);
    if (isExcludedSwitch(key))
      t.fail(*at, "'" + key + "' is not varied by this study (A15 seeds, A16 mazes: see reproduce/robustness.toml)");
    if (std::find(entry->switches.begin(), entry->switches.end(), key) == entry->switches.end()) {
      std::string list;
      for (const auto& s : entry->switches) list += (list.empty() ? "" : ", ") + s;
      t.fail(*at, "'" + key + "' is not a switch of " + r.ambiguity + " (its switches: " + list + ")");
    }
    if (!keys.insert(key).second) t.fail(*at, "'" + key + "' is set twice in this reading");
    r.sets.push_back(assignment);
  }
  try {
    checkSets(ctx, r.sets);
  } catch (const InputError& e) {
    throw InputError(tomlWhere(t.get("set"), t.file) + ": reading " + r.id + ": " + e.what());
  }
  return r;
}

}  // namespace

SensitivityPlan loadSensitivityPlan(const std::string& path, const StudyContext& ctx) {
  const toml::value root = parseTomlFile(path, "--plan " + path + ": cannot open file");
  const TomlTable t{root, path, "the sensitivity plan"};
  t.allowOnly({"reading", "unvaried", "confirm"});
  const auto entries = readRegister(ctx.specDir);
  SensitivityPlan plan;
  plan.file = path;
  plan.sha256 = sha256File(path);
  std::set<std::string> ids;
  for (const auto* v : t.tables("reading")) {
    plan.readings.push_back(readReading(TomlTable{*v, path, "[[reading]]"}, entries, ctx));
    if (!ids.insert(plan.readings.back().id).second)
      throw InputError(plan.readings.back().where + ": reading id '" + plan.readings.back().id + "' is used twice");
  }
  if (plan.readings.empty()) t.fail(root, "the sensitivity plan needs at least one [[reading]]");
  for (const auto* v : t.tables("unvaried")) {
    const TomlTable u{*v, path, "[[unvaried]]"};
    u.allowOnly({"switch", "why"});
    Unvaried x{u.text("switch"), u.text("why")};
    if (!isRegisterSwitch(entries, x.key)) u.fail(u.get("switch"), "'" + x.key + "' is not a switch of spec/ambiguities.md");
    if (x.why.empty()) u.fail(u.get("why"), "say why the switch is not varied");
    plan.unvaried.push_back(x);
  }
  const TomlTable c{t.get("confirm"), path, "[confirm]"};
  if (!c.value.is_table()) c.fail(c.value, "confirm must be a table: [confirm] seeds = \"A-B\", test_seeds = \"A-B\"");
  c.allowOnly({"seeds", "test_seeds"});
  plan.confirm = {c.seedRange("seeds"), c.seedRange("test_seeds"), tomlWhere(c.value, path)};
  if (plan.confirm.seeds.first <= plan.confirm.testSeeds.last && plan.confirm.testSeeds.first <= plan.confirm.seeds.last)
    c.fail(c.get("test_seeds"), "test_seeds overlaps seeds; keep them apart so neither reuses the other's streams");
  return plan;
}

}  // namespace twofacets::study
