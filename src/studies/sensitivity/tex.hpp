#pragma once
// The sensitivity study (issue 4 item 6) for the report: the readings table with their counts,
// a numeric verdict matrix for the heat map, and the confirmation on fresh seeds (Y1a).
#include <string>

#include "io/csv_table.hpp"

namespace twofacets::tex {

struct SensitivityTex {
  std::string defs;     // number of readings, the default's and the best combination's counts
  std::string table;    // rows: reading, ambiguity, label, settings, counts
  std::string heatmap;  // CSV for gnuplot's `matrix rowheaders columnheaders`: 1, 0, -1
};

// `verdictCode`: reproduced 1, inconclusive 0, not_reproduced -1 (anything else: InputError).
int verdictCode(const std::string& verdict, const std::string& where);

// readings.csv (reading,ambiguity,label,settings,reproduced,not_reproduced,inconclusive) and
// table.csv (claim,<reading ids>); every reading of readings.csv must be a column of table.csv.
SensitivityTex sensitivityTex(const CsvTable& readings, const CsvTable& table);

// Y1a: confirm.csv (reading,settings,seeds,exploratory_reproduced,reproduced,not_reproduced,
// inconclusive) and confirm-verdicts.csv (claim,reading,exploratory,confirmatory,...): a row per
// confirmed reading (its exploratory and confirmatory counts, the claims whose verdict moved)
// and definitions sens/confirm-<id>-reproduced, sens/confirm-seeds, sens/confirmed.
struct ConfirmTex {
  std::string defs, table;
};
ConfirmTex confirmTex(const CsvTable& confirm, const CsvTable& verdicts);

}  // namespace twofacets::tex
