#pragma once
// The robustness study (issue 4 item 7) for the report: the share of generated maze triples in
// which each claim is reproduced, with its interval.
#include <string>

#include "io/csv_table.hpp"

namespace twofacets::tex {

// shares.csv (claim,triples,reproduced,not_reproduced,inconclusive,share,ci_low,ci_high).
std::string robustnessTex(const CsvTable& shares);

}  // namespace twofacets::tex
