#pragma once
// The literal reading of P1-P3 (spec/algorithms.md), kept as the reference the fast runSeed
// (run/runner.hpp) is checked against (tests/run/reference_runner_test.cpp). It does the
// slow, obvious thing at every step:
// - the Boltzmann draw is sampleBoltzmann (the rule's code, exp of every action);
// - recency is the clocked Recency of the fast loop (X2-X3: it returns the literal
//   RecencyTable's doubles exactly, tests/explore/recency_test and property/recency_prop), so
//   that the composed learners' cost per step does not grow with the maze (issue 15 item 4);
// - the detector keeps every pair's observations in a plain std::vector and recomputes the
//   test from the latest ones (D1-D4), with no ring buffer and no shortcut;
// - the transition is worked out from the maze with neighbour() every step (E1-E2), and the
//   target is stepTarget (L2).
// It is also the composition of every piece, so it runs what the fast loop does not cover
// (needsComposedLoop): epsilon-greedy selection (B3), Dyna's model and planning (K1-K3), the
// square-root bonus and the bonus in planning (X1, K3, A17), the time-step budget (P5). For the
// paper's agents on the paper's protocol it is the check of runSeed, several times slower.
#include <vector>

#include "run/runner.hpp"

namespace twofacets {

// Same contract as runSeed: the same records, and the same trace, for the same inputs.
std::vector<EpochRecord> runSeedReference(const Scenario& scenario, const AgentParams& agent, Rng rng,
                                          const TraceSink* trace = nullptr);

}  // namespace twofacets
