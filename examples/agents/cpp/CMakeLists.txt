# An agent in C++ against twofacets as an installed package: configure with
#   cmake -S examples/agents/cpp -B build-agent -DCMAKE_PREFIX_PATH=<where twofacets is installed>
# after `cmake --install build --prefix <that folder>`, then
#   twofacets run --scenario S1 --agent-cmd build-agent/boltzmann_q_agent --seeds 0-99 --out D
cmake_minimum_required(VERSION 3.25)
project(twofacets_example_agent LANGUAGES CXX)

find_package(twofacets 0.1 CONFIG REQUIRED)

add_executable(boltzmann_q_agent boltzmann_q_agent.cpp)
target_link_libraries(boltzmann_q_agent PRIVATE twofacets::core)
