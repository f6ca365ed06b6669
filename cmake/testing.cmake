find_package(GTest REQUIRED CONFIG)
find_package(rapidcheck REQUIRED CONFIG)
include(GoogleTest)

# twofacets_add_test(NAME LABEL SOURCES...): one test executable, its cases registered with
# ctest under LABEL (unit, property, reproduce, report).
function(twofacets_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE twofacets::core GTest::gtest GTest::gmock GTest::gtest_main
                        twofacets::warnings)
  if(label STREQUAL "property")
    target_link_libraries(${name} PRIVATE rapidcheck rapidcheck_gtest)
  endif()
  target_compile_definitions(${name} PRIVATE
    TWOFACETS_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec"
    TWOFACETS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()
