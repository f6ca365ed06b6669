#include "config/toml_file.hpp"

#include <fstream>

#include "core/error.hpp"

namespace twofacets {
namespace {

// The first line of a toml11 message, without its "[error]" tag.
std::string firstLine(const std::string& s) {
  auto line = s.substr(0, s.find('\n'));
  const auto p = line.find("] ");
  if (line.rfind("[error", 0) == 0 && p != std::string::npos) line = line.substr(p + 2);
  return line;
}

}  // namespace

std::string tomlWhere(const toml::value& v, const std::string& file) {
  const auto loc = v.location();
  return file + ":" + std::to_string(loc.line()) + ":" + std::to_string(loc.column());
}

toml::value parseTomlFile(const std::string& path, const std::string& openError) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(openError);
  try {
    return toml::parse(in, path);
  } catch (const toml::exception& e) {
    const auto loc = e.location();
    throw InputError(path + ":" + std::to_string(loc.line()) + ":" + std::to_string(loc.column()) +
                     ": " + firstLine(e.what()));
  } catch (const std::exception& e) {
    throw InputError(path + ": " + firstLine(e.what()));
  }
}

}  // namespace twofacets
