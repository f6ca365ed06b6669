#pragma once
// Helpers of the claims tests on top of tests/test_util.hpp: synthetic results paths and
// temporary files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test_util.hpp"

namespace twofacets::claims::test {

using twofacets::test::dataPath;
using twofacets::test::inputErrorOf;

// "stem<k>ext", built by appending (GCC 12 gives a false -Wrestrict on "literal" + string).
inline std::string numbered(const char* stem, int k, const char* ext) {
  std::string s = stem;
  s += std::to_string(k);
  s += ext;
  return s;
}

// The synthetic results file of one agent.
inline std::string resultsPath(const std::string& scenario, const std::string& agent) {
  std::string s = dataPath("results");
  s += '/';
  s += scenario;
  s += '/';
  s += agent;
  s += "/epochs.csv";
  return s;
}

// A file under the test's temporary folder with `content`; returns its path.
inline std::string writeTemp(const std::string& name, const std::string& content) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "twofacets_claims_test";
  std::filesystem::create_directories(dir);
  const auto path = (dir / name).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
  return path;
}

}  // namespace twofacets::claims::test
