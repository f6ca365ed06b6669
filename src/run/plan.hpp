#pragma once
// A sweep plan (reproduce/figures.toml): the paper's figures as data, and what a sweep of them
// runs. The chunk size is part of the plan, not of the command line, so that the partition of
// seeds into chunk files is the same for every process of a sharded or resumed sweep.
#include <cstdint>
#include <string>
#include <vector>

#include "run/sweep.hpp"

namespace twofacets {

struct PlanFigure {
  std::string id;       // "3", "5", "8a"
  std::string caption;  // the paper's caption
  std::string section;  // the paper's section that discusses it
  std::string scenario;              // a name in spec/scenarios
  std::vector<std::string> agents;   // names in spec/agents, in legend order
  std::vector<std::string> metrics;  // columns of epochs.csv, one per panel
  std::vector<std::string> panels;   // the panels' captions ("" when the figure has one panel)
};

// One (scenario, agent) the plan runs; `where` is the plan position that first named it.
struct PlanPair {
  std::string scenario;
  std::string agent;
  std::string where;
};

struct Plan {
  std::string file;
  std::uint64_t chunkSeeds = 0;
  SeedRange seeds;      // the main job
  SeedRange testSeeds;  // the small job the test suite runs
  std::vector<PlanFigure> figures;
  // Every distinct (scenario, agent), in the order the figures first name them.
  std::vector<PlanPair> pairs() const;
};

// The epochs.csv columns a figure may plot.
const std::vector<std::string>& plottableMetrics();

// Reads and checks a plan: unknown keys, wrong types, unknown scenarios or presets (looked up
// in specDir) and bad seed ranges are InputErrors naming file:line:col.
Plan loadPlan(const std::string& path, const std::string& specDir);

// A --seeds argument: "" for the plan's seeds, "test" for its test_seeds, else "A-B".
SeedRange planSeeds(const Plan& plan, const std::string& arg, const std::string& flag);

}  // namespace twofacets
