#pragma once
// The curves of the report's redrawing of Sutton & Barto's Figures 8.4 and 8.5: per scenario, for
// every agent of the plan and every `every`-th time step, the mean cumulative reward over seeds
// with a 95% band (mean +- t quantile x standard error over seeds), one sealed CSV per scenario.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "run/steps_table.hpp"
#include "studies/textbook/plan.hpp"

namespace twofacets::textbook {

struct CurvePoint {
  long long step = 0;
  double mean = 0, low = 0, high = 0;
};

struct TextbookCurve {
  std::string scenario, agent;
  std::uint64_t firstSeed = 0, lastSeed = 0;  // the runs' seeds, a range (run --seeds A-B)
  std::vector<CurvePoint> points;  // steps every, 2 every, ..., the budget

  const CurvePoint& at(long long step) const;  // InputError if the step is not a row
};

// The band at a step: mean +- t_{(1 + confidence) / 2, n - 1} s / sqrt(n), s the sample standard
// deviation of the seeds' cumulative rewards at that step, n the seeds (at least 2). A t interval
// rather than a bootstrap: a cumulative count over hundreds of steps is close to normal across
// seeds, the band needs no random stream, and it is exact for the mean when all seeds agree (0
// width). `every` must divide the table's steps, and the table's seeds must be a range.
TextbookCurve computeTextbookCurve(const twofacets::StepTable& table, long long every, double confidence = 0.95);

inline constexpr const char* kTextbookCurvesHeader = "scenario,agent,first_seed,last_seed,step,mean,low,high";
inline constexpr const char* kTextbookCurvesFormat = "twofacets textbook-curves v1";

// <out>/<scenario>.csv: the file name of a scenario's curves.
std::string curvesFileName(const std::string& scenario);

// The hash the curves of `scenario` are sealed with: the format, the plan's bytes, `every`, and
// the SHA-256 of each of its agents' steps.csv in the plan's order (`stepsSha256`).
std::string curvesInputs(const TextbookPlan& plan, const std::string& scenario, const std::vector<std::string>& stepsSha256);

// The curves of one scenario (agents in the plan's order), sealed with `inputs`.
std::string textbookCurvesCsv(const std::vector<TextbookCurve>& curves, const std::string& inputs);

// Reads a curves file back: its seal, with `inputs` expected (curvesInputs of the steps files it
// must have been made from), the header, and for each of `agents` in order exactly the rows of
// steps every..budget of `scenario`, numbers finite with low <= mean <= high. InputError
// "path:line: why" or "path: why".
std::vector<TextbookCurve> readTextbookCurves(const std::string& path, const std::string& inputs, const TextbookPlan& plan,
                                              const std::string& scenario);

}  // namespace twofacets::textbook
