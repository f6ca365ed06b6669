// Test-only: seal_fixtures DATA OUT turns hand-written results fixtures into a results folder
// as the suite writes one (tests/fixture_results.hpp), for the command-line tests.
#include <cstdio>
#include <exception>

#include "fixture_results.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: seal_fixtures DATA OUT\n");
    return 2;
  }
  try {
    twofacets::test::sealFixtureResults(argv[1], argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seal_fixtures: %s\n", e.what());
    return 1;
  }
  return 0;
}
