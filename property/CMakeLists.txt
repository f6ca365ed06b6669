# Property-based tests (RapidCheck on GoogleTest), label "property". They are declared here
# rather than with twofacets_add_test so that ctest can run them with a fixed RapidCheck seed:
# the discovered tests get RC_PARAMS through their ENVIRONMENT property. Run an executable by
# hand for a random seed or more cases (property/README.md).
set(TWOFACETS_RC_PARAMS "seed=20061218 max_success=200" CACHE STRING
    "RC_PARAMS given to the property tests under ctest")

function(twofacets_add_property name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE twofacets::core rapidcheck rapidcheck_gtest
                        GTest::gtest GTest::gtest_main twofacets::warnings)
  target_compile_definitions(${name} PRIVATE TWOFACETS_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec")
  gtest_discover_tests(${name} PROPERTIES LABELS property
                       ENVIRONMENT "RC_PARAMS=${TWOFACETS_RC_PARAMS}" DISCOVERY_TIMEOUT 60)
endfunction()

twofacets_add_property(boltzmann_prop boltzmann_prop.cpp)
twofacets_add_property(temperature_prop temperature_prop.cpp)
twofacets_add_property(recency_prop recency_prop.cpp)
twofacets_add_property(q_update_prop q_update_prop.cpp)
twofacets_add_property(detector_prop detector_prop.cpp)
twofacets_add_property(runner_prop runner_prop.cpp)
twofacets_add_property(maze_prop maze_prop.cpp)
target_link_libraries(maze_prop PRIVATE Eigen3::Eigen)  # value iteration as an independent oracle for M3
twofacets_add_property(textbook_prop textbook_prop.cpp)
twofacets_add_property(slip_prop slip_prop.cpp)  # E3 and M3a (issue 15 item 1)
twofacets_add_property(scale_prop scale_prop.cpp)  # G4-G6 (issue 15 item 3)
twofacets_add_property(game_prop game_prop.cpp)  # issue 15 item 2: B1 at any action count, W7
twofacets_add_property(verdict_prop verdict_prop.cpp)  # issue 21: the five-way verdict, Holm, pairing
