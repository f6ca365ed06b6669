find_package(GTest REQUIRED CONFIG)
find_package(rapidcheck REQUIRED CONFIG)
include(GoogleTest)

# The helpers every test folder shares (tests/test_util.hpp): one copy, found by any test.
add_library(twofacets_test_support INTERFACE)
target_include_directories(twofacets_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)

# twofacets_add_test(NAME LABEL SOURCES...): one test executable, its cases registered with
# ctest under LABEL (unit, property, reproduce, report).
function(twofacets_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE twofacets::core GTest::gtest GTest::gmock GTest::gtest_main
                        twofacets::warnings twofacets_test_support)
  if(label STREQUAL "property")
    target_link_libraries(${name} PRIVATE rapidcheck rapidcheck_gtest)
  endif()
  target_compile_definitions(${name} PRIVATE
    TWOFACETS_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec"
    TWOFACETS_REPRODUCE_DIR="${PROJECT_SOURCE_DIR}/reproduce"
    TWOFACETS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()
