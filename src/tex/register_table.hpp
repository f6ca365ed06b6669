#pragma once
// The ambiguity register's summary (the "## Summary" table of spec/ambiguities.md: id, title,
// switch, default) as LaTeX table rows, so the report lists the defaults the spec holds.
#include <string>

namespace twofacets::tex {

struct RegisterTex {
  std::string defs;   // \tfdef{register}{count}{16}
  std::string table;  // one row per entry
};

// `markdown` is the text of ambiguities.md, `origin` its path for messages. A missing Summary
// table, a row of another width or an empty table is an InputError naming origin:line.
RegisterTex registerTex(const std::string& markdown, const std::string& origin);

}  // namespace twofacets::tex
