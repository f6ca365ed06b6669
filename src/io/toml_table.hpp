#pragma once
// One table of a TOML file the suite reads (a spec file, a plan, the claims), with typed access:
// every error is a one-line InputError starting with the value's (or, for a missing key, the
// table's) file:line:col. The one reader of keys for every TOML file of the project, so that an
// unknown key, a missing key or a value of the wrong type reads the same everywhere.
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <toml.hpp>

#include "core/seed_range.hpp"

namespace twofacets {

struct TomlTable {
  const toml::value& value;
  std::string file;
  std::string what;          // names the table in messages: "[[figure]]", "the plan", "claim C7"
  std::string prefix = {};   // put before the other messages, where many tables look alike ("claim C7: ")

  std::string where() const;  // the table's file:line:col
  [[noreturn]] void fail(const toml::value& at, const std::string& why) const;  // "at: prefix why"
  // "unknown key 'k' in WHAT (known: a, b, c)", at the first unknown key in sorted order.
  void allowOnly(const std::set<std::string>& keys) const;
  bool has(const std::string& key) const;
  const toml::value& get(const std::string& key) const;  // "WHAT lacks the key 'k'", at the table
  std::string text(const std::string& key) const;
  std::string optionalText(const std::string& key) const;  // "" when absent
  // A text that must be one of `options`: "key 'k' must be one of a, b (got 'c')".
  std::string choice(const std::string& key, const std::vector<std::string>& options) const;
  std::int64_t integer(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t min, std::int64_t max) const;
  double number(const std::string& key) const;                        // finite; whole numbers accepted
  double number(const std::string& key, double min, double max) const;  // in [min, max]
  // "key 'k' WHY" at the key, if the table has it (a key that applies to another kind only).
  void forbid(const std::string& key, const std::string& why) const;
  // A seed range "A-B" (parseSeedRange), its errors at the value's file:line:col.
  SeedRange seedRange(const std::string& key) const;
  // An array of non-empty strings (may be empty if allowEmpty), each with its value for messages.
  std::vector<std::pair<std::string, const toml::value*>> texts(const std::string& key, bool allowEmpty) const;
  // An array of tables ([[name]]); missing gives none.
  std::vector<const toml::value*> tables(const std::string& key) const;
};

// "a, b, c".
std::string joinedNames(const std::vector<std::string>& names);

}  // namespace twofacets
