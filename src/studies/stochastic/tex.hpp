#pragma once
// The stochastic study (twofacets stochastic, issue 15 item 1) as report values and table rows:
// macros, the verdicts at every slip with their counts, and the false-alarm table, every number
// from the study's tables. The sentences are report/studies/stochastic.tex's (issue 22 item 5).
#include <string>

#include "io/csv_table.hpp"

namespace twofacets::tex {

struct StochasticTex {
  std::string defs;      // \tfdef{slip}{...}
  std::string verdicts;  // rows: claim & verdict letter (R, B, C, I, E) at each slip
  std::string counts;    // rows: slip & reproduced & below margin & contradicted & inconclusive & not estimable
  std::string alarms;    // rows: slip & scenario & agent & alarm share & detections & steps & cost
};

// table.csv, verdicts.csv and alarms.csv of a stochastic study (src/studies/stochastic/study.hpp). The
// first point must be the deterministic maze (slip 0), the reference the text compares with.
StochasticTex stochasticTex(const CsvTable& table, const CsvTable& verdicts, const CsvTable& alarms);

}  // namespace twofacets::tex
