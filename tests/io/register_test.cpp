// src/io/register.hpp: the ambiguity register's entries, switches and summary table.
#include "io/register.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "io/files.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

TEST(Register, ReadsEveryEntryWithItsSwitches) {
  const auto entries = readRegister(test::specDir());
  ASSERT_GE(entries.size(), 16u);
  EXPECT_EQ(entries[5].id, "A6");
  EXPECT_EQ(entries[5].switches, (std::vector<std::string>{"detector.test"}));
  EXPECT_EQ(entries[3].switches, (std::vector<std::string>{"recency.weight", "detector.alpha"}));
  test::TempDir dir;
  EXPECT_EQ(test::inputErrorOf([&] { readRegister(dir.path()); }),
            dir.path() + "/ambiguities.md: cannot open the ambiguity register");
}

// Issue 17: the register is read with the spec files' bound; a folder in its place was read as
// an empty file, a large one whole.
TEST(Register, IsReadWithABound) {
  test::TempDir dir;
  const std::string path = dir.path() + "/ambiguities.md";
  std::filesystem::create_directory(path);
  EXPECT_EQ(test::inputErrorOf([&] { readRegister(dir.path()); }), path + ": is a folder, expected a file");
  std::filesystem::remove(path);
  dir.write("ambiguities.md", "## A1: x\nSwitch: `a.b`\n");
  std::filesystem::resize_file(path, kSpecFileLimit + 1);
  EXPECT_THAT(test::inputErrorOf([&] { readRegister(dir.path()); }),
              ::testing::StartsWith(path + ": " + std::to_string(kSpecFileLimit + 1) + " bytes, more than the "));
}

TEST(Register, SummaryRowsAreTheTableOfItsSection) {
  const std::string md = "# R\n## A1: x\n| not | this |\n## Summary\n\n| id | title | switch | default |\n|---|---|---|---|\n"
                         "| A1 | a `x|y` b | `k` | 1 |\n## After\n| A2 | no | | |\n";
  const auto rows = registerSummary(md, "r.md");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].id, "A1");
  EXPECT_EQ(rows[0].title, "a `x|y` b");
  EXPECT_EQ(rows[0].switches, "`k`");
  EXPECT_EQ(test::inputErrorOf([] { registerSummary("## Summary\n| a | b |\n", "r.md"); }),
            "r.md:2: summary row has 2 cells, expected 4 (id, title, switch, default)");
  EXPECT_EQ(test::inputErrorOf([] { registerSummary("# none\n", "r.md"); }), "r.md: no '## Summary' section");
  EXPECT_EQ(registerSummary(test::readFile(test::specPath("ambiguities.md")), "a.md").size(),
            readRegister(test::specDir()).size());
}

}  // namespace
}  // namespace twofacets
