#pragma once
// Typed fields of the study plans (reproduce/sensitivity.toml, reproduce/robustness.toml);
// every error is a one-line InputError starting with the value's (or table's) file:line:col.
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toml.hpp>

#include "run/sweep.hpp"

namespace twofacets::study {

struct TomlTable {
  const toml::value& value;
  std::string file;
  std::string what;  // "[[reading]]", "the plan", for messages

  [[noreturn]] void fail(const toml::value& at, const std::string& why) const;
  void allowOnly(const std::set<std::string>& keys) const;
  bool has(const std::string& key) const;
  const toml::value& get(const std::string& key) const;  // a missing key fails at the table
  std::string text(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t min, std::int64_t max) const;
  double number(const std::string& key, double min, double max) const;  // ints accepted
  // A seed range "A-B" (parseSeedRange), its errors at the value's file:line:col.
  SeedRange seedRange(const std::string& key) const;
  // An array of strings (may be empty if allowEmpty), each with its value for messages.
  std::vector<std::pair<std::string, const toml::value*>> texts(const std::string& key, bool allowEmpty) const;
  // An array of tables ([[name]]); missing gives none.
  std::vector<const toml::value*> tables(const std::string& key) const;
};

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

// Letters, digits, '.', '_', '-' only, not starting with '.': safe as a folder name.
bool isFileNameSafe(const std::string& id);

}  // namespace twofacets::study
