# Checks that the optimised runner (src/run/runner.cpp) and the literal reference reading
# (src/run/reference_runner.cpp) agree bit for bit: docs/performance.md.
twofacets_add_test(reference_runner_test unit reference_runner_test.cpp)
