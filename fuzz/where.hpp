#pragma once
// Where the targets find the project's real inputs (the spec, and the test plans they are
// checked against), compiled in by fuzz/CMakeLists.txt.
#include <string>

namespace twofacets::fuzz {

inline std::string specDir() {
  return TWOFACETS_FUZZ_SPEC_DIR;
}
inline std::string testDataDir() {
  return TWOFACETS_FUZZ_TEST_DATA_DIR;
}

}  // namespace twofacets::fuzz
