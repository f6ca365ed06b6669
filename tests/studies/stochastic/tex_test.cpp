// The stochastic study's tex writer (src/studies/stochastic/tex.cpp, issue 22 items 5 and 7):
// values and table rows only, the five verdicts in their letters and counts, the claims that
// move between the deterministic maze and the slips, and its refusals.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "studies/stochastic/tex.hpp"

namespace twofacets::tex {
namespace {

const CsvTable kTable = csvTableOf(
    "point,slip,seeds,reproduced,not_reproduced,inconclusive\np0,0,0-9,2,1,1\np0.1,0.1,0-9,1,2,1\n", "table.csv");
const CsvTable kVerdicts = csvTableOf(
    "claim,p0,p0.1\nC1,reproduced,below_margin\nC2,inconclusive,reproduced\nC3,contradicted,not_estimable\n"
    "C4,reproduced,reproduced\n",
    "verdicts.csv");
const CsvTable kAlarms = csvTableOf(
    "slip,scenario,agent,twin,alarm_share,alarm_low,alarm_high,detections_per_epoch,steps_agent,steps_twin,cost,cost_low,"
    "cost_high\n0.1,S1,dae,q_tmin0.05,0.5,0.4,0.6,2,30,40,-10,-12,-8\n",
    "alarms.csv");

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(StochasticTex, LettersCountsAndMovedClaims) {
  const StochasticTex t = stochasticTex(kTable, kVerdicts, kAlarms);
  EXPECT_TRUE(has(t.verdicts, "C1 & R & B\\\\")) << t.verdicts;
  EXPECT_TRUE(has(t.verdicts, "C3 & C & E\\\\")) << t.verdicts;
  // p & reproduced & below margin & contradicted & inconclusive & not estimable
  EXPECT_TRUE(has(t.counts, "$0$ & 2 & 0 & 1 & 1 & 0\\\\")) << t.counts;
  EXPECT_TRUE(has(t.counts, "$0.1$ & 2 & 1 & 0 & 0 & 1\\\\")) << t.counts;
  EXPECT_TRUE(has(t.defs, "\\tfdef{slip}{lost}{C1}")) << t.defs;    // reproduced at 0 only
  EXPECT_TRUE(has(t.defs, "\\tfdef{slip}{gained}{C2}")) << t.defs;  // reproduced at a slip only
  EXPECT_TRUE(has(t.defs, "\\tfdef{slip}{claims}{4}")) << t.defs;
  EXPECT_TRUE(has(t.defs, "\\tfdef{slip}{points}{2}")) << t.defs;
  EXPECT_TRUE(has(t.defs, "\\tfdef{slip}{largest}{0.1}")) << t.defs;
  EXPECT_TRUE(has(t.alarms, "0.1 & S1 & dae & 0.5 [0.4, 0.6]")) << t.alarms;
  // No sentence is assembled here: the paragraphs are report/studies/stochastic.tex's.
  EXPECT_FALSE(has(t.defs, "paragraph")) << t.defs;
}

TEST(StochasticTex, NoMovedClaimReadsNone) {
  const CsvTable same = csvTableOf("claim,p0,p0.1\nC1,reproduced,reproduced\nC2,inconclusive,contradicted\n", "verdicts.csv");
  const StochasticTex t = stochasticTex(kTable, same, kAlarms);
  EXPECT_TRUE(has(t.defs, "\\tfdef{slip}{lost}{none}")) << t.defs;
  EXPECT_TRUE(has(t.defs, "\\tfdef{slip}{gained}{none}")) << t.defs;
}

TEST(StochasticTex, RefusesAnUnknownVerdictAndATableWithoutTheDeterministicMaze) {
  const CsvTable old = csvTableOf("claim,p0,p0.1\nC1,not_reproduced,reproduced\n", "verdicts.csv");
  try {
    (void)stochasticTex(kTable, old, kAlarms);
    FAIL() << "not_reproduced was accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "verdicts.csv:2: verdict 'not_reproduced'")) << e.what();
  }
  const CsvTable slippery = csvTableOf("point,slip,seeds,reproduced,not_reproduced,inconclusive\np0.1,0.1,0-9,1,2,1\n",
                                       "table.csv");
  EXPECT_THROW((void)stochasticTex(slippery, kVerdicts, kAlarms), InputError);
}

}  // namespace
}  // namespace twofacets::tex
