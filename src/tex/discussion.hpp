#pragma once
// The Discussion of the report (issue 13 item 4): the claims grouped by the facet of the paper's
// thesis they test (report/facets.toml), each with its verdict under the defaults, the
// defaults' and the best combination's verdicts on the confirmation seeds (the sensitivity
// study's Y1a), and the share of generated maze triples in which it is reproduced (the
// robustness study); per facet the counts, as definitions for the text.
#include <optional>
#include <string>
#include <vector>

#include "io/csv_table.hpp"

namespace twofacets::tex {

struct Facet {
  std::string id, title, thesis;
  std::vector<std::string> claims;
};

// Reads report/facets.toml: [[facet]] id, title, thesis, claims. Unknown keys, an id that is
// not letters and digits, an empty claim list or a claim in two facets: InputError at
// file:line:col.
std::vector<Facet> readFacets(const std::string& path);

struct DiscussionTex {
  std::string defs;   // disc/<facet>-{title,thesis,claims,default,notrep,fresh,best,triples}, disc/total-*
  std::string table;  // rows of the facets table
};

// claims: claims.csv (its rows of the paper's family: familyRows in tex/claims_table.hpp); confirm: the sensitivity study's confirm-verdicts.csv; shares: the
// robustness study's shares.csv. Every claim of claims.csv must be in exactly one facet and
// every claim of a facet in claims.csv (InputError otherwise); confirm and shares, when given,
// must hold every claim.
DiscussionTex discussionTex(const std::vector<Facet>& facets, const std::string& facetsFile, const CsvTable& claims,
                            const std::optional<CsvTable>& confirm, const std::optional<CsvTable>& shares);

}  // namespace twofacets::tex
