#include "config/spec.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "core/error.hpp"

namespace twofacets {
namespace fs = std::filesystem;

std::string defaultSpecDir() {
  if (const char* env = std::getenv("TWOFACETS_SPEC_DIR"); env && *env) return env;
  return TWOFACETS_DEFAULT_SPEC_DIR;
}

std::vector<std::string> knownNames(const std::string& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.path().extension() == ".toml" && e.path().stem() != "base") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

Layered loadLayer(const std::string& folder, const std::string& arg, const std::string& flag,
                  const char* what) {
  const std::string base = folder + "/base.toml";
  std::string file;
  const bool looksLikePath = arg.find('/') != std::string::npos || fs::path(arg).extension() == ".toml";
  if (looksLikePath) {
    if (!fs::is_regular_file(arg)) throw InputError(flag + ": no such file '" + arg + "'");
    file = arg;
  } else {
    file = folder + "/" + arg + ".toml";
    if (arg == "base" || !fs::is_regular_file(file)) {
      std::string known;
      for (const auto& n : knownNames(folder)) known += (known.empty() ? "" : ", ") + n;
      throw InputError(flag + ": unknown " + what + " '" + arg + "' (known: " + known + ")");
    }
  }
  const std::string name = fs::path(file).stem().string();
  if (const std::string why = nameProblem(name); !why.empty())
    throw InputError(flag + " " + arg + ": the " + what + "'s " + why + " (spec/algorithms.md R1)");
  Layered l{name, Settings::fromFile(base), {base, file}, {}};
  Settings upper = Settings::fromFile(file);
  if (std::string_view(what) == "scenario") l.agentOverlay = upper.takePrefix("agent.");
  l.settings.overlay(upper);
  return l;
}

}  // namespace

Layered loadAgentSettings(const std::string& specDir, const std::string& arg, const std::string& flag) {
  return loadLayer(specDir + "/agents", arg, flag, "agent preset");
}

Layered loadScenarioSettings(const std::string& specDir, const std::string& arg, const std::string& flag) {
  return loadLayer(specDir + "/scenarios", arg, flag, "scenario");
}

void applySets(const std::vector<std::string>& sets, Layered& agent, Layered& scenario) {
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + s + ": expected key=value");
    const std::string key = s.substr(0, eq), value = s.substr(eq + 1);
    if (!agent.settings.trySet(key, value) && !scenario.settings.trySet(key, value))
      throw InputError("--set " + s + ": unknown key '" + key + "'");
  }
}

RunConfig resolveRun(const std::string& specDir, const std::string& scenarioArg,
                     const std::string& agentArg, const std::vector<std::string>& sets) {
  return resolveRunWith(specDir, scenarioArg, loadAgentSettings(specDir, agentArg, "--agent"), sets);
}

Layered baseAgentLayer(const std::string& specDir, const std::string& name) {
  const std::string base = specDir + "/agents/base.toml";
  return {name, Settings::fromFile(base), {base}, {}};
}

RunConfig resolveRunWith(const std::string& specDir, const std::string& scenarioArg, Layered agentLayer,
                         const std::vector<std::string>& sets) {
  RunConfig c{{}, {}, std::move(agentLayer), loadScenarioSettings(specDir, scenarioArg, "--scenario"), 0, {}};
  c.agentLayer.settings.overlay(c.scenarioLayer.agentOverlay);  // P5: the scenario's protocol
  applySets(sets, c.agentLayer, c.scenarioLayer);
  c.agent = agentFromSettings(c.agentLayer.name, c.agentLayer.settings);
  c.scenario = scenarioFromSettings(c.scenarioLayer.name, c.scenarioLayer.settings);
  const std::string runFile = specDir + "/run.toml";
  const Settings run = Settings::fromFile(runFile);
  const long long root = run.integer("run.root_seed");
  if (root < 0) run.reject("run.root_seed", "must be >= 0");
  c.rootSeed = static_cast<std::uint64_t>(root);
  c.files = c.agentLayer.files;
  c.files.insert(c.files.end(), c.scenarioLayer.files.begin(), c.scenarioLayer.files.end());
  c.files.push_back(runFile);
  c.files.push_back(c.scenario.mazeBefore);
  if (!c.scenario.mazeAfter.empty()) c.files.push_back(c.scenario.mazeAfter);
  return c;
}

}  // namespace twofacets
