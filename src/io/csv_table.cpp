#include "io/csv_table.hpp"

#include <cerrno>
#include <charconv>
#include <cstdlib>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "io/csv.hpp"

namespace twofacets {

CsvTable readCsvTable(const std::string& path) {
  const std::string file = readFileText(path);
  return csvTableOf(std::string(unsealCsv(file, path).body), path);
}

CsvTable readCsvTable(const std::string& path, std::string_view inputs, const std::string& what) {
  const std::string file = readFileText(path);
  return csvTableOf(std::string(unsealCsv(file, path, inputs, what).body), path);
}

CsvTable csvTableOf(const std::string& body, const std::string& path) {
  auto records = parseCsv(body, path);
  if (records.empty()) throw InputError(path + ":1: empty file, expected a header");
  CsvTable t;
  t.path = path;
  t.header = std::move(records.front());
  for (std::size_t i = 1; i < records.size(); ++i) {
    if (records[i].size() == 1 && records[i][0].empty()) continue;  // a trailing blank line
    if (records[i].size() != t.header.size())
      throw InputError(path + ":" + std::to_string(i + 1) + ": " + std::to_string(records[i].size()) +
                       " fields, the header has " + std::to_string(t.header.size()));
    t.rows.push_back(std::move(records[i]));
  }
  return t;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw InputError(path + ":1: no column '" + name + "'");
}

const std::string& CsvTable::text(std::size_t row, const std::string& name) const {
  return rows.at(row).at(column(name));
}

double CsvTable::number(std::size_t row, const std::string& name) const {
  const std::string& s = text(row, name);
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw InputError(where(row) + ": column '" + name + "': '" + s + "' is not a number");
  return v;
}

std::int64_t CsvTable::whole(std::size_t row, const std::string& name) const {
  const std::string& s = text(row, name);
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw InputError(where(row) + ": column '" + name + "': '" + s + "' is not a whole number");
  return v;
}

void CsvTable::expectHeader(std::string_view expected, std::string_view what) const {
  if (joinCsvHeader(header) != expected)
    throw InputError(path + ":1: not " + std::string(what) + " (expected the header " + std::string(expected) + ")");
}

std::string CsvTable::where(std::size_t row) const { return path + ":" + std::to_string(row + 2); }

}  // namespace twofacets
