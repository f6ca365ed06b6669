// The minimal agent of the protocol's benchmark: twofacets::agent::UniformPolicy served over
// stdin and stdout (src/agent/endpoint.hpp). bench/twofacets_bench.cpp runs the same policy in
// process as the baseline, and tests/agent/external_run_test checks the two write the same rows.
#include "agent/endpoint.hpp"
#include "agent/uniform_policy.hpp"

int main() {
  twofacets::agent::UniformPolicy policy;
  return twofacets::agent::serve(policy);
}
