#include "study/toml_fields.hpp"

#include <charconv>
#include <cmath>

#include "config/toml_file.hpp"
#include "core/error.hpp"

namespace twofacets::study {

void TomlTable::fail(const toml::value& at, const std::string& why) const {
  throw InputError(tomlWhere(at, file) + ": " + why);
}

void TomlTable::allowOnly(const std::set<std::string>& keys) const {
  for (const auto& [k, v] : value.as_table())
    if (keys.count(k) == 0) {
      std::string known;
      for (const auto& n : keys) known += (known.empty() ? "" : ", ") + n;
      fail(v, "unknown key '" + k + "' in " + what + " (known: " + known + ")");
    }
}

bool TomlTable::has(const std::string& key) const { return value.as_table().count(key) != 0; }

const toml::value& TomlTable::get(const std::string& key) const {
  const auto& t = value.as_table();
  const auto it = t.find(key);
  if (it == t.end()) fail(value, what + " lacks the key '" + key + "'");
  return it->second;
}

std::string TomlTable::text(const std::string& key) const {
  const auto& v = get(key);
  if (!v.is_string()) fail(v, "key '" + key + "' must be a string");
  return v.as_string().str;
}

SeedRange TomlTable::seedRange(const std::string& key) const {
  const std::string range = text(key);
  return parseSeedRange(range, tomlWhere(get(key), file) + ": " + key);
}

std::int64_t TomlTable::integer(const std::string& key, std::int64_t min, std::int64_t max) const {
  const auto& v = get(key);
  if (!v.is_integer() || v.as_integer() < min || v.as_integer() > max)
    fail(v, "key '" + key + "' must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  return v.as_integer();
}

double TomlTable::number(const std::string& key, double min, double max) const {
  const auto& v = get(key);
  double x = 0;
  if (v.is_floating()) x = v.as_floating();
  else if (v.is_integer()) x = static_cast<double>(v.as_integer());
  else fail(v, "key '" + key + "' must be a number");
  if (!std::isfinite(x) || x < min || x > max)
    fail(v, "key '" + key + "' must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return x;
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

bool isFileNameSafe(const std::string& id) {
  if (id.empty() || id.front() == '.') return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-'))
      return false;
  return true;
}

namespace {

std::string shortest(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace

std::vector<GridValue> numberAxis(const TomlTable& t, const std::string& key, double low, double high, bool lowClosed,
                                  bool highClosed, const std::string& range) {
  const auto& v = t.get(key);
  if (!v.is_array() || v.as_array().empty()) t.fail(v, "key '" + key + "' must be a non-empty array of numbers");
  std::vector<GridValue> out;
  for (const auto& e : v.as_array()) {
    double x = 0;
    if (e.is_floating()) x = e.as_floating();
    else if (e.is_integer()) x = static_cast<double>(e.as_integer());
    else t.fail(e, "every value of '" + key + "' must be a number");
    if (!std::isfinite(x) || (lowClosed ? x < low : !(x > low)) || (highClosed ? x > high : x >= high))
      t.fail(e, key + " " + shortest(x) + " is out of range: it must lie in " + range);
    if (!out.empty() && !(x > out.back().value))
      t.fail(e, "the values of '" + key + "' must be strictly increasing (" + shortest(x) + " after " + out.back().text + ")");
    out.push_back({x, shortest(x)});
  }
  return out;
}

EpochRange epochWindow(const TomlTable& t, const std::string& key) {
  const auto& v = t.get(key);
  try {
    const SeedRange r = parseSeedRange(t.text(key), key);
    if (r.first < 1 || r.last > 1'000'000) t.fail(v, key + " must be epochs A-B with 1 <= A <= B <= 1000000");
    return {static_cast<int>(r.first), static_cast<int>(r.last)};
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(tomlWhere(v, t.file), 0) == 0) throw;
    t.fail(v, e.what());
  }
}

}  // namespace twofacets::study
