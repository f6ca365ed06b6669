# The reproduction's tests (ctest -L reproduce): the sweep's chunk partition, shards and
# chunk checks, the plan reader, and sweep/merge end to end (tests/sweep_test.sh). All run
# in seconds: they use tests/tiny.toml (2 pairs, 20 seeds, 3 seeds a chunk) or the figures'
# plan with its test_seeds, with the epochs shortened by --set.
foreach(area IN ITEMS chunks plan sweep_merge studies)
  twofacets_add_test(reproduce_${area}_test reproduce tests/${area}_test.cpp)
  target_compile_definitions(reproduce_${area}_test PRIVATE
    TWOFACETS_REPRODUCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
target_link_libraries(reproduce_sweep_merge_test PRIVATE nlohmann_json::nlohmann_json)  # sealed manifests

add_test(NAME reproduce_sweep_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/sweep_test.sh $<TARGET_FILE:twofacets>
                 ${PROJECT_SOURCE_DIR}/spec ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(reproduce_sweep_test PROPERTIES LABELS reproduce TIMEOUT 300)

# The studies (issue 4 items 6-7) end to end: twofacets sensitivity, robustness, maze generate.
add_test(NAME reproduce_studies_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/studies_test.sh $<TARGET_FILE:twofacets>
                 ${PROJECT_SOURCE_DIR}/spec ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(reproduce_studies_cli_test PROPERTIES LABELS reproduce TIMEOUT 300)

# Intermediate files that cannot be silently wrong (spec/algorithms.md O3-O8, issue 17).
add_test(NAME reproduce_integrity_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/integrity_test.sh $<TARGET_FILE:twofacets>
                 ${PROJECT_SOURCE_DIR}/spec ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(reproduce_integrity_test PROPERTIES LABELS reproduce TIMEOUT 300)
