# twofacets_bench: Google Benchmark throughput of every agent preset, the environment floor, the
# shared naive baseline compiled in, and the Figure 4 sweep. docs/performance.md.
find_package(benchmark REQUIRED)
add_executable(twofacets_bench twofacets_bench.cpp)
target_link_libraries(twofacets_bench PRIVATE twofacets::core benchmark::benchmark Threads::Threads twofacets::warnings)
target_compile_definitions(twofacets_bench PRIVATE TWOFACETS_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec"
  TWOFACETS_SCALE_PLAN="${PROJECT_SOURCE_DIR}/reproduce/scale.toml" TWOFACETS_FIGURES_PLAN="${PROJECT_SOURCE_DIR}/reproduce/figures.toml")
set_target_properties(twofacets_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
