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
Action addCalibrate(CLI::App& app);
Action addSweep(CLI::App& app, const std::vector<std::string>& argv);
Action addMerge(CLI::App& app);
Action addClaims(CLI::App& app);
Action addAa(CLI::App& app);
Action addCurves(CLI::App& app);
struct MazeGenerate {
  CLI::App* command;
  Action action;
};
MazeGenerate addMazeGenerate(CLI::App* maze);  // `maze generate` (mazes_command.cpp)
// The report's generated LaTeX that is not a study's (tex_command.cpp; issue 5).
Action addTex(CLI::App& app);
// `verify`: the seals of results files and folders (verify_command.cpp).
Action addVerify(CLI::App& app);
// Every study of the registry (study_command.cpp): `twofacets <study> run|tex|plan`; the
// action returns -1 when no study's command was given. `studies`: the registry's generated files.
Action addStudies(CLI::App& app, const std::vector<std::string>& argv);
Action addStudiesList(CLI::App& app);
// The flags several commands share are in common_flags.hpp.

}  // namespace twofacets::cli
