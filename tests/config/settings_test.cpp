// Layered settings (src/config/settings.hpp): reading TOML files, overlays, --set values and
// the origins that error messages name.
#include "config/settings.hpp"

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <sys/stat.h>

#include <filesystem>
#include <regex>

#include "io/toml_file.hpp"
#include "io/files.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::StartsWith;
using test::inputErrorOf;

const char* kBase =
    "# base\n"
    "[temperature]\n"
    "t0 = 9.0\n"
    "floor = 0.05\n"
    "reset = \"run\"\n"
    "[detector]\n"
    "enabled = false\n"
    "window = 3\n"
    "[maze]\n"
    "before = \"../mazes/M1.maze\"\n";

// Regex-escapes a path for MatchesRegex.
std::string quoted(const std::string& s) {
  return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

TEST(Settings, FlattensTablesIntoDottedKeys) {
  test::TempDir dir;
  const std::string path = dir.write("base.toml", kBase);
  const Settings s = Settings::fromFile(path);
  EXPECT_TRUE(s.has("temperature.t0"));
  EXPECT_TRUE(s.has("detector.window"));
  EXPECT_FALSE(s.has("temperature"));
  EXPECT_EQ(s.number("temperature.t0"), 9.0);
  EXPECT_EQ(s.integer("detector.window"), 3);
  EXPECT_EQ(s.number("detector.window"), 3.0);  // a whole number reads as a number
  EXPECT_FALSE(s.boolean("detector.enabled"));
  EXPECT_EQ(s.text("temperature.reset"), "run");
  // Every value knows its file, line and column.
  EXPECT_EQ(s.origin("temperature.t0"), path + ":3:6");
  EXPECT_EQ(s.origin("detector.window"), path + ":8:10");
}

TEST(Settings, ResolvedIsSortedText) {
  test::TempDir dir;
  const Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  const auto r = s.resolved();
  ASSERT_EQ(r.size(), 6u);
  EXPECT_EQ(r.front().first, "detector.enabled");
  EXPECT_EQ(r.front().second, "false");
  EXPECT_EQ(r.back().first, "temperature.t0");
  EXPECT_EQ(r.back().second, "9");
  for (std::size_t i = 1; i < r.size(); ++i) EXPECT_LT(r[i - 1].first, r[i].first);
}

TEST(Settings, PathsAreRelativeToTheFileThatSetsThem) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() + "/scenarios");
  const Settings s = Settings::fromFile(dir.write("scenarios/base.toml", kBase));
  EXPECT_EQ(s.path("maze.before"), dir.path() + "/mazes/M1.maze");
  Settings t = s;
  ASSERT_TRUE(t.trySet("maze.before", "/abs/x.maze"));
  EXPECT_EQ(t.path("maze.before"), "/abs/x.maze");
  ASSERT_TRUE(t.trySet("maze.before", "rel/x.maze"));  // --set: relative to the working folder
  EXPECT_EQ(t.path("maze.before"), "rel/x.maze");
}

TEST(Settings, UnknownKeyInAnOverlayNamesFileLineAndColumn) {
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  const std::string preset = dir.write("preset.toml", "# preset\n[temperature]\nfoo = 1\n");
  const std::string msg = inputErrorOf([&] { s.overlay(Settings::fromFile(preset)); });
  EXPECT_THAT(msg, MatchesRegex(quoted(preset) + ":3:[0-9]+: unknown key 'temperature\\.foo'"));
  EXPECT_TRUE(test::oneLine(msg));
}

TEST(Settings, OverlayReplacesValuesAndOrigins) {
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  const std::string preset = dir.write("preset.toml", "[temperature]\nfloor = 1.5\n");
  s.overlay(Settings::fromFile(preset));
  EXPECT_EQ(s.number("temperature.floor"), 1.5);
  EXPECT_EQ(s.origin("temperature.floor"), preset + ":2:9");
  EXPECT_EQ(s.number("temperature.t0"), 9.0);  // untouched
}

TEST(Settings, OverlayTypeMismatchIsAnError) {
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  const std::string preset = dir.write("preset.toml", "[temperature]\nfloor = \"low\"\n");
  const std::string msg = inputErrorOf([&] { s.overlay(Settings::fromFile(preset)); });
  EXPECT_THAT(msg, StartsWith(preset + ":2:"));
  EXPECT_THAT(msg, HasSubstr("temperature.floor"));
  // A decimal where a whole number is expected.
  Settings t = Settings::fromFile(dir.path() + "/base.toml");
  const std::string p2 = dir.write("p2.toml", "[detector]\nwindow = 3.0\n");
  EXPECT_THAT(inputErrorOf([&] { t.overlay(Settings::fromFile(p2)); }), StartsWith(p2 + ":2:"));
}

TEST(Settings, WholeNumberOverlayOfADecimalKeyStaysADecimalKey) {
  // "floor = 2" in a preset for a key whose base value is 0.05 is accepted as the number 2;
  // a later --set of that key must still accept a decimal.
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  s.overlay(Settings::fromFile(dir.write("preset.toml", "[temperature]\nfloor = 2\n")));
  EXPECT_EQ(s.number("temperature.floor"), 2.0);
  EXPECT_NO_THROW(s.trySet("temperature.floor", "1.5"));
  EXPECT_EQ(s.number("temperature.floor"), 1.5);
}

TEST(Settings, ArraysAreRejected) {
  test::TempDir dir;
  const std::string path = dir.write("a.toml", "[temperature]\nt0 = [1, 2]\n");
  const std::string msg = inputErrorOf([&] { (void)Settings::fromFile(path); });
  EXPECT_THAT(msg, StartsWith(path + ":2:"));
  EXPECT_THAT(msg, HasSubstr("arrays are not supported"));
}

TEST(Settings, SyntaxErrorNamesFileAndLine) {
  test::TempDir dir;
  const std::string path = dir.write("bad.toml", "[temperature]\nt0 = = 9\n");
  const std::string msg = inputErrorOf([&] { (void)Settings::fromFile(path); });
  EXPECT_THAT(msg, MatchesRegex(quoted(path) + ":2:[0-9]+: .*"));
  EXPECT_TRUE(test::oneLine(msg)) << msg;
}

TEST(Settings, MissingFile) {
  test::TempDir dir;
  const std::string path = dir.path() + "/none.toml";
  EXPECT_EQ(inputErrorOf([&] { (void)Settings::fromFile(path); }), path + ": cannot open file");
}

TEST(Settings, NonFiniteValueInAFileIsRejectedAtItsOrigin) {
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  const std::string preset = dir.write("preset.toml", "[temperature]\nt0 = inf\nfloor = nan\n");
  s.overlay(Settings::fromFile(preset));
  EXPECT_THAT(inputErrorOf([&] { (void)s.number("temperature.t0"); }),
              StartsWith(preset + ":2:6: temperature.t0 = inf: the value must be finite"));
  EXPECT_THAT(inputErrorOf([&] { (void)s.number("temperature.floor"); }),
              StartsWith(preset + ":3:9: temperature.floor = nan"));
}

TEST(Settings, TrySetParsesByTheKeysType) {
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  EXPECT_FALSE(s.trySet("temperature.nope", "1"));
  EXPECT_TRUE(s.trySet("temperature.t0", "4.5"));
  EXPECT_EQ(s.number("temperature.t0"), 4.5);
  EXPECT_EQ(s.origin("temperature.t0"), "--set temperature.t0=4.5");
  EXPECT_TRUE(s.trySet("temperature.t0", "7"));  // a whole number is a number
  EXPECT_EQ(s.number("temperature.t0"), 7.0);
  EXPECT_TRUE(s.trySet("detector.window", "5"));
  EXPECT_EQ(s.integer("detector.window"), 5);
  EXPECT_TRUE(s.trySet("detector.enabled", "true"));
  EXPECT_TRUE(s.boolean("detector.enabled"));
  EXPECT_TRUE(s.trySet("temperature.reset", "episode"));
  EXPECT_EQ(s.text("temperature.reset"), "episode");
}

TEST(Settings, TrySetRejectsMalformedValuesNamingTheFlag) {
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  const auto err = [&](const std::string& key, const std::string& value) {
    return inputErrorOf([&] { s.trySet(key, value); });
  };
  EXPECT_EQ(err("temperature.t0", "abc"), "--set temperature.t0=abc: expected a number");
  EXPECT_EQ(err("temperature.t0", ""), "--set temperature.t0=: expected a number");
  EXPECT_EQ(err("temperature.t0", "1.5x"), "--set temperature.t0=1.5x: expected a number");
  EXPECT_EQ(err("temperature.t0", "inf"), "--set temperature.t0=inf: the value must be finite");
  EXPECT_EQ(err("temperature.t0", "-inf"), "--set temperature.t0=-inf: the value must be finite");
  EXPECT_EQ(err("temperature.t0", "nan"), "--set temperature.t0=nan: the value must be finite");
  EXPECT_THAT(err("temperature.t0", "1e999"), StartsWith("--set temperature.t0=1e999: "));
  EXPECT_EQ(err("detector.window", "3.5"), "--set detector.window=3.5: expected a whole number");
  EXPECT_EQ(err("detector.window", "inf"), "--set detector.window=inf: expected a whole number");
  EXPECT_EQ(err("detector.enabled", "yes"), "--set detector.enabled=yes: expected true or false");
  // A rejected value changes nothing.
  EXPECT_EQ(s.number("temperature.t0"), 9.0);
  EXPECT_EQ(s.origin("temperature.t0"), dir.path() + "/base.toml:3:6");
}

TEST(Settings, RejectReadsOriginKeyValueWhy) {
  test::TempDir dir;
  const std::string path = dir.write("base.toml", kBase);
  const Settings s = Settings::fromFile(path);
  EXPECT_EQ(inputErrorOf([&] { s.reject("temperature.floor", "too low"); }),
            path + ":4:9: temperature.floor = 0.05: too low");
}

TEST(Settings, WrongTypeReads) {
  test::TempDir dir;
  const std::string path = dir.write("base.toml", kBase);
  const Settings s = Settings::fromFile(path);
  EXPECT_THAT(inputErrorOf([&] { (void)s.number("temperature.reset"); }), StartsWith(path + ":5:"));
  EXPECT_THAT(inputErrorOf([&] { (void)s.integer("temperature.t0"); }), StartsWith(path + ":3:"));
  EXPECT_THAT(inputErrorOf([&] { (void)s.boolean("temperature.t0"); }), StartsWith(path + ":3:"));
  EXPECT_THAT(inputErrorOf([&] { (void)s.text("temperature.t0"); }), StartsWith(path + ":3:"));
  EXPECT_THROW((void)s.number("no.such.key"), std::logic_error);  // a spec bug, not user input
}

TEST(Settings, FormatValue) {
  EXPECT_EQ(formatValue(toml::value(0.05)), "0.05");
  EXPECT_EQ(formatValue(toml::value(9.0)), "9");
  EXPECT_EQ(formatValue(toml::value(3)), "3");
  EXPECT_EQ(formatValue(toml::value(true)), "true");
  EXPECT_EQ(formatValue(toml::value("state")), "state");
}

// Issue 17: toml11 reads numbers with an istream and keeps its clamped result, so 1e309 was
// 1.797e308 and 99999999999999999999 was 9223372036854775807. Each is refused where it is written.
TEST(Settings, NumbersThatDoNotFitTheirTypeAreRefusedAtTheirPosition) {
  test::TempDir dir;
  const auto err = [&](const std::string& line) {
    const std::string path = dir.write("n.toml", "[temperature]\n" + line + "\n");
    return inputErrorOf([&] { (void)Settings::fromFile(path); });
  };
  const std::string path = dir.path() + "/n.toml";
  EXPECT_EQ(err("t0 = 1e309"), path + ":2:6: 1e309 is too large for a double (at most 1.7976931348623157e308)");
  EXPECT_EQ(err("t0 = -1e309"), path + ":2:6: -1e309 is too large for a double (at most 1.7976931348623157e308)");
  EXPECT_EQ(err("t0 = 1.7976931348623159e308"),
            path + ":2:6: 1.7976931348623159e308 is too large for a double (at most 1.7976931348623157e308)");
  EXPECT_EQ(err("t0 = 1e-400"), path + ":2:6: 1e-400 is too small for a double (it would be read as 0)");
  const std::string tooBig = " does not fit a whole number (from -9223372036854775808 to 9223372036854775807)";
  EXPECT_EQ(err("w = 99999999999999999999"), path + ":2:5: 99999999999999999999" + tooBig);
  EXPECT_EQ(err("w = 9223372036854775808"), path + ":2:5: 9223372036854775808" + tooBig);
  EXPECT_EQ(err("w = -9223372036854775809"), path + ":2:5: -9223372036854775809" + tooBig);
  EXPECT_EQ(err("w = 9_223_372_036_854_775_808"), path + ":2:5: 9_223_372_036_854_775_808" + tooBig);
  EXPECT_EQ(err("w = 0x8000000000000000"), path + ":2:5: 0x8000000000000000" + tooBig);
  EXPECT_EQ(err("w = 0o1000000000000000000000"), path + ":2:5: 0o1000000000000000000000" + tooBig);
  // Inside arrays and inline tables too (plans and claims hold both): the check is the reader's.
  const std::string nested = dir.write("nested.toml", "a = [1, 2, {b = [3, 1e400]}]\n");
  EXPECT_THAT(inputErrorOf([&] { (void)parseTomlFile(nested, "cannot open"); }),
              StartsWith(nested + ":1:21: 1e400 is too large for a double"));
}

TEST(Settings, NumbersAtTheEdgesOfTheirTypeAreRead) {
  test::TempDir dir;
  const Settings s = Settings::fromFile(dir.write(
      "edges.toml",
      "[n]\nmax = 9223372036854775807\nmin = -9223372036854775808\nhex = 0x7fff_ffff_ffff_ffff\nbin = 0b101\n"
      "oct = 0o17\nplus = +5\nsep = 1_000\nbig = 1.7976931348623157e308\nsub = 4.9e-324\nneg = -2.5e-3\n"
      "zero = 0.0\nexp = 1E3\n"));
  EXPECT_EQ(s.integer("n.max"), 9223372036854775807LL);
  EXPECT_EQ(s.integer("n.min"), -9223372036854775807LL - 1);
  EXPECT_EQ(s.integer("n.hex"), 9223372036854775807LL);
  EXPECT_EQ(s.integer("n.bin"), 5);
  EXPECT_EQ(s.integer("n.oct"), 15);
  EXPECT_EQ(s.integer("n.plus"), 5);
  EXPECT_EQ(s.integer("n.sep"), 1000);
  EXPECT_EQ(s.number("n.big"), 1.7976931348623157e308);
  EXPECT_EQ(s.number("n.sub"), 4.9e-324);  // subnormal, but not 0
  EXPECT_EQ(s.number("n.neg"), -2.5e-3);
  EXPECT_EQ(s.number("n.zero"), 0.0);
  EXPECT_EQ(s.number("n.exp"), 1000.0);
}

TEST(Settings, TrySetRefusesNumbersThatDoNotFitTheirType) {
  test::TempDir dir;
  Settings s = Settings::fromFile(dir.write("base.toml", kBase));
  const auto err = [&](const std::string& key, const std::string& value) {
    return inputErrorOf([&] { s.trySet(key, value); });
  };
  EXPECT_EQ(err("temperature.t0", "1e309"),
            "--set temperature.t0=1e309: too large for a double (at most 1.7976931348623157e308)");
  EXPECT_EQ(err("temperature.t0", "-1e309"),
            "--set temperature.t0=-1e309: too large for a double (at most 1.7976931348623157e308)");
  EXPECT_EQ(err("temperature.t0", "1e-400"), "--set temperature.t0=1e-400: too small for a double (it would be read as 0)");
  EXPECT_EQ(err("detector.window", "99999999999999999999"),
            "--set detector.window=99999999999999999999: does not fit a whole number (from -9223372036854775808 to "
            "9223372036854775807)");
  EXPECT_EQ(s.number("temperature.t0"), 9.0);
}

// Issue 17: spec files are read with a bound (core/files.hpp kSpecFileLimit): a folder, a FIFO
// or a large file is refused at once, not read without end (the FIFO blocked for a writer).
TEST(Settings, SpecFilesAreReadWithABound) {
  test::TempDir dir;
  EXPECT_EQ(inputErrorOf([&] { (void)Settings::fromFile(dir.path()); }), dir.path() + ": is a folder, expected a file");
  const std::string fifo = dir.path() + "/fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(inputErrorOf([&] { (void)Settings::fromFile(fifo); }), fifo + ": not a regular file");
  const std::string large = dir.write("large.toml", "");
  std::filesystem::resize_file(large, kSpecFileLimit + 1);  // sparse: no disk is used
  EXPECT_THAT(inputErrorOf([&] { (void)Settings::fromFile(large); }),
              StartsWith(large + ": " + std::to_string(kSpecFileLimit + 1) + " bytes, more than the "));
}

}  // namespace
}  // namespace twofacets
