# Unit tests (ctest -L unit): one GoogleTest executable per area, a golden-trace test with
# fixtures in data/golden, and the command-line tests in cli_test.sh.
set(TWOFACETS_UNIT_TESTS
  rng maze optimal constraints environment boltzmann temperature q_update recency
  detector statistics settings params runner sweep output golden spec_register)
foreach(area IN LISTS TWOFACETS_UNIT_TESTS)
  twofacets_add_test(${area}_test unit ${area}_test.cpp)
  target_include_directories(${area}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
target_link_libraries(output_test PRIVATE nlohmann_json::nlohmann_json)
# The studies of issue 4 items 6-7: the maze generator and src/study's parts.
foreach(area IN ITEMS generate study)
  twofacets_add_test(${area}_test unit ${area}_test.cpp)
  target_include_directories(${area}_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

add_test(NAME cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:twofacets>
                 ${PROJECT_SOURCE_DIR}/spec)
set_tests_properties(cli_test PROPERTIES LABELS unit TIMEOUT 120)
# Intermediate-file integrity (spec/algorithms.md O5-O8): seals, staged commits, folder locks.
foreach(area IN ITEMS seal staged_files)
  twofacets_add_test(${area}_test unit ${area}_test.cpp)
  target_link_libraries(${area}_test PRIVATE nlohmann_json::nlohmann_json)
endforeach()
# Test-only: hand-written results fixtures sealed as the suite writes them (fixture_results.hpp).
add_executable(twofacets_seal_fixtures tools/seal_fixtures.cpp)
target_link_libraries(twofacets_seal_fixtures PRIVATE twofacets::core nlohmann_json::nlohmann_json
                      twofacets::warnings twofacets_test_support)
