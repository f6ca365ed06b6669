#pragma once
// The ambiguity register (spec/ambiguities.md) as data: its entries A1.. with the switches
// ("Switch: `key`" lines) each names, and its summary table. The one reader of the file: the
// sensitivity study checks its readings against the entries, the report prints the summary.
#include <string>
#include <vector>

namespace twofacets {

struct RegisterEntry {
  std::string id;                     // "A6"
  std::vector<std::string> switches;  // "detector.test", "--seeds", ...
};

// Reads SPECDIR/ambiguities.md. Throws InputError if it cannot be read or names no entry.
std::vector<RegisterEntry> readRegister(const std::string& specDir);

// One row of the "## Summary" table: id, title, switch, default (Markdown, as written).
struct RegisterSummaryRow {
  std::string id, title, switches, defaults;
};
// The rows of the summary table of `markdown` (the register's text; `origin` names it in
// messages): InputError "origin:line: ..." for a row of other than four cells, no "## Summary"
// section, or a table without rows.
std::vector<RegisterSummaryRow> registerSummary(const std::string& markdown, const std::string& origin);

}  // namespace twofacets
