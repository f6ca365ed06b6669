#pragma once
// Finding and layering the spec's files: presets and scenarios by name or by path.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/params.hpp"

namespace twofacets {

// The spec folder: $TWOFACETS_SPEC_DIR if set, else the source tree's spec/ (compiled in).
std::string defaultSpecDir();

struct Layered {
  std::string name;                // preset or scenario name (the file's stem)
  Settings settings;               // base, then the file, then --set
  std::vector<std::string> files;  // every file read, for the manifest's hashes
  // A scenario's [agent.*] keys (spec/algorithms.md P5), prefix cut off: its protocol's agent
  // values, laid over the preset by resolveRun (empty for an agent layer).
  Settings agentOverlay;
};

// `arg` is a name under spec/agents (or spec/scenarios) or a path to a .toml file. An unknown
// name is an InputError naming `flag` and listing the known names.
Layered loadAgentSettings(const std::string& specDir, const std::string& arg, const std::string& flag);
Layered loadScenarioSettings(const std::string& specDir, const std::string& arg, const std::string& flag);
std::vector<std::string> knownNames(const std::string& folder);

// Applies each "key=value" to whichever of the two layers knows the key; unknown keys and
// malformed assignments are InputErrors naming the flag.
void applySets(const std::vector<std::string>& sets, Layered& agent, Layered& scenario);

// P6: an agent the suite runs as a process through the protocol (docs/agent-protocol.md), in
// the place of a preset. Its only agent parameter is learning.gamma, the discount it is told
// and P3 measures its values against.
struct ExternalAgentInfo {
  std::string command;     // --agent-cmd as given
  std::string identity;    // what the parameter hash takes of it (agent/command.hpp)
  std::string file;        // the agent file
  std::string fileSha256;
  int protocol = 0;
  std::vector<std::string> columns = {};  // the extra columns it declared, once it has answered
};

struct RunConfig {
  AgentParams agent;
  ScenarioParams scenario;
  Layered agentLayer;
  Layered scenarioLayer;
  std::uint64_t rootSeed = 0;
  std::vector<std::string> files;  // every spec file read, mazes included
  std::optional<ExternalAgentInfo> external = std::nullopt;
};

// The whole resolution the run command does, callable without it.
RunConfig resolveRun(const std::string& specDir, const std::string& scenarioArg,
                     const std::string& agentArg, const std::vector<std::string>& sets);
// The same with the agent layer given: spec/agents/base.toml alone (baseAgentLayer) for an
// external agent named `name` (P6).
Layered baseAgentLayer(const std::string& specDir, const std::string& name);
RunConfig resolveRunWith(const std::string& specDir, const std::string& scenarioArg, Layered agentLayer,
                         const std::vector<std::string>& sets);

}  // namespace twofacets
