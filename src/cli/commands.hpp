#pragma once
// The command line is a thin layer: each subcommand parses its flags and calls the library.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace twofacets::cli {

// Registers a subcommand and returns the action to run when it was chosen.
using Action = std::function<int()>;
Action addRun(CLI::App& app, const std::vector<std::string>& argv);
Action addMaze(CLI::App& app);
Action addSweep(CLI::App& app, const std::vector<std::string>& argv);
Action addMerge(CLI::App& app);

}  // namespace twofacets::cli
