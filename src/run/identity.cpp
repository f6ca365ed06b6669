#include "run/identity.hpp"

#include <filesystem>
#include <map>

#include "core/files.hpp"
#include "core/seal.hpp"

namespace twofacets {

std::string runParamsSha256(const RunConfig& c) {
  InputsHash h;
  h.add("format", "twofacets run params v1");
  h.add("scenario", c.scenario.name).add("agent", c.agent.name).add("root_seed", std::to_string(c.rootSeed));
  for (const auto& [k, s] : c.agentLayer.settings.entries()) h.add("agent." + k, formatValue(s.value));
  for (const auto& [k, s] : c.scenarioLayer.settings.entries()) h.add("scenario." + k, formatValue(s.value));
  // By file name, sorted: the same mazes in another checkout give the same identity.
  std::map<std::string, std::string> mazes;
  for (const auto& f : c.files)
    if (std::filesystem::path(f).extension() == ".maze")
      mazes[std::filesystem::path(f).filename().string()] = sha256File(f, kSpecFileLimit);
  for (const auto& [name, sha] : mazes) h.add("maze:" + name, sha);
  return h.hex();
}

}  // namespace twofacets
