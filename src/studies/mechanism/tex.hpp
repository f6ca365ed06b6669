#pragma once
// The mechanism study (twofacets mechanism, issue 13 item 3) as report text: macros, a generated
// paragraph whose every number comes from the study's tables, and the heat maps' data.
#include <string>

#include "io/csv_table.hpp"

namespace twofacets::tex {

struct MechanismTex {
  std::string defs;     // \tfdef{mech}{...}: the points, counts, probe numbers and the paragraph
  std::string heatmap;  // fig/mechanism.csv: panel,x,y,value (one row per panel and cell)
  std::string panels;   // fig/mechanism-panels.gp: the panels' count, titles and axis labels
};

// grid.csv and pairs.csv of a mechanism study (src/studies/mechanism/study.hpp's headers). The grid
// must hold the defaults' point and exactly one most paper-like point and one confirmation.
MechanismTex mechanismTex(const CsvTable& grid, const CsvTable& pairs);

}  // namespace twofacets::tex
