#pragma once
// One claim of the paper as a testable statement (the schema of spec/claims.toml), and the
// family of claims tested together.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stats/direction.hpp"

namespace twofacets::claims {

using stats::Direction;

// capped: 1 if reached_goal == 0 else 0. goals: the goals reached at a time step (0 or 1), read
// from steps.csv (a scenario under the time-step budget, P5), its windows in time steps.
enum class Metric { steps, estimationError, capped, goals };
// total: the metric summed over the window (for goals: the goals reached in it).
enum class Summary { mean, change, adaptationEpoch, total };
enum class Kind { compare, threshold, within };
enum class Test { welch, mannWhitney, t, wilcoxon };

// Epochs, or time steps for a claim on steps.csv (metric goals).
struct EpochWindow {
  int first = 1;
  int last = 1;  // inclusive
};

// The families of claims: Holm runs within each. "paper" (the default): Zhang & Pan's claims;
// "textbook": Sutton & Barto's changing mazes (issue 14).
inline constexpr const char* kPaperFamily = "paper";
inline constexpr const char* kTextbookFamily = "textbook";

struct Claim {
  std::string id, figure, section, quote, statement, testReason;
  std::string where;  // "file:line:col" of the claim's [[claim]] header, for messages
  std::string scenario;
  std::string family = kPaperFamily;
  Metric metric = Metric::steps;
  Summary summary = Summary::mean;
  std::vector<EpochWindow> windows;  // one for mean / adaptation_epoch, two for change
  Kind kind = Kind::compare;
  std::vector<std::string> agents;  // two for compare, one otherwise
  Direction direction = Direction::greater;
  double threshold = 0.0;  // kind = threshold only
  double minEffect = 0.0;  // >= 0, applied in the claimed direction
  // The effect the paper's text states or implies, on the scale of the claim's effect (signed,
  // beyond min_effect in the claimed direction); absent where it states only a direction.
  std::optional<double> paperEffect;
  Test test = Test::welch;
  // summary = adaptation_epoch only
  int optimalSteps = 0;
  double tolerance = 0.0;
  int runLength = 0;
};

// The [family] table: the error rate and intervals every family of claims uses.
struct Family {
  double alpha = 0.05;             // family-wise error rate, Holm step-down within each family of claims
  std::uint64_t bootstrap = 50000;  // stratified bootstrap replicates for the effect's interval
  double confidence = 0.95;
};

struct ClaimsFile {
  std::string path;
  std::string sha256;
  Family family;
  std::vector<Claim> claims;
  // The families kept by onlyFamilies (claims_file.hpp), sorted, in the verdicts' inputs; empty: the
  // whole file.
  std::vector<std::string> selectedFamilies;
};

// A claim on steps.csv (time steps), not epochs.csv.
inline bool onTimeSteps(const Claim& c) { return c.metric == Metric::goals; }

const char* metricName(Metric m);
const char* summaryName(Summary s);
const char* kindName(Kind k);
const char* testName(Test t);
// Two-sample tests (welch, mann-whitney) compare agents; t and wilcoxon test one sample.
inline bool isTwoSample(Test t) { return t == Test::welch || t == Test::mannWhitney; }
// The effect's location statistic: the mean for welch and t, the median for the rank tests.
inline bool effectUsesMedian(Test t) { return t == Test::mannWhitney || t == Test::wilcoxon; }

}  // namespace twofacets::claims
