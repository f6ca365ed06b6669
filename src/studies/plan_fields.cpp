#include "studies/plan_fields.hpp"

#include <charconv>
#include <cmath>

#include "io/toml_file.hpp"
#include "core/error.hpp"

namespace twofacets::study {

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
