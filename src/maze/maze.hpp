#pragma once
// M1 (spec/algorithms.md): a rectangular grid of free cells and blocks with one start and one
// goal. Cells are numbered row-major from the top-left; row 0 is the top line of the file.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace twofacets {

enum class Cell : std::uint8_t { Free, Block };

inline constexpr int kMaxMazeSide = 63;

struct Maze {
  int rows = 0;
  int cols = 0;
  std::vector<Cell> cells;  // rows * cols, row-major
  int start = 0;
  int goal = 0;

  int size() const { return rows * cols; }
  int row(int s) const { return s / cols; }
  int col(int s) const { return s % cols; }
  int index(int r, int c) const { return r * cols + c; }
  bool inside(int r, int c) const { return r >= 0 && r < rows && c >= 0 && c < cols; }
  bool isFree(int s) const { return cells[static_cast<std::size_t>(s)] == Cell::Free; }
  bool operator==(const Maze&) const = default;
};

// Parses the maze format (spec/mazes/README.md). `origin` names the source in error messages,
// which read "origin:line:col: what". Throws InputError.
Maze parseMaze(std::string_view text, const std::string& origin);
Maze loadMaze(const std::string& path);

// The maze in the file format, without comments; parseMaze(showMaze(m)) == m.
std::string showMaze(const Maze& m);

}  // namespace twofacets
