#pragma once
// Helpers of the claims tests: data paths, temporary files, InputError messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"

namespace twofacets::claims::test {

inline std::string dataPath(const std::string& relative) {
  return std::string(TWOFACETS_TEST_DATA_DIR) + "/" + relative;
}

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

// Runs f, which must throw InputError; returns the message ("" and a failure otherwise).
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

}  // namespace twofacets::claims::test
