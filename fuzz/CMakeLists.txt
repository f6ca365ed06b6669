# The fuzz targets (fuzz/targets.hpp) are a library every build has, so that
# tests/fuzz/fuzz_replay_test.cpp replays their seed corpora and regression inputs in the normal test
# run and in the sanitizer build. With TWOFACETS_FUZZ (clang), one libFuzzer executable per
# target: `make -f Makefile.paper fuzz` (fuzz/run.sh) runs them.
include(target_list.cmake)

add_library(twofacets_fuzz_targets STATIC
  targets.cpp contract.cpp text_targets.cpp toml_targets.cpp plan_targets.cpp csv_targets.cpp)
target_include_directories(twofacets_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})  # "fuzz/..."
# nlohmann_json: the manifest targets write sealed manifests (core/json_seal.hpp).
target_link_libraries(twofacets_fuzz_targets PUBLIC twofacets::core
                      PRIVATE nlohmann_json::nlohmann_json twofacets::warnings)
target_compile_definitions(twofacets_fuzz_targets PRIVATE
  TWOFACETS_FUZZ_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec"
  TWOFACETS_FUZZ_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# Copied at every build (a few dozen small files), so the corpora follow the spec and the data.
set(TWOFACETS_FUZZ_CORPUS_DIR ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_custom_target(twofacets_fuzz_corpus
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${TWOFACETS_FUZZ_CORPUS_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/corpus.cmake
  COMMENT "Staging the fuzz seed corpora")

if(TWOFACETS_FUZZ)
  set(executables "")
  foreach(name IN LISTS TWOFACETS_FUZZ_TARGETS)
    add_executable(fuzz_${name} fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE TWOFACETS_FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE twofacets_fuzz_targets twofacets::warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_${name} twofacets_fuzz_corpus)
    list(APPEND executables fuzz_${name})
  endforeach()
  add_custom_target(fuzz_all DEPENDS ${executables})
  # What fuzz/run.sh runs, one target a line.
  list(JOIN TWOFACETS_FUZZ_TARGETS "\n" lines)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${lines}\n")
endif()

if(TWOFACETS_BUILD_TESTS)
  twofacets_add_test(fuzz_replay_test unit ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_replay_test.cpp)
  list(JOIN TWOFACETS_FUZZ_TARGETS "," names)
  target_link_libraries(fuzz_replay_test PRIVATE twofacets_fuzz_targets)
  target_compile_definitions(fuzz_replay_test PRIVATE
    TWOFACETS_FUZZ_CORPUS_DIR="${TWOFACETS_FUZZ_CORPUS_DIR}"
    TWOFACETS_FUZZ_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/data/fuzz"
    TWOFACETS_FUZZ_TARGET_NAMES="${names}")
  add_dependencies(fuzz_replay_test twofacets_fuzz_corpus)
endif()
