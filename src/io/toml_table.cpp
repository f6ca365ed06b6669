#include "io/toml_table.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/number.hpp"
#include "io/toml_file.hpp"

namespace twofacets {

std::string joinedNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string TomlTable::where() const { return tomlWhere(value, file); }

void TomlTable::fail(const toml::value& at, const std::string& why) const {
  throw InputError(tomlWhere(at, file) + ": " + prefix + why);
}

void TomlTable::allowOnly(const std::set<std::string>& keys) const {
  std::vector<std::string> present;
  for (const auto& [k, v] : value.as_table()) present.push_back(k);
  std::sort(present.begin(), present.end());  // the same key is reported whatever the table's order
  for (const auto& k : present)
    if (keys.count(k) == 0)
      throw InputError(tomlWhere(value.as_table().at(k), file) + ": unknown key '" + k + "' in " + what + " (known: " +
                       joinedNames({keys.begin(), keys.end()}) + ")");
}

bool TomlTable::has(const std::string& key) const { return value.as_table().count(key) != 0; }

const toml::value& TomlTable::get(const std::string& key) const {
  const auto& t = value.as_table();
  const auto it = t.find(key);
  if (it == t.end()) throw InputError(where() + ": " + what + " lacks the key '" + key + "'");
  return it->second;
}

std::string TomlTable::text(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_string()) fail(v, "key '" + key + "' must be a string");
  return v.as_string().str;
}

std::string TomlTable::optionalText(const std::string& key) const { return has(key) ? text(key) : std::string(); }

std::string TomlTable::choice(const std::string& key, const std::vector<std::string>& options) const {
  const std::string s = text(key);
  if (std::find(options.begin(), options.end(), s) == options.end())
    fail(get(key), "key '" + key + "' must be one of " + joinedNames(options) + " (got '" + s + "')");
  return s;
}

std::int64_t TomlTable::integer(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_integer()) fail(v, "key '" + key + "' must be a whole number");
  return v.as_integer();
}

std::int64_t TomlTable::integer(const std::string& key, std::int64_t min, std::int64_t max) const {
  const auto& v = get(key);
  if (!v.is_integer() || v.as_integer() < min || v.as_integer() > max)
    fail(v, "key '" + key + "' must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  return v.as_integer();
}

double TomlTable::number(const std::string& key) const {
  const auto& v = get(key);
  double x = 0;
  if (v.is_floating()) x = v.as_floating();
  else if (v.is_integer()) x = static_cast<double>(v.as_integer());
  else fail(v, "key '" + key + "' must be a number");
  if (!std::isfinite(x)) fail(v, "key '" + key + "' must be finite");
  return x;
}

double TomlTable::number(const std::string& key, double min, double max) const {
  const double x = number(key);
  if (x < min || x > max) fail(get(key), "key '" + key + "' must lie in [" + formatDouble(min) + ", " + formatDouble(max) + "]");
  return x;
}

void TomlTable::forbid(const std::string& key, const std::string& why) const {
  if (has(key)) fail(get(key), "key '" + key + "' " + why);
}

SeedRange TomlTable::seedRange(const std::string& key) const {
  const std::string range = text(key);
  return parseSeedRange(range, tomlWhere(get(key), file) + ": " + key);
}

std::vector<std::pair<std::string, const toml::value*>> TomlTable::texts(const std::string& key, bool allowEmpty) const {
  const auto& v = get(key);
  if (!v.is_array() || (!allowEmpty && v.as_array().empty()))
    fail(v, "key '" + key + "' must be " + (allowEmpty ? "an" : "a non-empty") + " array of strings");
  std::vector<std::pair<std::string, const toml::value*>> out;
  for (const auto& item : v.as_array()) {
    if (!item.is_string() || item.as_string().str.empty()) fail(item, "key '" + key + "' must hold non-empty strings");
    out.emplace_back(item.as_string().str, &item);
  }
  return out;
}

std::vector<const toml::value*> TomlTable::tables(const std::string& key) const {
  std::vector<const toml::value*> out;
  if (!has(key)) return out;
  const auto& v = get(key);
  if (!v.is_array()) fail(v, "'" + key + "' must be an array of tables [[" + key + "]]");
  for (const auto& item : v.as_array()) {
    if (!item.is_table()) fail(item, "each '" + key + "' must be a table [[" + key + "]]");
    out.push_back(&item);
  }
  return out;
}

}  // namespace twofacets
