#pragma once
// A results CSV (claims.csv, aa.csv, calibration.csv, the studies' tables) read by column name,
// so that the report does not depend on the order of columns, and every missing column or
// malformed number is a one-line InputError naming the file and line.
#include <cstddef>
#include <string>
#include <vector>

namespace twofacets::tex {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header

  std::size_t column(const std::string& name) const;  // throws InputError if absent
  const std::string& text(std::size_t row, const std::string& name) const;
  double number(std::size_t row, const std::string& name) const;  // "nan", "inf" accepted
  std::string where(std::size_t row) const;  // "path:line" of a data row (header is line 1)
};

// Reads the file and checks its seal (core/seal.hpp); a missing file, a broken seal, an empty
// table or a row of another width is an InputError.
CsvTable readCsvTable(const std::string& path);
// A table from text already checked (a body with its seal removed); `path` for messages.
CsvTable csvTableOf(const std::string& body, const std::string& path);

}  // namespace twofacets::tex
