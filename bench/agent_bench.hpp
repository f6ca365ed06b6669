#pragma once
// The agent protocol's benchmarks (bench/agent_bench.cpp), registered with the others.
namespace twofacets {
void registerAgentBenchmarks();
}  // namespace twofacets
