#include "core/seed_range.hpp"

#include <charconv>
#include <string_view>

#include "core/error.hpp"

namespace twofacets {

SeedRange parseSeedRange(const std::string& text, const std::string& flag) {
  auto bad = [&](const std::string& why) -> SeedRange {
    throw InputError(flag + " " + text + ": " + why);
  };
  auto number = [&](std::string_view part, std::uint64_t& out) {
    if (part.empty() || part.front() == '+' || part.front() == '-') return false;
    auto [p, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && p == part.data() + part.size();
  };
  const std::string_view t(text);
  const auto dash = t.find('-');
  SeedRange r;
  if (dash == std::string_view::npos) {
    if (!number(t, r.first)) return bad("expected A-B with whole numbers A <= B");
    r.last = r.first;
  } else if (!number(t.substr(0, dash), r.first) || !number(t.substr(dash + 1), r.last)) {
    return bad("expected A-B with whole numbers A <= B");
  }
  if (r.first > r.last) return bad("the first seed is greater than the last");
  if (r.last - r.first >= kMaxSeeds) return bad("more than " + std::to_string(kMaxSeeds) + " seeds");
  return r;
}

}  // namespace twofacets
