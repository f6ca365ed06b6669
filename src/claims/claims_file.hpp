#pragma once
// Reading spec/claims.toml. Every problem (syntax, unknown key, missing key, wrong type, value
// out of range, inconsistent combination) is a one-line twofacets::InputError that starts with
// "file:line:col".
#include <string>

#include "claims/claim.hpp"

namespace twofacets::claims {

ClaimsFile readClaimsFile(const std::string& path);

}  // namespace twofacets::claims
