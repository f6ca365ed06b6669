# Checks that the optimised runner (src/run/runner.cpp) and the literal reference reading
# (src/run/reference_runner.cpp) agree bit for bit: docs/performance.md.
twofacets_add_test(reference_runner_test unit reference_runner_test.cpp)
# The screened Boltzmann choice never returns an action the literal code would not (spec B1).
twofacets_add_test(boltzmann_screen_test unit boltzmann_screen_test.cpp)
