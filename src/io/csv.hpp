#pragma once
// RFC 4180 CSV, the one reader and writer of the suite's tables (the results files are read by
// column name through io/csv_table.hpp): records of a text, and fields written so that a comma,
// a quote or a line break in a text field stays inside it.
#include <string>
#include <string_view>
#include <vector>

namespace twofacets {

// Records of `text` (CRLF or LF line ends; quoted fields may hold ',', '"' doubled, newlines).
// A malformed quote is an InputError naming origin and line.
std::vector<std::vector<std::string>> parseCsv(const std::string& text, const std::string& origin);

// "a,b,c": the fields of a header record joined back (headers hold no quoted fields).
std::string joinCsvHeader(const std::vector<std::string>& fields);

// RFC 4180 quoting: the field in double quotes, inner quotes doubled.
std::string csvQuote(const std::string& field);

// The field as written to a table: quoted (csvQuote) if it holds ',', '"', CR or LF.
std::string csvField(const std::string& field);

// One record: the fields through csvField, joined by ',', ending in '\n'.
std::string csvLine(const std::vector<std::string>& fields);

// A table as written: its header's columns by name, then rows of exactly that many fields
// (a row of another width is a bug of the writer: std::logic_error).
class CsvWriter {
 public:
  explicit CsvWriter(std::string_view header);  // "a,b,c", as the table's readers expect it
  CsvWriter& row(const std::vector<std::string>& fields);
  const std::string& text() const { return text_; }
  std::size_t columns() const { return columns_; }

 private:
  std::size_t columns_;
  std::string text_;
};

}  // namespace twofacets
