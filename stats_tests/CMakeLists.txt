# Unit tests (ctest -L unit) of the statistics (src/stats) and of the claims engine
# (src/claims): claims file, per-seed summaries, verdicts, power, A-vs-A, curves. The synthetic
# results and claims files are in data/.
twofacets_add_test(stats_test unit
  descriptive_test.cpp t_tests_test.cpp rank_tests_test.cpp holm_test.cpp bootstrap_test.cpp
  clopper_pearson_test.cpp resampled_location_test.cpp)
twofacets_add_test(claims_test unit
  claims_file_test.cpp epochs_table_test.cpp per_seed_test.cpp verdict_test.cpp power_aa_test.cpp
  curves_test.cpp)
target_include_directories(claims_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(claims_test PRIVATE nlohmann_json::nlohmann_json)  # the sealed fixtures

add_test(NAME stats_cli_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stats_cli_test.sh $<TARGET_FILE:twofacets>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/spec $<TARGET_FILE:twofacets_seal_fixtures>)
set_tests_properties(stats_cli_test PROPERTIES LABELS unit TIMEOUT 120)

# src/stats against Armadillo as an independent numerical oracle (armadillo_oracle_test.cpp
# says why); the only target that links Armadillo.
twofacets_add_test(stats_oracle_test unit armadillo_oracle_test.cpp)
target_link_libraries(stats_oracle_test PRIVATE twofacets::armadillo)
