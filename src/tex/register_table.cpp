#include "tex/register_table.hpp"

#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "tex/latex.hpp"

namespace twofacets::tex {

namespace {

// "| a | b |" -> {"a", "b"}. A '|' inside a code span (`a|b`) does not split.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool code = false;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '`') code = !code;
    if (c == '|' && !code) {
      const auto first = cell.find_first_not_of(' ');
      const auto last = cell.find_last_not_of(' ');
      out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
      cell.clear();
    } else {
      cell += c;
    }
  }
  return out;
}

}  // namespace

RegisterTex registerTex(const std::string& markdown, const std::string& origin) {
  std::istringstream in(markdown);
  std::string line;
  int number = 0, summaryLine = 0, rows = 0;
  RegisterTex out;
  while (std::getline(in, line)) {
    ++number;
    if (line == "## Summary") {
      summaryLine = number;
      continue;
    }
    if (summaryLine == 0) continue;
    if (line.rfind("## ", 0) == 0) break;  // the next section ends the table
    if (line.rfind("|", 0) != 0) continue;
    const auto c = cells(line);
    if (c.size() != 4)
      throw InputError(origin + ":" + std::to_string(number) + ": summary row has " + std::to_string(c.size()) +
                       " cells, expected 4 (id, title, switch, default)");
    if (c[0] == "id" || c[0].find_first_not_of("-") == std::string::npos) continue;  // header, rule
    out.table += escape(c[0]) + " & " + escapeMarkdown(c[1]) + " & " + escapeMarkdown(c[2]) + " & " +
                 escapeMarkdown(c[3]) + " \\\\\n";
    ++rows;
  }
  if (summaryLine == 0) throw InputError(origin + ": no '## Summary' section");
  if (rows == 0) throw InputError(origin + ":" + std::to_string(summaryLine) + ": the Summary table has no rows");
  out.defs = define("register", "count", std::to_string(rows));
  return out;
}

}  // namespace twofacets::tex
