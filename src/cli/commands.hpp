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
// The studies of issue 4 items 6-7 (sensitivity_command.cpp, robustness_command.cpp) and
// `maze generate` (mazes_command.cpp, a subcommand of maze).
Action addSensitivity(CLI::App& app, const std::vector<std::string>& argv);
Action addRobustness(CLI::App& app, const std::vector<std::string>& argv);
Action addMechanism(CLI::App& app, const std::vector<std::string>& argv);  // issue 13 item 3
Action addStochastic(CLI::App& app, const std::vector<std::string>& argv);  // issue 15 item 1
struct MazeGenerate {
  CLI::App* command;
  Action action;
};
MazeGenerate addMazeGenerate(CLI::App* maze);
// The textbook's figures (textbook_command.cpp; issue 14 item 4): the plan's make rules, the
// curves, the report's LaTeX.
Action addTextbookPlan(CLI::App& app);
Action addTextbookCurves(CLI::App& app);
Action addTextbookTex(CLI::App& app);
// The report's generated LaTeX (tex_command.cpp; issue 5).
Action addCross(CLI::App& app);  // issue 14: the paper's claims with the textbook's learners
Action addTex(CLI::App& app);
// `verify`: the seals of results files and folders (verify_command.cpp).
Action addVerify(CLI::App& app);
// The scale study and its LaTeX (scale_command.cpp; issue 15 item 3).
Action addScale(CLI::App& app, const std::vector<std::string>& argv);
Action addScaleTex(CLI::App& app);
// The flags several commands share are in common_flags.hpp.
// The coordination game (game_command.cpp; issue 15 item 2): the study and its LaTeX.
Action addGame(CLI::App& app, const std::vector<std::string>& argv);
Action addGameTex(CLI::App& app);

}  // namespace twofacets::cli
