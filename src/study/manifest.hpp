#pragma once
// What every manifest the studies write starts with. Private to src/study (nlohmann::json is
// not part of twofacets::core's interface).
#include <string>

#include <nlohmann/json.hpp>

#include "claims/claim.hpp"
#include "study/point.hpp"

namespace twofacets::study {

// tool, version, git_commit, command, threads.
nlohmann::ordered_json manifestHead(const StudyContext& ctx);
// The head, then the study's name, its plan, the figures plan and the claims file (each with its
// SHA-256), the seeds, the root seed and the power replicates.
nlohmann::ordered_json studyManifest(const StudyContext& ctx, const std::string& study, const std::string& planFile,
                                     const std::string& planSha256, const claims::ClaimsFile& claims);

}  // namespace twofacets::study
