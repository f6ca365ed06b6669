cmake_minimum_required(VERSION 3.25)
project(twofacets VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Reference implementation and reproduction suite for Zhang & Pan (IAT 2006)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TWOFACETS_WERROR "Treat warnings as errors" OFF)
set(TWOFACETS_IS_TOP ${PROJECT_IS_TOP_LEVEL})
option(TWOFACETS_BUILD_TESTS "Build the tests" ${TWOFACETS_IS_TOP})

include(cmake/dependencies.cmake)
include(cmake/warnings.cmake)
include(cmake/version.cmake)

add_subdirectory(src)
include(cmake/sanitizers.cmake)  # after src: it adds to twofacets_core's link interface
include(cmake/install.cmake)     # after both: the exported package (find_package(twofacets))
if(TWOFACETS_IS_TOP)
  add_subdirectory(bench)
endif()

if(TWOFACETS_BUILD_TESTS)
  enable_testing()
  include(cmake/testing.cmake)
  add_subdirectory(tests)     # every GoogleTest suite and test script, by area (tests/CMakeLists.txt)
  add_subdirectory(property)  # the RapidCheck properties
endif()

# Fuzz targets (issue 17): their library and replay test in every build, the libFuzzer
# executables with TWOFACETS_FUZZ. Last, so that the tests' helpers are defined.
add_subdirectory(fuzz)
