#pragma once
// Y2 (spec/algorithms.md) for the claims' statements. A statement quotes some of the constants
// Y2 derives from our mazes ("finds the new 15-step path", "below 15.6 (1.2 x 13)"); on a
// generated triple those words must name the numbers tested on that triple. Each [[derive]] of
// reproduce/robustness.toml names its words as a template (key `quoted`) with placeholders:
//   {value}   the derived constant (optimal_steps, threshold or min_effect)
//   {steps}   the shortest path of the derivation's maze
//   {factor}  percent / 100
//   {bound}   a threshold claim's tested bound: threshold - min_effect for direction less,
//             threshold + min_effect for greater (the verdict needs the effect beyond min_effect)
// Filled with claims.toml's values the template must stand in the statement word for word, so
// on our own mazes every statement comes back unchanged.
#include <map>
#include <string>
#include <vector>

#include "claims/claim.hpp"
#include "studies/robustness/plan.hpp"

namespace twofacets::study {

// At load: sets each derivation's quotedAt and quotedReference from the claims as claims.toml
// has them, and checks, with an InputError naming the [[derive]] (file:line:col), that
//  - a template's placeholders are known and usable ({bound} needs a derived threshold or
//    min_effect of a threshold claim, {steps} a value that is percent % of a whole number of
//    steps),
//  - the filled template stands exactly once in the statement, and two of one claim do not
//    overlap,
//  - no number of the statement outside the quoted texts equals one of the claim's derived
//    constants as claims.toml has them (value, steps or bound): that number would keep our
//    mazes' value on every triple.
void locateQuotes(std::vector<Derivation>& derivations, const claims::ClaimsFile& claims);

// The statement of `derived`, a claim of claims.toml after the derivations were applied for
// shortest paths `lengths`, with each of its located quoted texts filled with derived's values.
std::string quotedStatement(const claims::Claim& derived, const std::vector<Derivation>& derivations,
                            const std::map<std::string, int>& lengths);

// The numbers of a text as written: maximal runs "130" or "15.6" that do not follow a letter,
// digit or '.' (so "S1" and "M2" are names, not numbers).
std::vector<std::string> numbersIn(const std::string& text);

}  // namespace twofacets::study
