#include "config/settings.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/toml_file.hpp"
#include "core/error.hpp"
#include "io/number.hpp"

namespace twofacets {
namespace {

std::string where(const toml::value& v, const std::string& file) { return tomlWhere(v, file); }

void flatten(const toml::value& table, const std::string& prefix, const std::string& file,
             const std::string& dir, std::map<std::string, Setting>& out) {
  for (const auto& [k, v] : table.as_table()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (v.is_table()) {
      flatten(v, key, file, dir, out);
    } else if (v.is_array()) {
      throw InputError(where(v, file) + ": key '" + key + "': arrays are not supported here");
    } else {
      out[key] = Setting{v, where(v, file), dir};
    }
  }
}

}  // namespace

std::string formatValue(const toml::value& v) {
  if (v.is_string()) return v.as_string().str;
  if (v.is_boolean()) return v.as_boolean() ? "true" : "false";
  if (v.is_integer()) return std::to_string(v.as_integer());
  if (v.is_floating()) return formatDouble(v.as_floating());
  std::ostringstream o;
  o << v;
  return o.str();
}

Settings Settings::fromFile(const std::string& path) {
  return fromTable(parseTomlFile(path, path + ": cannot open file"), path);
}

Settings Settings::fromTable(const toml::value& table, const std::string& path) {
  Settings s;
  const auto dir = std::filesystem::path(path).parent_path().string();
  flatten(table, "", path, dir, s.entries_);
  return s;
}

void Settings::overlay(const Settings& upper) {
  for (const auto& [key, setting] : upper.entries_) {
    auto it = entries_.find(key);
    if (it == entries_.end()) throw InputError(setting.origin + ": unknown key '" + key + "'");
    const bool numeric = it->second.value.is_floating() && setting.value.is_integer();
    if (setting.value.type() != it->second.value.type() && !numeric)
      throw InputError(setting.origin + ": key '" + key + "' must be a " +
                       toml::stringize(it->second.value.type()));
    it->second = setting;
    // A whole number written for a decimal key stays a decimal key (for --set and manifests).
    if (numeric) it->second.value = static_cast<double>(setting.value.as_integer());
  }
}

Settings Settings::takePrefix(const std::string& prefix) {
  Settings out;
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->first.starts_with(prefix)) {
      out.entries_.emplace(it->first.substr(prefix.size()), it->second);
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

Settings Settings::only(const std::vector<std::string>& keys) const {
  Settings out;
  for (const auto& k : keys) out.entries_.emplace(k, get(k));
  return out;
}

bool Settings::trySet(const std::string& key, const std::string& value) {
  auto it = entries_.find(key);
  if (it == entries_.end()) return false;
  const std::string origin = "--set " + key + "=" + value;
  auto bad = [&](const char* what) { throw InputError(origin + ": " + what); };
  const auto& old = it->second.value;
  toml::value parsed;
  const char* first = value.data();
  const char* last = value.data() + value.size();
  // from_chars reports text out of the type's range instead of clamping it; such a value is
  // refused, not replaced by the nearest one.
  if (old.is_floating()) {
    double d = 0;
    auto [p, ec] = std::from_chars(first, last, d);
    if (ec == std::errc::result_out_of_range && p == last) {
      const bool tiny = value.find_first_of("eE") != std::string::npos &&
                        value.find('-', value.find_first_of("eE")) != std::string::npos;
      bad(tiny ? "too small for a double (it would be read as 0)"
               : "too large for a double (at most 1.7976931348623157e308)");
    }
    if (ec != std::errc() || p != last || value.empty()) bad("expected a number");
    if (!std::isfinite(d)) bad("the value must be finite");
    parsed = d;
  } else if (old.is_integer()) {
    long long n = 0;
    auto [p, ec] = std::from_chars(first, last, n);
    if (ec == std::errc::result_out_of_range && p == last)
      bad("does not fit a whole number (from -9223372036854775808 to 9223372036854775807)");
    if (ec != std::errc() || p != last || value.empty()) bad("expected a whole number");
    parsed = n;
  } else if (old.is_boolean()) {
    if (value != "true" && value != "false") bad("expected true or false");
    parsed = value == "true";
  } else {
    parsed = value;
  }
  it->second = Setting{parsed, origin, ""};
  return true;
}

const Setting& Settings::get(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) throw std::logic_error("spec base file lacks key '" + key + "'");
  return it->second;
}

const std::string& Settings::origin(const std::string& key) const { return get(key).origin; }

void Settings::reject(const std::string& key, const std::string& why) const {
  const auto& s = get(key);
  throw InputError(s.origin + ": " + key + " = " + formatValue(s.value) + ": " + why);
}

double Settings::number(const std::string& key) const {
  const auto& s = get(key);
  double d;
  if (s.value.is_floating()) d = s.value.as_floating();
  else if (s.value.is_integer()) d = static_cast<double>(s.value.as_integer());
  else throw InputError(s.origin + ": key '" + key + "' must be a number");
  if (!std::isfinite(d)) reject(key, "the value must be finite");
  return d;
}

long long Settings::integer(const std::string& key) const {
  const auto& s = get(key);
  if (!s.value.is_integer()) throw InputError(s.origin + ": key '" + key + "' must be a whole number");
  return s.value.as_integer();
}

bool Settings::boolean(const std::string& key) const {
  const auto& s = get(key);
  if (!s.value.is_boolean()) throw InputError(s.origin + ": key '" + key + "' must be true or false");
  return s.value.as_boolean();
}

std::string Settings::text(const std::string& key) const {
  const auto& s = get(key);
  if (!s.value.is_string()) throw InputError(s.origin + ": key '" + key + "' must be a string");
  return s.value.as_string().str;
}

std::string Settings::path(const std::string& key) const {
  const auto& s = get(key);
  const std::string p = text(key);
  if (p.empty() || s.baseDir.empty() || std::filesystem::path(p).is_absolute()) return p;
  return (std::filesystem::path(s.baseDir) / p).lexically_normal().string();
}

std::vector<std::pair<std::string, std::string>> Settings::resolved() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [k, s] : entries_) out.emplace_back(k, formatValue(s.value));
  return out;
}

}  // namespace twofacets
