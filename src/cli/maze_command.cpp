#include <iostream>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "maze/constraints.hpp"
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
  auto* triple = cmd->add_subcommand(
      "check-triple", "Check DIR/{M1,M2,M3}.maze against S1's and S2's constraints (M5 checkS1, M6 checkS2)");
  triple->add_option("dir", *file, "Folder of a triple, as `maze generate` writes it")->required();
  const MazeGenerate generate = addMazeGenerate(cmd);
  return [file, check, show, triple, generate]() -> int {
    if (generate.command->parsed()) return generate.action();
    if (triple->parsed()) {
      const Maze m1 = loadMaze(*file + "/M1.maze"), m2 = loadMaze(*file + "/M2.maze"), m3 = loadMaze(*file + "/M3.maze");
      const auto s1 = checkS1(m1, m2);
      if (!s1.empty()) throw InputError(*file + "/M2.maze: S1 (M5): " + s1.front());
      const auto s2 = checkS2(m1, m3);
      if (!s2.empty()) throw InputError(*file + "/M3.maze: S2 (M6): " + s2.front());
      std::cout << *file << ": " << m1.rows << "x" << m1.cols << ", shortest paths M1 " << shortestPathLength(m1)
                << ", M2 " << shortestPathLength(m2) << ", M3 " << shortestPathLength(m3)
                << "; S1 (M5) and S2 (M6) hold\n";
      return 0;
    }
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
