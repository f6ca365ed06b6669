// Every seed input of the fuzz targets (the staged corpora: spec/, reproduce/, the test data and
// fuzz/seeds/) and every input a fuzzer found (tests/data/fuzz/<target>/) goes through the
// same target functions that libFuzzer runs (fuzz/targets.hpp), so each finding stays a
// regression test of the normal run and of the sanitizer build. The contract machinery itself
// is tested first: a target that could not report a violation would pass everything.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "fuzz/contract.hpp"
#include "fuzz/targets.hpp"
#include "test_util.hpp"

namespace twofacets::fuzz {
namespace {

namespace fs = std::filesystem;

struct Violation {
  std::string what;
};
[[noreturn]] void throwViolation(const std::string& what) {
  throw Violation{what};
}

class Replay : public ::testing::Test {
 protected:
  void SetUp() override { setViolationHandler(throwViolation); }
  void TearDown() override { setViolationHandler(nullptr); }
};

// The violation reported by running `f` under the contract, or "" if there was none.
template <class F>
std::string violationOf(F&& f) {
  try {
    (void)accepts(f);
  } catch (const Violation& v) {
    return v.what;
  }
  return "";
}

TEST_F(Replay, TheContractTellsAGoodRefusalFromEverythingElse) {
  EXPECT_EQ(violationOf([] {}), "");
  EXPECT_EQ(violationOf([] { throw InputError("f.toml:1:2: bad"); }), "");
  EXPECT_NE(violationOf([] { throw std::runtime_error("f.toml:1:2: bad"); }), "");
  EXPECT_NE(violationOf([] { throw InputError(""); }), "");
  EXPECT_NE(violationOf([] { throw std::out_of_range("vector::at"); }), "");
  EXPECT_NE(violationOf([] { throw ResourceError("out of memory"); }), "");
  EXPECT_NE(violationOf([] { throw 7; }), "");
  EXPECT_TRUE(accepts([] {}));
  EXPECT_FALSE(accepts([] { throw InputError("f: bad"); }));
}

// The fuzzers' first findings were messages that quoted a line break from the input (a --seeds
// or --shard value, a --set key), so InputError itself shows control bytes escaped.
TEST_F(Replay, AnInputErrorIsOneLineWhateverItQuotes) {
  static constexpr char text[] = "--seeds 1\n2\r\t\0x\x7f: bad";
  const InputError e(std::string(text, sizeof text - 1));
  EXPECT_STREQ(e.what(), "--seeds 1\\n2\\r\\t\\x00x\\x7f: bad");
  EXPECT_EQ(violationOf([&] { throw e; }), "");
  EXPECT_STREQ(InputError("caf\xc3\xa9 \\n").what(), "caf\xc3\xa9 \\n")
      << "UTF-8 and backslashes stay as they are";
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  for (std::size_t pos = 0;;) {
    const auto comma = s.find(',', pos);
    out.push_back(s.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos));
    if (comma == std::string::npos) return out;
    pos = comma + 1;
  }
}

TEST_F(Replay, TheTargetTableIsTheBuildsList) {
  std::vector<std::string> names;
  for (const auto& t : targets()) names.emplace_back(t.name);
  EXPECT_EQ(names, split(TWOFACETS_FUZZ_TARGET_NAMES))
      << "fuzz/targets.cpp and fuzz/target_list.cmake differ";
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Runs every file of `dir` through `t`; returns how many.
std::size_t replay(const Target& t, const fs::path& dir) {
  const auto files = filesIn(dir);
  for (const auto& f : files) {
    const std::string bytes = test::readFile(f.string());
    try {
      t.fn(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const Violation& v) {
      ADD_FAILURE() << t.name << " on " << f.string() << ": " << v.what;
    }
  }
  return files.size();
}

TEST_F(Replay, EverySeedInputKeepsTheContract) {
  for (const auto& t : targets()) {
    const std::size_t n = replay(t, fs::path(TWOFACETS_FUZZ_CORPUS_DIR) / std::string(t.name));
    EXPECT_GE(n, 1u) << "no seed inputs staged for " << t.name << " (fuzz/corpus.cmake)";
  }
}

TEST_F(Replay, EveryInputAFuzzerFoundKeepsTheContract) {
  std::size_t total = 0;
  for (const auto& t : targets())
    total += replay(t, fs::path(TWOFACETS_FUZZ_REGRESSION_DIR) / std::string(t.name));
  // Each folder of tests/data/fuzz/ must be a target's, or its inputs would silently never run.
  for (const auto& e : fs::directory_iterator(TWOFACETS_FUZZ_REGRESSION_DIR)) {
    if (!e.is_directory()) continue;  // README.md
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(
        std::any_of(targets().begin(), targets().end(), [&](const Target& t) { return t.name == name; }))
        << "tests/data/fuzz/" << name << " is no target's";
  }
  EXPECT_GE(total, 1u);
}

}  // namespace
}  // namespace twofacets::fuzz
