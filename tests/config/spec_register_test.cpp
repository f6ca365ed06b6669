// The ambiguity register (spec/ambiguities.md) and the code must agree: every entry names a
// switch, and every switch it names exists (a key of a base file, or a command-line flag).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <toml.hpp>

#include "config/settings.hpp"
#include "io/toml_file.hpp"

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Entry {
  std::string id;
  std::vector<std::string> switches;
};

std::vector<Entry> registerEntries() {
  std::istringstream in(readFile(std::string(TWOFACETS_SPEC_DIR) + "/ambiguities.md"));
  std::vector<Entry> out;
  const std::regex head(R"(^## (A[0-9]+): .+)");
  const std::regex sw(R"(^Switch: `([^`]+)`)");
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_match(line, m, head)) out.push_back({m[1].str(), {}});
    else if (std::regex_search(line, m, sw) && !out.empty()) out.back().switches.push_back(m[1].str());
  }
  return out;
}

TEST(SpecRegister, EntriesAreNumberedFromA1WithoutGaps) {
  const auto entries = registerEntries();
  ASSERT_GE(entries.size(), 16u);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    std::string expected = "A";  // not "A" + ...: GCC 12 warns falsely (-Wrestrict) on that
    expected += std::to_string(i + 1);
    EXPECT_EQ(entries[i].id, expected);
  }
}

// A dotted key of the coordination game's file (A22-A24): its tables hold arrays, which
// Settings does not read.
bool isGameKey(const std::string& key) {
  const toml::value game = twofacets::parseTomlFile(std::string(TWOFACETS_SPEC_DIR) + "/games/coordination.toml", "no game file");
  const toml::value* v = &game;
  std::size_t from = 0;
  for (std::size_t dot = 0; dot != std::string::npos; from = dot + 1) {
    dot = key.find('.', from);
    const std::string part = key.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!v->is_table() || v->as_table().count(part) == 0) return false;
    v = &v->as_table().at(part);
  }
  return true;
}

TEST(SpecRegister, EveryEntryNamesASwitchThatExists) {
  const std::string spec = TWOFACETS_SPEC_DIR;
  const auto agent = twofacets::Settings::fromFile(spec + "/agents/base.toml");
  const auto scenario = twofacets::Settings::fromFile(spec + "/scenarios/base.toml");
  const std::set<std::string> flags{"--seeds", "--scenario FILE", "--agent FILE", "maze generate --size"};
  // A25-A27 (issue 15 item 3): keys of the scale study's plan ("table.key") and of the maze
  // generator's parameters ("generator.key"), which the runs' base files do not hold.
  const auto scalePlan = toml::parse(std::string(TWOFACETS_REPRODUCE_DIR) + "/scale.toml");
  const auto generator = toml::parse(spec + "/mazes/generator.toml");
  auto studyKey = [&](const std::string& s) {
    const auto dot = s.find('.');
    if (dot == std::string::npos) return false;
    const std::string table = s.substr(0, dot), key = s.substr(dot + 1);
    if (table == "generator") return generator.as_table().count(key) != 0;
    return scalePlan.as_table().count(table) != 0 && scalePlan.at(table).is_table() &&
           scalePlan.at(table).as_table().count(key) != 0;
  };
  for (const auto& e : registerEntries()) {
    EXPECT_FALSE(e.switches.empty()) << e.id << " names no switch";
    for (const auto& s : e.switches)
      EXPECT_TRUE(agent.has(s) || scenario.has(s) || flags.count(s) != 0 || studyKey(s) || isGameKey(s))
          << e.id << " names switch '" << s << "', which is neither a spec key, a study plan's key, a game's key nor a flag";
  }
}

}  // namespace
