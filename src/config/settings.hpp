#pragma once
// Layered key = value settings read from the spec's TOML files: a base file that holds every
// key with the paper's value, an overlay (preset or scenario) that may change only keys the
// base has, then --set flags. Every value remembers where it came from, so an error names
// "file:line:col" or "--set key=value".
#include <map>
#include <set>
#include <string>
#include <vector>

#include <toml.hpp>

namespace twofacets {

struct Setting {
  toml::value value;
  std::string origin;   // "file:line:col" or "--set key=value"
  std::string baseDir;  // folder of the defining file, for relative paths ("" for --set)
};

class Settings {
 public:
  // Reads and flattens a TOML file ([a] b = 1 becomes "a.b"). Throws InputError.
  static Settings fromFile(const std::string& path);
  // The same for a table already parsed from `path` (the coordination game's [agent] table,
  // whose file also holds arrays, which settings do not take).
  static Settings fromTable(const toml::value& table, const std::string& path);

  // Applies the overlay's values; a key the base lacks is an error at its origin.
  void overlay(const Settings& upper);
  // Applies "key=value" if the key is known here; returns false (and changes nothing) if not.
  // A value that does not parse as the key's type is an error naming the flag.
  bool trySet(const std::string& key, const std::string& value);
  // Removes the keys that start with `prefix` and returns them with the prefix cut off
  // ("agent.learning.gamma" under "agent." becomes "learning.gamma"), origins kept.
  Settings takePrefix(const std::string& prefix);

  // A copy holding only `keys` (each must be here), origins kept.
  Settings only(const std::vector<std::string>& keys) const;

  bool has(const std::string& key) const { return entries_.count(key) != 0; }
  double number(const std::string& key) const;  // finite; ints accepted
  long long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string text(const std::string& key) const;
  // A path value resolved against the folder of the file that set it.
  std::string path(const std::string& key) const;
  const std::string& origin(const std::string& key) const;
  // "origin: key = value: why", the one-line message for a value out of range.
  [[noreturn]] void reject(const std::string& key, const std::string& why) const;

  // Every key with its value as text (for manifests), sorted.
  std::vector<std::pair<std::string, std::string>> resolved() const;
  const std::map<std::string, Setting>& entries() const { return entries_; }

 private:
  const Setting& get(const std::string& key) const;
  std::map<std::string, Setting> entries_;
};

std::string formatValue(const toml::value& v);

}  // namespace twofacets
