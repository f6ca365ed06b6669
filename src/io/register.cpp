#include "io/register.hpp"

#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "io/files.hpp"

namespace twofacets {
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

std::vector<RegisterEntry> readRegister(const std::string& specDir) {
  const std::string path = specDir + "/ambiguities.md";
  const auto text = readFileIfPresent(path, kSpecFileLimit);
  if (!text) throw InputError(path + ": cannot open the ambiguity register");
  std::istringstream in(*text);
  const std::regex head(R"(^## (A[0-9]+): .+)");
  const std::regex sw(R"(^Switch: `([^`]+)`)");
  std::vector<RegisterEntry> out;
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_match(line, m, head)) out.push_back({m[1].str(), {}});
    else if (std::regex_search(line, m, sw) && !out.empty()) out.back().switches.push_back(m[1].str());
  }
  if (out.empty()) throw InputError(path + ": no entry '## A<n>: ...' found");
  return out;
}

std::vector<RegisterSummaryRow> registerSummary(const std::string& markdown, const std::string& origin) {
  std::istringstream in(markdown);
  std::string line;
  int number = 0, summaryLine = 0;
  std::vector<RegisterSummaryRow> rows;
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
    rows.push_back({c[0], c[1], c[2], c[3]});
  }
  if (summaryLine == 0) throw InputError(origin + ": no '## Summary' section");
  if (rows.empty()) throw InputError(origin + ":" + std::to_string(summaryLine) + ": the Summary table has no rows");
  return rows;
}

}  // namespace twofacets
