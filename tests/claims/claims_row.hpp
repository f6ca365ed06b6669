#pragma once
// A claims.csv row for tests of the tables' readers (src/study, src/tex), built by column name
// so that a test does not depend on the order of claims::kClaimsHeader.
#include <map>
#include <sstream>
#include <string>

#include "claims/report.hpp"

namespace twofacets::claims::test {

// One claims.csv row in kClaimsHeader's column order: the named cells as given (quote them
// yourself), the others filled with plausible values of a reproduced paper claim.
inline std::string claimsRow(const std::map<std::string, std::string>& cells) {
  const std::map<std::string, std::string> defaults{
      {"statement", "\"s\""}, {"family", "paper"},    {"role", "confirmatory"}, {"estimand", "mean"}, {"unit", "seed"},
      {"pairing", "independent"}, {"test", "welch"}, {"verdict", "reproduced"}, {"p_value", "0.001"},
      {"p_adjusted", "0.01"},   {"p_short_adjusted", "1"}, {"p_opposite_adjusted", "1"}, {"effect", "2.5"},
      {"ci_low", "1"},          {"ci_high", "4"},       {"ci_level_claimed", "0.99"}, {"ci_level_other", "0.95"},
      {"n_seeds", "10"},        {"power", "0.9"},       {"alternative", "1.5"},   {"mde", "1.2"},
      {"paper_effect", "2"},    {"informative", "n/a"}};
  std::stringstream header(kClaimsHeader);
  std::string column, row;
  while (std::getline(header, column, ',')) {
    std::string value = column == "claim" ? "C1" : "";
    if (const auto d = defaults.find(column); d != defaults.end()) value = d->second;
    if (const auto c = cells.find(column); c != cells.end()) value = c->second;
    row += (row.empty() ? "" : ",") + value;
  }
  return row + "\n";
}

}  // namespace twofacets::claims::test
