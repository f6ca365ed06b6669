#pragma once
// O7 (spec/algorithms.md): a sealed JSON document (a manifest) has a last member "seal", the
// SHA-256 of the compact dump of the document without that member. nlohmann::json's dump of a
// document it parsed from its own dump is the same text, so the check needs no canonical form of
// our own. Private to the library: nlohmann::json is not part of twofacets::core's interface.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace twofacets {

// The document with "seal" added last; the text to write (two-space indented, final newline).
std::string sealJson(nlohmann::ordered_json document);
// Parses and checks a sealed document; the returned document has no "seal" member.
// InputError "<origin>: ..." for text that is not JSON, has no seal or does not match it.
nlohmann::ordered_json unsealJson(std::string_view text, const std::string& origin);

}  // namespace twofacets
