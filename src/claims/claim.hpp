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
// welch, t, paired_t: the mean; rmst: the restricted mean survival time (z test with its
// Kaplan-Meier variance); share: a mean share of epochs in [0, 1] (stats/proportion.hpp);
// mann-whitney and wilcoxon: rank tests, kept for claims built in code before issue 21 and for
// the previous rule (previous_test), not for a pre-registered estimand.
enum class Test { welch, mannWhitney, t, wilcoxon, pairedT, rmst, share };

// What a claim's sentence is about, on the per-seed summaries (spec/claims.md, "Estimands"):
// mean: the mean over units; rmst: the restricted mean of a time censored at a horizon, with the
// share of units that have the event beside it; share: the mean of per-unit shares of epochs
// (a bounded proportion); median: the median, the location the rank tests' effect used (legacy
// only). unstated: a claim built in code without one; resolveStatistic fills it from its test.
enum class Estimand { unstated, mean, rmst, share, median };
// none: one sample (threshold); within: two windows of the same run (the per-seed change);
// independent: two agents on independent streams (two presets, spec/algorithms.md R1);
// paired: two agents whose runs share streams unit by unit (the game's opponent, W2).
enum class Pairing { none, within, independent, paired };
// The unit of replication: the seed, or the maze (a generated triple, the scale study).
enum class Unit { seed, maze };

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
  // Pre-registered and tested as such (the claims files' families), or exploratory: a claim a
  // study derives from them at another setting (issue 21 item 9).
  bool confirmatory = true;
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
  Estimand estimand = Estimand::unstated;
  Pairing pairing = Pairing::independent;
  Unit unit = Unit::seed;
  // estimand = rmst: the horizon tau of the restricted mean; a per-seed value >= tau is censored
  // there (the adaptation epoch's "never" is the window's end + 1).
  double horizon = 0.0;
  // The test of the claim as first registered (2026-12-12), when issue 21 changed it: the
  // previous rule's verdict is computed with it for the report's table of changed verdicts.
  std::optional<Test> previousTest;
  // What one unit's number is, for a claim built in code whose measure the summaries above do not
  // describe (the scale study's epochs after the change, per maze); empty: from the summary.
  std::string unitValueText;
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
const char* estimandName(Estimand e);
const char* pairingName(Pairing p);
const char* unitName(Unit u);
// The claim's first agent against its second (compare), not one sample against a reference.
inline bool comparesTwo(const Claim& c) { return c.kind == Kind::compare; }
// Two-sample rank / mean tests of the previous rule (welch, mann-whitney).
inline bool isTwoSample(Test t) { return t == Test::welch || t == Test::mannWhitney; }
// The effect's location statistic of the previous rule: the mean for welch and t, the median for
// the rank tests.
inline bool effectUsesMedian(Test t) { return t == Test::mannWhitney || t == Test::wilcoxon; }

// A claim built in code (the game, the scale study, a study point's copy) may leave its
// estimand unstated: it is then its test's (welch, t, paired_t: mean; rmst, and any claim on an
// adaptation epoch: rmst, horizon = window end + 1 unless set; share: share; the rank tests:
// median), its pairing its kind's (threshold: none, within: within), unchanged otherwise.
Claim resolveStatistic(Claim c);

}  // namespace twofacets::claims
