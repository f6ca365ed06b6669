# twofacets_bench: Google Benchmark throughput of every agent preset, the environment floor, the
# shared naive baseline compiled in, and the Figure 4 sweep. docs/performance.md.
# twofacets_echo_agent: the protocol's minimal agent (issue 24), for the benchmark and the tests.
add_executable(twofacets_echo_agent echo_agent.cpp)
target_link_libraries(twofacets_echo_agent PRIVATE twofacets::core twofacets::warnings)
set_target_properties(twofacets_echo_agent PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
find_package(benchmark REQUIRED)
add_executable(twofacets_bench twofacets_bench.cpp agent_bench.cpp)
target_link_libraries(twofacets_bench PRIVATE twofacets::core benchmark::benchmark Threads::Threads twofacets::warnings)
target_compile_definitions(twofacets_bench PRIVATE TWOFACETS_SPEC_DIR="${PROJECT_SOURCE_DIR}/spec"
  TWOFACETS_SCALE_PLAN="${PROJECT_SOURCE_DIR}/reproduce/scale.toml" TWOFACETS_FIGURES_PLAN="${PROJECT_SOURCE_DIR}/reproduce/figures.toml"
  TWOFACETS_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/agents" TWOFACETS_ECHO_AGENT="$<TARGET_FILE:twofacets_echo_agent>")
add_dependencies(twofacets_bench twofacets_echo_agent)
set_target_properties(twofacets_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
