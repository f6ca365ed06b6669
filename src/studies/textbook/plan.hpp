#pragma once
// reproduce/textbook.toml (issue 14 item 4): the runs behind the report's redrawing of Sutton &
// Barto's Figures 8.4 and 8.5, as data: the time-step scenarios, the agents run on each, the seeds
// and the figures' panels (which agents, in legend order).
#include <cstdint>
#include <string>
#include <vector>

#include "run/sweep.hpp"

namespace twofacets::textbook {

struct TextbookPanel {
  std::string title;                // LaTeX-escaped when printed
  std::vector<std::string> agents;  // legend order
};

struct TextbookFigure {
  std::string name;     // letters, digits and '-': the pictures are textbook-<name>-<a|b|...>
  std::string id;       // the textbook's figure number ("8.4")
  std::string source;   // where it is in the textbook ("section 8.3, Example 8.2")
  std::string caption;  // the textbook's caption, in our words
  std::string scenario;
  std::vector<TextbookPanel> panels;
};

// A scenario of the plan with what the figures need of its protocol (P5).
struct TextbookScenario {
  std::string name;
  long long budget = 0;       // budget.steps
  long long changeAfter = 0;  // budget.change_after (0: the maze never changes)
};

struct TextbookPlan {
  std::string file, sha256;
  std::vector<TextbookScenario> scenarios;
  std::vector<std::string> agents;  // run on every scenario
  SeedRange seeds, testSeeds;
  long long every = 1;  // the curves keep every `every`-th step (and it divides every budget)
  std::vector<TextbookFigure> figures;

  const TextbookScenario& scenario(const std::string& name) const;  // one of the plan's
};

// Reads and checks the plan against the spec folder: unknown keys; a scenario that is not a
// time-step scenario of spec/scenarios (budget.steps > 0) or an agent that is not a preset of
// spec/agents, or either named twice; a figure on a scenario the plan does not run, or a panel
// drawing an agent the plan does not run (or one twice); `every` that does not divide a budget
// or a change step. InputError "file:line:col: why" at the offending value.
TextbookPlan loadTextbookPlan(const std::string& path, const std::string& specDir);

// Every (scenario, agent) of the plan, scenario-major in the plan's order.
std::vector<std::pair<std::string, std::string>> textbookPairs(const TextbookPlan& plan);

}  // namespace twofacets::textbook
