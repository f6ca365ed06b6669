#include <iostream>

#include "cli/commands.hpp"
#include "maze/maze.hpp"
#include "maze/optimal.hpp"

namespace twofacets::cli {

Action addMaze(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("maze", "Validate or print a maze file");
  cmd->require_subcommand(1);
  auto* check = cmd->add_subcommand("check", "Validate a maze; print size, start, goal and shortest path length");
  check->add_option("file", *file, "Maze file")->required();
  auto* show = cmd->add_subcommand("show", "Print a maze in the canonical file format");
  show->add_option("file", *file, "Maze file")->required();
  const MazeGenerate generate = addMazeGenerate(cmd);
  return [file, check, show, generate]() -> int {
    if (generate.command->parsed()) return generate.action();
    const Maze m = loadMaze(*file);
    if (check->parsed()) {
      std::cout << *file << ": " << m.rows << "x" << m.cols << ", start (" << m.row(m.start) << ","
                << m.col(m.start) << "), goal (" << m.row(m.goal) << "," << m.col(m.goal)
                << "), shortest path " << shortestPathLength(m) << " steps\n";
    } else if (show->parsed()) {
      std::cout << showMaze(m);
    }
    return 0;
  };
}

}  // namespace twofacets::cli
