#pragma once
// The manifests of `run` and `sweep` as documents, before they are sealed; and the record a
// manifest keeps of the epochs.csv beside it (O6). Private to the library (nlohmann::json is not
// part of twofacets::core's interface).
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/spec.hpp"
#include "run/sweep.hpp"

namespace twofacets {

nlohmann::ordered_json manifestDocument(const RunConfig& config, SeedRange seeds, int threads,
                                        const std::vector<std::string>& argv);

// {"lines", "inputs", "sha256"} of the sealed file, and the seeds and epochs its rows hold.
nlohmann::ordered_json epochsOutputRecord(std::string_view sealedEpochs, const std::string& origin, SeedRange seeds,
                                          int epochs);

}  // namespace twofacets
