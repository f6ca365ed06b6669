#pragma once
// Y3 (spec/algorithms.md): the mechanism probe, per epoch. Issue 13 item 3 asks whether, once
// the values have propagated, the Boltzmann choice at the temperature floor is close to uniform
// among the moves that do not bump. Each choice drawn at the floor is measured on the Q row the
// learner holds and the row Q' that B1 draws from (runSeedProbed, src/run/runner.hpp).
#include <cstdint>
#include <vector>

#include "run/runner.hpp"
#include "run/sweep.hpp"

namespace twofacets::study {

// One choice: is the chosen action a maximum of Q(s, .); B1's probability, on Q' at the
// temperature of the draw, of the maxima of Q(s, .) (every maximum counts: learned values tie
// exactly where two moves lead to cells of equal value); and over the moves of s that do not
// bump (only where s has at least two), the spread max - min of Q(s, .) and the gap max - the
// second largest (0 where the maximum is tied).
struct ChoiceMeasure {
  bool greedy = false;
  double pGreedy = 0;
  bool hasSpread = false;
  double spread = 0;
  double gap = 0;
};
ChoiceMeasure measureChoice(const ChoiceProbe& c);

// Sums over the choices of one epoch drawn at the floor (T <= temperature.floor).
struct ProbeEpoch {
  std::int64_t floorSteps = 0;
  std::int64_t greedy = 0;       // of floorSteps
  double pGreedy = 0;            // summed over floorSteps
  std::int64_t spreadSteps = 0;  // of floorSteps, those with a spread
  double spread = 0;             // summed over spreadSteps
  double gap = 0;                // summed over spreadSteps
};

struct ProbedSeed {
  SeedResult result;              // what runSeeds gives for the seed, bit for bit
  std::vector<ProbeEpoch> probe;  // one per epoch
};

// One seed from its stream (R1), probed.
ProbedSeed runProbedSeed(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed,
                         std::uint64_t seed);
// Every seed of the range on `threads` threads, in seed order (P4's partition and streams).
std::vector<ProbedSeed> runProbedSeeds(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed,
                                       SeedRange seeds, int threads, const ProgressFn& progress = {});

}  // namespace twofacets::study
