// The maze parser and the command line's own little languages: --seeds, --shard, --set.
#include <optional>
#include <string>
#include <vector>

#include "config/spec.hpp"
#include "fuzz/contract.hpp"
#include "fuzz/param_checks.hpp"
#include "fuzz/targets.hpp"
#include "fuzz/where.hpp"
#include "maze/maze.hpp"
#include "maze/optimal.hpp"
#include "run/chunks.hpp"
#include "run/sweep.hpp"

namespace twofacets::fuzz {

int fuzzMaze(const std::uint8_t* data, std::size_t size) {
  std::optional<Maze> m;
  if (!accepts([&] { m = parseMaze(asText(data, size), "fuzz.maze"); })) return 0;
  require(m->rows >= 1 && m->rows <= kMaxMazeSide && m->cols >= 1 && m->cols <= kMaxMazeSide,
          "a maze side out of [1, kMaxMazeSide]");
  require(m->cells.size() == static_cast<std::size_t>(m->size()), "cells do not match rows x cols");
  require(m->start >= 0 && m->start < m->size() && m->goal >= 0 && m->goal < m->size() && m->start != m->goal,
          "start or goal out of the maze");
  require(m->isFree(m->start) && m->isFree(m->goal) && isSolvable(*m),
          "start or goal blocked, or unsolvable");
  std::optional<Maze> again;
  require(accepts([&] { again = parseMaze(showMaze(*m), "shown.maze"); }) && *again == *m,
          "parseMaze(showMaze(m)) != m");
  return 0;
}

int fuzzSeeds(const std::uint8_t* data, std::size_t size) {
  SeedRange r;
  if (!accepts([&] { r = parseSeedRange(std::string(asText(data, size)), "--seeds"); })) return 0;
  require(r.first <= r.last && r.last - r.first < kMaxSeeds, "a seed range out of its bounds");
  SeedRange again;
  require(accepts([&] {
            again = parseSeedRange(std::to_string(r.first) + "-" + std::to_string(r.last), "--seeds");
          }) &&
              again.first == r.first && again.last == r.last,
          "a seed range that does not read back");
  return 0;
}

int fuzzShard(const std::uint8_t* data, std::size_t size) {
  Shard s;
  if (!accepts([&] { s = parseShard(std::string(asText(data, size)), "--shard"); })) return 0;
  require(s.count >= 1 && s.index < s.count, "a shard with i >= N or N = 0");
  return 0;
}

// The input is the --set arguments separated by NUL bytes (an argument cannot hold one),
// applied to S1 and rbdae from spec/ the way `twofacets run` does.
int fuzzSet(const std::uint8_t* data, std::size_t size) {
  static const Layered agent = loadAgentSettings(specDir(), "rbdae", "--agent");
  static const Layered scenario = loadScenarioSettings(specDir(), "S1", "--scenario");
  std::vector<std::string> sets;
  const std::string_view text = asText(data, size);
  for (std::size_t pos = 0;;) {
    const auto nul = text.find('\0', pos);
    sets.emplace_back(text.substr(pos, nul == std::string_view::npos ? std::string_view::npos : nul - pos));
    if (nul == std::string_view::npos) break;
    pos = nul + 1;
  }
  Layered a = agent, s = scenario;
  std::optional<AgentParams> ap;
  std::optional<ScenarioParams> sp;
  if (!accepts([&] {
        applySets(sets, a, s);
        ap = agentFromSettings(a.name, a.settings);
        sp = scenarioFromSettings(s.name, s.settings);
      }))
    return 0;
  checkAgent(*ap);
  checkScenario(*sp);
  return 0;
}

}  // namespace twofacets::fuzz
