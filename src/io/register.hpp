#pragma once
// The ambiguity register (spec/ambiguities.md) as data: its entries A1.. and the switches
// ("Switch: `key`" lines) each names. The sensitivity study checks its readings against it.
#include <string>
#include <vector>

namespace twofacets::study {

struct RegisterEntry {
  std::string id;                     // "A6"
  std::vector<std::string> switches;  // "detector.test", "--seeds", ...
};

// Reads SPECDIR/ambiguities.md. Throws InputError if it cannot be read or names no entry.
std::vector<RegisterEntry> readRegister(const std::string& specDir);

}  // namespace twofacets::study
