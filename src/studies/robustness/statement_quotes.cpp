#include "studies/robustness/statement_quotes.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <optional>
#include <set>
#include <stdexcept>

#include "core/error.hpp"
#include "io/number.hpp"

namespace twofacets::study {
namespace {

// What the placeholders stand for, as text; an empty field is not available for that claim.
struct Fill {
  std::string value, steps, factor, bound;
};

std::string valueText(const claims::Claim& c, DerivedField f) {
  switch (f) {
    case DerivedField::optimalSteps: return std::to_string(c.optimalSteps);
    case DerivedField::threshold: return formatDouble(c.threshold);
    case DerivedField::minEffect: return formatDouble(c.minEffect);
  }
  return "";
}

// Whole hundredths, when x is exactly the double nearest one (every derived value is: Y2
// divides a whole number by 100).
std::optional<double> hundredths(double x) {
  const double h = std::nearbyint(x * 100.0);
  if (!(std::fabs(h) < 0x1.0p52) || h / 100.0 != x) return std::nullopt;
  return h;
}

// The bound the verdict tests a threshold claim against. In hundredths when both constants
// are, so that the text is the decimal the statement means: 2 - 1.7 as a double sum would
// read 0.30000000000000004.
std::string boundText(const claims::Claim& c) {
  if (c.kind != claims::Kind::threshold) return "";
  const double sign = stats::directionSign(c.direction);
  const auto t = hundredths(c.threshold), e = hundredths(c.minEffect);
  if (t && e) return formatDouble((*t + sign * *e) / 100.0);
  return formatDouble(c.threshold + sign * c.minEffect);
}

// The shortest path a claims.toml value was computed from: value = steps * percent / 100.
std::string referenceSteps(const claims::Claim& c, const Derivation& d) {
  if (d.field == DerivedField::optimalSteps) return std::to_string(c.optimalSteps);
  const auto h = hundredths(d.field == DerivedField::threshold ? c.threshold : c.minEffect);
  if (!h) return "";
  const auto scaled = static_cast<std::int64_t>(*h);
  if (scaled <= 0 || scaled % d.percent != 0) return "";
  return std::to_string(scaled / d.percent);
}

Fill fillOf(const claims::Claim& c, const Derivation& d, const std::string& steps) {
  const std::string bound = d.field == DerivedField::optimalSteps ? "" : boundText(c);
  return {valueText(c, d.field), steps, formatDouble(static_cast<double>(d.percent) / 100.0), bound};
}

// The template with its placeholders filled; throws std::invalid_argument naming a placeholder
// that is unknown or has no value here.
std::string render(const std::string& tmpl, const Fill& f) {
  std::string out;
  std::size_t i = 0;
  while (i < tmpl.size()) {
    if (tmpl[i] == '}') throw std::invalid_argument("a '}' without its '{'");
    if (tmpl[i] != '{') {
      out += tmpl[i++];
      continue;
    }
    const std::size_t close = tmpl.find('}', i);
    if (close == std::string::npos) throw std::invalid_argument("a '{' without its '}'");
    const std::string name = tmpl.substr(i + 1, close - i - 1);
    const std::string* v = name == "value"    ? &f.value
                           : name == "steps"  ? &f.steps
                           : name == "factor" ? &f.factor
                           : name == "bound"  ? &f.bound
                                              : nullptr;
    if (!v) throw std::invalid_argument("unknown placeholder {" + name + "} (known: {value}, {steps}, {factor}, {bound})");
    if (v->empty())
      throw std::invalid_argument(name == "bound" ? "{bound} needs the threshold or min_effect of a threshold claim"
                                                  : "{steps}: the value is not percent % of a whole number of steps");
    out += *v;
    i = close + 1;
  }
  return out;
}

const claims::Claim& claimOf(const claims::ClaimsFile& file, const std::string& id) {
  for (const auto& c : file.claims)
    if (c.id == id) return c;
  throw std::logic_error("statement quotes: no claim " + id);  // loadRobustnessPlan checked it
}

}  // namespace

std::vector<std::string> numbersIn(const std::string& text) {
  std::vector<std::string> out;
  auto digit = [&](std::size_t k) { return k < text.size() && std::isdigit(static_cast<unsigned char>(text[k])); };
  std::size_t i = 0;
  while (i < text.size()) {
    const bool glued = i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '.');
    if (!digit(i) || glued) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (digit(j)) ++j;
    if (j < text.size() && text[j] == '.' && digit(j + 1)) {
      ++j;
      while (digit(j)) ++j;
    }
    out.push_back(text.substr(i, j - i));
    i = j;
  }
  return out;
}

void locateQuotes(std::vector<Derivation>& derivations, const claims::ClaimsFile& claims) {
  for (auto& d : derivations) {
    if (d.quoted.empty()) continue;
    const claims::Claim& c = claimOf(claims, d.claim);
    auto fail = [&](const std::string& why) {
      throw InputError(d.quotedWhere + ": quoted text of " + d.claim + "." + derivedFieldName(d.field) + ": " + why);
    };
    try {
      d.quotedReference = render(d.quoted, fillOf(c, d, referenceSteps(c, d)));
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
    if (d.quotedReference == d.quoted) fail("it has no placeholder");
    d.quotedAt = c.statement.find(d.quotedReference);
    if (d.quotedAt == std::string::npos)
      fail("'" + d.quotedReference + "' is not in the claim's statement \"" + c.statement + "\"");
    if (c.statement.find(d.quotedReference, d.quotedAt + 1) != std::string::npos)
      fail("'" + d.quotedReference + "' stands more than once in the claim's statement");
  }
  // Per claim: the quoted texts apart, and no derived constant quoted outside them.
  std::set<std::string> seen;
  for (const auto& first : derivations) {
    if (!seen.insert(first.claim).second) continue;
    const claims::Claim& c = claimOf(claims, first.claim);
    std::string outside = c.statement;
    std::vector<const Derivation*> mine;
    for (const auto& d : derivations)
      if (d.claim == first.claim) mine.push_back(&d);
    for (const auto* d : mine) {
      if (d->quoted.empty()) continue;
      const auto span = outside.begin() + static_cast<std::ptrdiff_t>(d->quotedAt);
      const auto end = span + static_cast<std::ptrdiff_t>(d->quotedReference.size());
      if (std::any_of(span, end, [](char ch) { return ch == '\0'; }))
        throw InputError(d->quotedWhere + ": quoted text of " + d->claim + " overlaps another of the same claim");
      std::fill(span, end, '\0');
    }
    for (auto& ch : outside) ch = ch == '\0' ? ' ' : ch;
    // The bound moves only with a derived threshold or min_effect (C3's is its deadline, 130).
    const bool boundDerived =
        std::any_of(mine.begin(), mine.end(), [](const Derivation* d) { return d->field != DerivedField::optimalSteps; });
    const std::string bound = boundDerived ? boundText(c) : "";
    for (const auto& number : numbersIn(outside))
      for (const auto* d : mine) {
        const std::string value = valueText(c, d->field), steps = referenceSteps(c, *d);
        if (number != value && number != steps && (bound.empty() || number != bound)) continue;
        throw InputError(d->where + ": the statement of " + d->claim + " names " + number +
                         (number == value ? " (its " + std::string(derivedFieldName(d->field)) + ")"
                          : number == steps ? " (" + d->maze + "'s shortest path)"
                                            : " (its bound)") +
                         " outside a quoted text, so a triple's statement would keep our mazes' number; give a "
                         "[[derive]] of " + d->claim + " the key quoted = \"...\" with {value}, {steps}, {factor} or {bound}");
      }
  }
}

std::string quotedStatement(const claims::Claim& derived, const std::vector<Derivation>& derivations,
                            const std::map<std::string, int>& lengths) {
  std::vector<const Derivation*> mine;
  for (const auto& d : derivations)
    if (d.claim == derived.id && !d.quoted.empty()) mine.push_back(&d);
  // From the end of the statement, so that the earlier positions stay valid.
  std::sort(mine.begin(), mine.end(), [](const Derivation* a, const Derivation* b) { return a->quotedAt > b->quotedAt; });
  std::string out = derived.statement;
  for (const auto* d : mine) {
    if (out.compare(d->quotedAt, d->quotedReference.size(), d->quotedReference) != 0)
      throw std::logic_error("statement quotes: " + d->claim + "'s statement is not the one the plan was checked against");
    const auto len = lengths.find(d->maze);
    const std::string steps = len == lengths.end() ? "" : std::to_string(len->second);
    out.replace(d->quotedAt, d->quotedReference.size(), render(d->quoted, fillOf(derived, *d, steps)));
  }
  return out;
}

}  // namespace twofacets::study
