# Every dependency comes from a Debian package (scripts/install-deps.sh); nothing is vendored
# or downloaded. Libraries without an imported target get an INTERFACE wrapper here.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # maze/slip_values (M3a, policy iteration); property/maze_prop (value iteration, an oracle for M3)
find_package(Boost 1.74 REQUIRED CONFIG)
find_package(Armadillo REQUIRED)  # only tests/stats (stats_oracle_test) links it (an independent oracle)
find_package(CLI11 REQUIRED CONFIG)
find_package(toml11 REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

if(NOT TARGET twofacets::armadillo)
  add_library(twofacets_armadillo INTERFACE)
  target_include_directories(twofacets_armadillo SYSTEM INTERFACE ${ARMADILLO_INCLUDE_DIRS})
  target_link_libraries(twofacets_armadillo INTERFACE ${ARMADILLO_LIBRARIES})
  add_library(twofacets::armadillo ALIAS twofacets_armadillo)
endif()

# pcg-cpp is header-only and ships no CMake package.
find_path(PCG_INCLUDE_DIR pcg_random.hpp REQUIRED)
if(NOT TARGET twofacets::pcg)
  add_library(twofacets_pcg INTERFACE)
  target_include_directories(twofacets_pcg SYSTEM INTERFACE ${PCG_INCLUDE_DIR})
  add_library(twofacets::pcg ALIAS twofacets_pcg)
endif()
