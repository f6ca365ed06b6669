#pragma once
// Reading spec/claims.toml. Every problem (syntax, unknown key, missing key, wrong type, value
// out of range, inconsistent combination) is a one-line twofacets::InputError that starts with
// "file:line:col".
#include <string>
#include <vector>

#include "claims/claim.hpp"

namespace twofacets::claims {

ClaimsFile readClaimsFile(const std::string& path);

// The claims of the named families only (in the file's order), the names recorded in
// selectedFamilies. A name that is no family of the file is an InputError naming `flag`.
ClaimsFile onlyFamilies(const ClaimsFile& file, const std::vector<std::string>& families, const std::string& flag);
// The paper's own claims (family "paper"): what the A-vs-A check, the studies and the
// Discussion work on.
ClaimsFile paperFamily(const ClaimsFile& file);
// The claims of `file` as a study's (issue 21 item 9): each labelled with the study's family
// ("sensitivity", "cross", ...; Holm then runs over them together, as over the one family they
// came from) and exploratory, since a study tests them at settings no one pre-registered.
// selectedFamilies (the families they were taken from) is kept.
ClaimsFile asExploratory(ClaimsFile file, const std::string& family);

// Each claim's scenario resolved in the spec folder (config/spec.hpp): it must exist, a claim
// on a scenario under the time-step budget (budget.steps > 0, P5: it writes steps.csv) must
// use metric 'goals' and windows within the budget, and a claim on an epoch scenario an epoch
// metric and windows within its epochs. InputError at the claim's file:line:col otherwise.
void checkClaimScenarios(const ClaimsFile& file, const std::string& specDir);

}  // namespace twofacets::claims
