#pragma once
// A results CSV (claims.csv, aa.csv, calibration.csv, the studies' tables) read by column name,
// so that no reader depends on the order of columns, and every missing column or malformed
// number is a one-line InputError naming the file and line. The one reader of the suite's
// tables (epochs.csv and steps.csv, millions of rows, have fast readers of their own in claims/).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace twofacets {

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // each as long as the header

  std::size_t column(const std::string& name) const;  // throws InputError if absent
  const std::string& text(std::size_t row, const std::string& name) const;
  double number(std::size_t row, const std::string& name) const;  // "nan", "inf" accepted
  std::int64_t whole(std::size_t row, const std::string& name) const;  // a whole number
  // The header must be exactly `header` (the writer's): "path:1: not WHAT (expected the header H)".
  void expectHeader(std::string_view header, std::string_view what) const;
  std::string where(std::size_t row) const;  // "path:line" of a data row (header is line 1)
};

// Reads the file and checks its seal (core/seal.hpp); a missing file, a broken seal, an empty
// table or a row of another width is an InputError.
CsvTable readCsvTable(const std::string& path);
// The same, and the seal's inputs must be `inputs`; `what` says whose ("this point's inputs").
CsvTable readCsvTable(const std::string& path, std::string_view inputs, const std::string& what);
// A table from text already checked (a body with its seal removed); `path` for messages.
CsvTable csvTableOf(const std::string& body, const std::string& path);

}  // namespace twofacets
