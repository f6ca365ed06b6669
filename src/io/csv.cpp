#include "io/csv.hpp"

#include <stdexcept>

#include "core/error.hpp"

namespace twofacets {

std::vector<std::vector<std::string>> parseCsv(const std::string& text, const std::string& origin) {
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> record;
  std::string field;
  bool quoted = false, wasQuoted = false;
  int line = 1;
  auto endField = [&] {
    record.push_back(std::move(field));
    field.clear();
    wasQuoted = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"') {
      if (!field.empty() || wasQuoted) throw InputError(origin + ":" + std::to_string(line) + ": stray '\"' inside a field");
      quoted = wasQuoted = true;
    } else if (c == ',') {
      endField();
    } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
      continue;
    } else if (c == '\n') {
      endField();
      records.push_back(std::move(record));
      record.clear();
      ++line;
    } else {
      if (wasQuoted) throw InputError(origin + ":" + std::to_string(line) + ": text after a closing '\"'");
      field += c;
    }
  }
  if (quoted) throw InputError(origin + ":" + std::to_string(line) + ": unterminated quoted field");
  if (!field.empty() || wasQuoted || !record.empty()) {
    endField();
    records.push_back(std::move(record));
  }
  return records;
}

std::string joinCsvHeader(const std::vector<std::string>& fields) {
  std::string out;
  for (const auto& f : fields) out += (out.empty() ? "" : ",") + f;
  return out;
}

std::string csvQuote(const std::string& field) {
  std::string out = "\"";
  for (char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csvField(const std::string& field) {
  return field.find_first_of(",\"\r\n") == std::string::npos ? field : csvQuote(field);
}

std::string csvLine(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csvField(fields[i]);
  }
  out += '\n';
  return out;
}

CsvWriter::CsvWriter(std::string_view header) : columns_(1), text_(header) {
  for (const char c : header) columns_ += c == ',';
  text_ += '\n';
}

CsvWriter& CsvWriter::row(const std::vector<std::string>& fields) {
  if (fields.size() != columns_)
    throw std::logic_error("CsvWriter: a row of " + std::to_string(fields.size()) + " fields under a header of " +
                           std::to_string(columns_) + " columns");
  text_ += csvLine(fields);
  return *this;
}

}  // namespace twofacets
