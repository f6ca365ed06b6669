#include "run/identity.hpp"

#include <filesystem>

#include "io/files.hpp"
#include "io/seal.hpp"

namespace twofacets {

std::string runParamsSha256(const RunConfig& c) {
  InputsHash h;
  h.add("format", "twofacets run params v1");
  h.add("scenario", c.scenario.name).add("agent", c.agent.name).add("root_seed", std::to_string(c.rootSeed));
  if (c.external)  // P6: the program, its arguments and its file's content play the preset's part
    h.add("agent.external", c.external->identity)
        .add("agent.file_sha256", c.external->fileSha256)
        .add("agent.protocol", std::to_string(c.external->protocol));
  for (const auto& [k, s] : c.agentLayer.settings.entries()) h.add("agent." + k, formatValue(s.value));
  // A maze is named by its file's stem (the maze column of epochs.csv) and its content, not by
  // the path that reached it: the same mazes from another checkout, node or study folder give
  // the same hash.
  auto maze = [](const std::string& path) {
    return std::filesystem::path(path).stem().string() + " " + sha256File(path, kSpecFileLimit);
  };
  const auto& scenario = c.scenarioLayer.settings;
  for (const auto& [k, s] : scenario.entries()) {
    if (k == "maze.before" || k == "maze.after") {
      const std::string value = formatValue(s.value);
      h.add("scenario." + k, value.empty() ? std::string() : maze(scenario.path(k)));
    } else {
      h.add("scenario." + k, formatValue(s.value));
    }
  }
  return h.hex();
}

}  // namespace twofacets
