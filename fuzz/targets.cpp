#include "fuzz/targets.hpp"

namespace twofacets::fuzz {

const std::vector<Target>& targets() {
  static const std::vector<Target> all{
      {"maze", fuzzMaze},
      {"seeds", fuzzSeeds},
      {"shard", fuzzShard},
      {"set", fuzzSet},
      {"agent", fuzzAgent},
      {"scenario", fuzzScenario},
      {"plan", fuzzPlan},
      {"claims", fuzzClaims},
      {"sensitivity", fuzzSensitivity},
      {"robustness", fuzzRobustness},
      {"stochastic", fuzzStochastic},
      {"game", fuzzGame},
      {"scale", fuzzScale},
      {"mechanism", fuzzMechanism},
      {"textbook", fuzzTextbook},
      {"cross", fuzzCross},
      {"csv", fuzzCsv},
      {"csv_table", fuzzCsvTable},
      {"epochs", fuzzEpochs},
      {"chunk", fuzzChunk},
      {"manifest", fuzzManifest},
      {"seal", fuzzSeal},
  };
  return all;
}

}  // namespace twofacets::fuzz
