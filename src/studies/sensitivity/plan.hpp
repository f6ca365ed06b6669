#pragma once
// reproduce/sensitivity.toml: the alternative readings of the ambiguity register, as data.
#include <string>
#include <vector>

#include "studies/point.hpp"

namespace twofacets::study {

struct Reading {
  std::string id;         // file-name safe, e.g. "A6-printed"
  std::string ambiguity;  // "A6"
  std::string label;      // one line
  std::vector<std::string> sets;  // "key=value", each key a switch the register lists under `ambiguity`
  std::string where;      // file:line:col of its [[reading]]
};

// A register switch deliberately left at its default, with the reason.
struct Unvaried {
  std::string key, why;
};

// The confirmation on fresh seeds (issue 13 item 2), declared before any result is seen: the
// readings the study singles out (spec/algorithms.md Y1a) are run again on `seeds`, or on
// `testSeeds` when the study runs on the figures plan's test seeds.
struct ConfirmSeeds {
  SeedRange seeds, testSeeds;
  std::string where;  // file:line:col of [confirm], for the overlap check's message
};

struct SensitivityPlan {
  std::string file, sha256;
  std::vector<Reading> readings;
  std::vector<Unvaried> unvaried;
  ConfirmSeeds confirm;
};

// The switches no reading may set: the seeds (A15) and the mazes (A16, the robustness study's).
bool isExcludedSwitch(const std::string& key);

// Reads and checks the plan: unknown keys, ids that are not file-name safe, "default"/"best" or
// repeated, an ambiguity not in the register, a key that is not one of that entry's switches,
// a malformed assignment, a value the spec rejects (every pair of ctx.plan is resolved), and a
// key set twice: InputErrors naming file:line:col.
SensitivityPlan loadSensitivityPlan(const std::string& path, const StudyContext& ctx);

// Keys of "key=value" assignments.
std::vector<std::string> setKeys(const std::vector<std::string>& sets);

}  // namespace twofacets::study
