#include "tex/register_table.hpp"

#include "io/latex.hpp"
#include "io/register.hpp"

namespace twofacets::tex {

RegisterTex registerTex(const std::string& markdown, const std::string& origin) {
  RegisterTex out;
  const auto rows = registerSummary(markdown, origin);
  for (const auto& r : rows)
    out.table += escape(r.id) + " & " + escapeMarkdown(r.title) + " & " + escapeMarkdown(r.switches) + " & " +
                 escapeMarkdown(r.defaults) + " \\\\\n";
  out.defs = define("register", "count", std::to_string(rows.size()));
  return out;
}

}  // namespace twofacets::tex
