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

enum class Metric { steps, estimationError, capped };  // capped: 1 if reached_goal == 0 else 0
enum class Summary { mean, change, adaptationEpoch };
enum class Kind { compare, threshold, within };
enum class Test { welch, mannWhitney, t, wilcoxon };

struct EpochWindow {
  int first = 1;
  int last = 1;  // inclusive
};

struct Claim {
  std::string id, figure, section, quote, statement, testReason;
  std::string where;  // "file:line:col" of the claim's [[claim]] header, for messages
  std::string scenario;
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

struct Family {
  double alpha = 0.05;             // family-wise error rate, Holm step-down over all claims
  std::uint64_t bootstrap = 50000;  // stratified bootstrap replicates for the effect's interval
  double confidence = 0.95;
};

struct ClaimsFile {
  std::string path;
  std::string sha256;
  Family family;
  std::vector<Claim> claims;
};

const char* metricName(Metric m);
const char* summaryName(Summary s);
const char* kindName(Kind k);
const char* testName(Test t);
// Two-sample tests (welch, mann-whitney) compare agents; t and wilcoxon test one sample.
inline bool isTwoSample(Test t) { return t == Test::welch || t == Test::mannWhitney; }
// The effect's location statistic: the mean for welch and t, the median for the rank tests.
inline bool effectUsesMedian(Test t) { return t == Test::mannWhitney || t == Test::wilcoxon; }

}  // namespace twofacets::claims
