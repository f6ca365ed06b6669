// src/io/toml_table.hpp: every TOML table of the project is read through it, so an unknown or a
// missing key and a value of the wrong type read the same in every file, at file:line:col.
#include "io/toml_table.hpp"

#include <gtest/gtest.h>

#include "io/toml_file.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

struct Parsed {
  test::TempDir dir;
  std::string path;
  toml::value root;
  explicit Parsed(const std::string& text) : path(dir.write("t.toml", text)), root(parseTomlFile(path, "cannot open")) {}
};

TEST(TomlTable, UnknownAndMissingKeysNameTheTable) {
  const Parsed p("a = 1\nzeta = 2\ncolour = 3\n");
  const TomlTable t{p.root, p.path, "the plan"};
  // The first unknown key in sorted order, whatever the table's own order.
  EXPECT_EQ(test::inputErrorOf([&] { t.allowOnly({"a", "b"}); }),
            p.path + ":3:10: unknown key 'colour' in the plan (known: a, b)");
  EXPECT_EQ(test::inputErrorOf([&] { t.get("b"); }), p.path + ":1:1: the plan lacks the key 'b'");
  const TomlTable claim{p.root, p.path, "claim C1", "claim C1: "};
  EXPECT_EQ(test::inputErrorOf([&] { claim.text("a"); }), p.path + ":1:5: claim C1: key 'a' must be a string");
}

TEST(TomlTable, TypedValuesAndTheirRanges) {
  const Parsed p("n = 3\nx = 0.5\ns = \"b\"\nseeds = \"2-9\"\nlist = [\"p\", \"q\"]\n[[t]]\nk = 1\n[[t]]\nk = 2\n");
  const TomlTable t{p.root, p.path, "the file"};
  EXPECT_EQ(t.integer("n", 1, 5), 3);
  EXPECT_EQ(t.number("n"), 3.0);
  EXPECT_EQ(t.number("x", 0, 1), 0.5);
  EXPECT_EQ(t.choice("s", {"a", "b"}), "b");
  EXPECT_EQ(t.optionalText("none"), "");
  EXPECT_EQ(t.seedRange("seeds").count(), 8u);
  EXPECT_EQ(t.texts("list", false).size(), 2u);
  EXPECT_EQ(t.tables("t").size(), 2u);
  EXPECT_TRUE(t.tables("none").empty());
  EXPECT_EQ(test::inputErrorOf([&] { t.integer("n", 4, 5); }), p.path + ":1:5: key 'n' must be a whole number from 4 to 5");
  EXPECT_EQ(test::inputErrorOf([&] { t.number("x", 0.75, 1); }), p.path + ":2:5: key 'x' must lie in [0.75, 1]");
  EXPECT_EQ(test::inputErrorOf([&] { t.choice("s", {"a", "c"}); }), p.path + ":3:5: key 's' must be one of a, c (got 'b')");
  EXPECT_EQ(test::inputErrorOf([&] { t.forbid("n", "applies to kind 'x' only"); }),
            p.path + ":1:5: key 'n' applies to kind 'x' only");
  EXPECT_TRUE(test::startsWith(test::inputErrorOf([&] { t.seedRange("s"); }), p.path + ":3:5: s b: "));
}

}  // namespace
}  // namespace twofacets
