#pragma once
// What every manifest and JSON sidecar of the suite starts with: the tool that wrote it, its
// version and commit. Private to the library (nlohmann::json is not part of twofacets::core's
// interface); the documents are sealed by io/json_seal.hpp.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/files.hpp"
#include "twofacets/version_info.hpp"

namespace twofacets {

// O11a: the SHA-256 of a study point's "inputs" (its compact dump), which the study's manifest
// records for the point and `verify` recomputes from the point's manifest.
inline std::string pointInputsSha256(const nlohmann::ordered_json& inputs) { return sha256Hex(inputs.dump()); }

// {"tool": TOOL, "version": ..., "git_commit": ...}: the members after them are the document's own.
inline nlohmann::ordered_json manifestHead(std::string_view tool) {
  nlohmann::ordered_json j;
  j["tool"] = tool;
  j["version"] = build::kVersion;
  j["git_commit"] = build::kGitCommit;
  return j;
}

}  // namespace twofacets
