#include "study/register.hpp"

#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "core/files.hpp"

namespace twofacets::study {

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

}  // namespace twofacets::study
