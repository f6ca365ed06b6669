#pragma once
// Reading the project's TOML files (spec, plans, claims) with one-line errors.
#include <string>

#include <toml.hpp>

namespace twofacets {

// "file:line:col" of a parsed value.
std::string tomlWhere(const toml::value& v, const std::string& file);

// Parses a TOML file. A file that cannot be opened throws InputError(openError); a syntax
// error throws InputError("file:line:col: what"), one line (toml11's own spans several).
toml::value parseTomlFile(const std::string& path, const std::string& openError);

}  // namespace twofacets
