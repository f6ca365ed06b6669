// M1 (src/maze/maze.hpp): the maze file format, its errors ("origin:line:col: ...") and
// showMaze/parseMaze round trips.
#include "maze/maze.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <string>

#include "io/files.hpp"
#include "maze/optimal.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

using test::inputErrorOf;
using test::specPath;
using test::startsWith;

// The message of parseMaze(text, "t.maze"), which must throw InputError.
std::string parseError(const std::string& text) {
  return inputErrorOf([&] { (void)parseMaze(text, "t.maze"); });
}

#define EXPECT_MAZE_ERROR_AT(text, line, col)                                              \
  do {                                                                                     \
    const std::string msg_ = parseError(text);                                             \
    const std::string where_ = "t.maze:" + std::to_string(line) + ":" + std::to_string(col) + ": "; \
    EXPECT_TRUE(startsWith(msg_, where_)) << "message: " << msg_ << "\nexpected start: " << where_; \
    EXPECT_TRUE(test::oneLine(msg_)) << msg_;                                             \
  } while (false)

TEST(Maze, M1_ParsesRowMajorFromTheTopLeft) {
  const Maze m = parseMaze("S.#\n..G\n", "t");
  EXPECT_EQ(m.rows, 2);
  EXPECT_EQ(m.cols, 3);
  EXPECT_EQ(m.size(), 6);
  EXPECT_EQ(m.start, 0);
  EXPECT_EQ(m.goal, 5);
  EXPECT_EQ(m.index(1, 2), 5);
  EXPECT_EQ(m.row(5), 1);
  EXPECT_EQ(m.col(5), 2);
  EXPECT_TRUE(m.isFree(0));   // S is a free cell
  EXPECT_TRUE(m.isFree(1));
  EXPECT_FALSE(m.isFree(2));  // '#'
  EXPECT_TRUE(m.isFree(5));   // G is a free cell
  EXPECT_TRUE(m.inside(1, 2));
  EXPECT_FALSE(m.inside(2, 0));
  EXPECT_FALSE(m.inside(0, -1));
}

TEST(Maze, M1_LastLineWithoutNewlineIsARow) {
  EXPECT_EQ(parseMaze("S.#\n..G", "t"), parseMaze("S.#\n..G\n", "t"));
}

TEST(Maze, M1_UnknownCharacter) {
  EXPECT_MAZE_ERROR_AT("S.x\n..G\n", 1, 3);
  EXPECT_MAZE_ERROR_AT("S..\n.oG\n", 2, 2);
  EXPECT_NE(parseError("S.x\n..G\n").find("'x'"), std::string::npos);
  // A non-printable byte is named by its value.
  EXPECT_NE(parseError("S.\t\n..G\n").find("byte 9"), std::string::npos);
}

TEST(Maze, M1_RaggedRowShorter) {
  // The first missing cell is reported.
  EXPECT_MAZE_ERROR_AT("S..\n.G\n", 2, 3);
}

TEST(Maze, M1_RaggedRowLonger) {
  // The first extra cell is reported.
  EXPECT_MAZE_ERROR_AT("S..\n...\n..G.\n", 3, 4);
}

TEST(Maze, M1_TwoStarts) {
  EXPECT_MAZE_ERROR_AT("S..\n.SG\n", 2, 2);
  EXPECT_NE(parseError("S..\n.SG\n").find("line 1, column 1"), std::string::npos);
}

TEST(Maze, M1_TwoGoals) {
  EXPECT_MAZE_ERROR_AT("S.G\n..G\n", 2, 3);
}

TEST(Maze, M1_NoStartIsReportedAfterTheLastLine) {
  EXPECT_MAZE_ERROR_AT("...\n..G\n", 3, 1);
  EXPECT_NE(parseError("...\n..G\n").find("no start"), std::string::npos);
}

TEST(Maze, M1_NoGoalIsReportedAfterTheLastLine) {
  EXPECT_MAZE_ERROR_AT("S..\n...\n", 3, 1);
  EXPECT_NE(parseError("S..\n...\n").find("no goal"), std::string::npos);
}

TEST(Maze, M1_EmptyFile) {
  EXPECT_MAZE_ERROR_AT("", 1, 1);
  EXPECT_NE(parseError("").find("no maze rows"), std::string::npos);
}

TEST(Maze, M1_OnlyComments) {
  EXPECT_MAZE_ERROR_AT("; a\n; b\n", 3, 1);
}

TEST(Maze, M1_BlankLineInside) {
  EXPECT_MAZE_ERROR_AT("S..\n\n..G\n", 2, 1);
  EXPECT_MAZE_ERROR_AT("S..\r\n\r\n..G\r\n", 2, 1);  // a CRLF blank line too
}

TEST(Maze, M1_TrailingBlankLinesEndTheFile) {
  const Maze m = parseMaze("S.#\n..G\n", "t");
  EXPECT_EQ(parseMaze("S.#\n..G\n\n", "t"), m);
  EXPECT_EQ(parseMaze("S.#\n..G\n\n\n", "t"), m);
  EXPECT_EQ(parseMaze("S.#\r\n..G\r\n\r\n", "t"), m);
  // But not blank lines followed by more rows.
  EXPECT_MAZE_ERROR_AT("S.#\n..G\n\n...\n", 3, 1);
}

TEST(Maze, M1_UnsolvableIsReportedAtTheGoal) {
  // The goal at line 2, column 4 is walled off.
  EXPECT_MAZE_ERROR_AT("S.#.\n..#G\n", 2, 4);
  const std::string msg = parseError("S.#.\n..#G\n");
  EXPECT_NE(msg.find("cannot be reached"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 1, column 1"), std::string::npos) << msg;  // names the start
}

TEST(Maze, M1_TooWide) {
  const std::string row63 = "S" + std::string(61, '.') + "G";
  ASSERT_EQ(row63.size(), 63u);
  EXPECT_EQ(parseMaze(row63 + "\n", "t").cols, kMaxMazeSide);
  const std::string row64 = "S" + std::string(62, '.') + "G";
  EXPECT_MAZE_ERROR_AT(row64 + "\n", 1, 64);
  EXPECT_MAZE_ERROR_AT("; wide\n" + row64 + "\n", 2, 64);
}

TEST(Maze, M1_TooTall) {
  std::string text = "S\n";
  for (int r = 1; r < kMaxMazeSide - 1; ++r) text += ".\n";
  EXPECT_EQ(parseMaze(text + "G\n", "t").rows, kMaxMazeSide);
  EXPECT_MAZE_ERROR_AT(text + ".\nG\n", 64, 1);
}

TEST(Maze, M1_CommentsAreSkippedButCounted) {
  const Maze m = parseMaze("; top\nS.#\n; between\n..G\n; end\n", "t");
  EXPECT_EQ(m, parseMaze("S.#\n..G\n", "t"));
  // Line numbers still count the comment lines: the 'x' is on line 4.
  EXPECT_MAZE_ERROR_AT("; one\n; two\nS..\n.xG\n", 4, 2);
  // And the "after the last line" position counts a trailing comment.
  EXPECT_MAZE_ERROR_AT("S..\n...\n; no goal\n", 4, 1);
}

TEST(Maze, M1_CrlfAccepted) {
  const Maze lf = parseMaze("; c\nS.#\n..G\n", "t");
  EXPECT_EQ(parseMaze("; c\r\nS.#\r\n..G\r\n", "t"), lf);
  EXPECT_EQ(parseMaze("; c\r\nS.#\r\n..G", "t"), lf);
  // Positions in CRLF files are the same as in LF files.
  EXPECT_MAZE_ERROR_AT("S..\r\n..x\r\nG..\r\n", 2, 3);
}

TEST(Maze, M1_OriginIsUsedVerbatim) {
  const std::string msg = inputErrorOf([] { (void)parseMaze("S.x\n", "dir/some file.maze"); });
  EXPECT_TRUE(startsWith(msg, "dir/some file.maze:1:3: ")) << msg;
}

TEST(Maze, M1_LoadMazeNamesTheFile) {
  test::TempDir dir;
  const std::string path = dir.write("bad.maze", "; x\nS.G\n..?\n");
  const std::string msg = inputErrorOf([&] { (void)loadMaze(path); });
  EXPECT_TRUE(startsWith(msg, path + ":3:3: ")) << msg;
  const std::string missing = dir.path() + "/missing.maze";
  const std::string msg2 = inputErrorOf([&] { (void)loadMaze(missing); });
  EXPECT_TRUE(startsWith(msg2, missing + ": ")) << msg2;
}

// Issue 17: a maze path was read to its end, whatever it was: /dev/zero never ended, a FIFO
// waited for a writer, a 1 GB file was read whole. Each is refused at once, one line.
TEST(Maze, M1_LoadMazeReadsOnlyASmallRegularFile) {
  test::TempDir dir;
  EXPECT_EQ(inputErrorOf([] { (void)loadMaze("/dev/zero"); }), "/dev/zero: not a regular file");
  EXPECT_EQ(inputErrorOf([&] { (void)loadMaze(dir.path()); }), dir.path() + ": is a folder, expected a file");
  const std::string fifo = dir.path() + "/fifo.maze";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(inputErrorOf([&] { (void)loadMaze(fifo); }), fifo + ": not a regular file");
  const std::string large = dir.write("large.maze", "");
  std::filesystem::resize_file(large, std::uint64_t{1} << 30);  // sparse: no disk is used
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(inputErrorOf([&] { (void)loadMaze(large); }),
            large + ": 1073741824 bytes, more than the " + std::to_string(kSpecFileLimit) +
                " allowed for this kind of file");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));  // not read
  // A maze at the largest size allowed still loads.
  std::string big;
  for (int r = 0; r < kMaxMazeSide; ++r)
    big += std::string(r == 0 ? "S" : ".") + std::string(static_cast<std::size_t>(kMaxMazeSide - 2), '.') +
           (r == kMaxMazeSide - 1 ? "G" : ".") + "\n";
  EXPECT_EQ(loadMaze(dir.write("big.maze", big)).rows, kMaxMazeSide);
}

TEST(Maze, M1_SpecMazes) {
  const Maze m1 = loadMaze(specPath("mazes/M1.maze"));
  EXPECT_EQ(m1.rows, 7);
  EXPECT_EQ(m1.cols, 7);
  EXPECT_EQ(m1.start, m1.index(6, 3));
  EXPECT_EQ(m1.goal, m1.index(0, 6));
  EXPECT_FALSE(m1.isFree(m1.index(3, 0)));
  EXPECT_TRUE(m1.isFree(m1.index(3, 1)));  // the gap
}

TEST(Maze, M1_ShowParseRoundTripOnSpecMazes) {
  for (const char* name : {"M1", "M2", "M3"}) {
    SCOPED_TRACE(name);
    const std::string path = specPath(std::string("mazes/") + name + ".maze");
    const Maze m = loadMaze(path);
    const std::string shown = showMaze(m);
    EXPECT_EQ(parseMaze(shown, "shown"), m);
    EXPECT_EQ(showMaze(parseMaze(shown, "shown")), shown);
    // showMaze is the file without its comments.
    std::string rows;
    const std::string text = test::readFile(path);
    std::size_t pos = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(pos, end - pos);
      pos = end + 1;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty() && line.front() != ';') rows += line + "\n";
    }
    EXPECT_EQ(shown, rows);
  }
}

TEST(Maze, M1_ShowMazeHandWritten) {
  const std::string text = "#S.\n.#.\nG..\n";
  EXPECT_EQ(showMaze(parseMaze(text, "t")), text);
}

}  // namespace
}  // namespace twofacets
