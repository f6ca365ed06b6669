#include "maze/maze.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "io/files.hpp"
#include "maze/optimal.hpp"

namespace twofacets {
namespace {

[[noreturn]] void fail(const std::string& origin, int line, int col, const std::string& what) {
  throw InputError(origin + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + what);
}

}  // namespace

Maze parseMaze(std::string_view text, const std::string& origin) {
  Maze m;
  int starts = 0, goals = 0, startLine = 0, startCol = 0, goalLine = 0, goalCol = 0;
  int lineNo = 0, firstRowLine = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line.front() == ';') continue;
    if (line.empty()) {
      // Blank lines may end the file; inside the maze they would silently shift rows.
      if (text.find_first_not_of("\r\n", std::min(pos, text.size())) == std::string_view::npos) break;
      fail(origin, lineNo, 1, "empty line inside the maze (use ';' for comments)");
    }
    if (m.rows == 0) {
      firstRowLine = lineNo;
      m.cols = static_cast<int>(line.size());
      if (m.cols > kMaxMazeSide)
        fail(origin, lineNo, kMaxMazeSide + 1, "row is wider than " + std::to_string(kMaxMazeSide));
    } else if (static_cast<int>(line.size()) != m.cols) {
      fail(origin, lineNo, std::min(static_cast<int>(line.size()), m.cols) + 1,
           "row has " + std::to_string(line.size()) + " cells, the first row (line " +
               std::to_string(firstRowLine) + ") has " + std::to_string(m.cols));
    }
    if (m.rows == kMaxMazeSide)
      fail(origin, lineNo, 1, "maze has more than " + std::to_string(kMaxMazeSide) + " rows");
    for (int c = 0; c < m.cols; ++c) {
      const char ch = line[static_cast<std::size_t>(c)];
      const int s = m.rows * m.cols + c;
      switch (ch) {
        case '.': m.cells.push_back(Cell::Free); break;
        case '#': m.cells.push_back(Cell::Block); break;
        case 'S':
          if (++starts > 1)
            fail(origin, lineNo, c + 1, "second start 'S' (the first is at line " +
                                            std::to_string(startLine) + ", column " +
                                            std::to_string(startCol) + ")");
          startLine = lineNo; startCol = c + 1;
          m.start = s;
          m.cells.push_back(Cell::Free);
          break;
        case 'G':
          if (++goals > 1)
            fail(origin, lineNo, c + 1, "second goal 'G' (the first is at line " +
                                            std::to_string(goalLine) + ", column " +
                                            std::to_string(goalCol) + ")");
          goalLine = lineNo; goalCol = c + 1;
          m.goal = s;
          m.cells.push_back(Cell::Free);
          break;
        default: {
          std::string shown = (ch >= 32 && ch < 127) ? std::string("'") + ch + "'"
                                                      : "byte " + std::to_string(static_cast<unsigned char>(ch));
          fail(origin, lineNo, c + 1, "unexpected " + shown + " (expected '.', '#', 'S' or 'G')");
        }
      }
    }
    ++m.rows;
  }
  const int after = lineNo + 1;
  if (m.rows == 0) fail(origin, after, 1, "no maze rows");
  if (starts == 0) fail(origin, after, 1, "no start 'S'");
  if (goals == 0) fail(origin, after, 1, "no goal 'G'");
  if (!isSolvable(m))
    fail(origin, goalLine, goalCol, "the goal cannot be reached from the start (line " +
                                        std::to_string(startLine) + ", column " +
                                        std::to_string(startCol) + ")");
  return m;
}

Maze loadMaze(const std::string& path) {
  // Bounded: a path to /dev/zero, a FIFO, a folder or a stray large file is refused at once.
  const auto text = readFileIfPresent(path, kSpecFileLimit);
  if (!text) throw InputError(path + ": cannot open maze file");
  return parseMaze(*text, path);
}

std::string showMaze(const Maze& m) {
  std::string out;
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) {
      const int s = m.index(r, c);
      out += s == m.start ? 'S' : s == m.goal ? 'G' : m.isFree(s) ? '.' : '#';
    }
    out += '\n';
  }
  return out;
}

}  // namespace twofacets
