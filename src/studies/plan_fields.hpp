#pragma once
// The fields the study plans share (reproduce/*.toml), read from an io/toml_table.hpp table;
// every error is a one-line InputError starting with the value's file:line:col.
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "io/toml_table.hpp"

namespace twofacets::study {

// An axis value with the text it is set with (--set key=text) and named by (point ids).
struct GridValue {
  double value = 0;
  std::string text;  // the shortest decimal that reads back as `value`
};

struct EpochRange {
  int first = 1, last = 1;  // inclusive
};

// A non-empty array of numbers, strictly increasing, each in the range from low to high (each
// end open or closed; `range` names it for messages: "(0, 1)").
std::vector<GridValue> numberAxis(const TomlTable& t, const std::string& key, double low, double high, bool lowClosed,
                                  bool highClosed, const std::string& range);
// Epochs "A-B", 1 <= A <= B <= 1000000.
EpochRange epochWindow(const TomlTable& t, const std::string& key);

}  // namespace twofacets::study
