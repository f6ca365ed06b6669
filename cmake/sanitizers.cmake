# AddressSanitizer and UndefinedBehaviorSanitizer (make -f Makefile.paper sanitize) and the
# libFuzzer build (make -f Makefile.paper fuzz). The flags are an INTERFACE target on
# twofacets_core's PUBLIC link interface: the library and everything that links it (the CLI,
# every test, the fuzz targets) are instrumented, nothing else is, and no global flag is set.
# -fno-sanitize-recover=all: a finding stops the process, so a test cannot pass over one.
option(TWOFACETS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TWOFACETS_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies the sanitizers)" OFF)

add_library(twofacets_sanitizers INTERFACE)
add_library(twofacets::sanitizers ALIAS twofacets_sanitizers)
if(TWOFACETS_SANITIZE OR TWOFACETS_FUZZ)
  target_compile_options(twofacets_sanitizers INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(twofacets_sanitizers INTERFACE -fsanitize=address,undefined)
  # g++ 12's flow analysis sees the instrumented code, not ours: with ASan it reports
  # std::function members inside <regex> as maybe uninitialised (src/study/register.cpp), which
  # the plain build, where -Werror keeps the warning, does not.
  target_compile_options(twofacets_sanitizers INTERFACE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
if(TWOFACETS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TWOFACETS_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage feedback for libFuzzer in all instrumented code; its main() is linked only into
  # the fuzz executables (fuzz/CMakeLists.txt).
  target_compile_options(twofacets_sanitizers INTERFACE -fsanitize=fuzzer-no-link)
endif()
target_link_libraries(twofacets_core PUBLIC twofacets_sanitizers)
