#include "study/csv.hpp"

#include "claims/report.hpp"
#include "core/error.hpp"

namespace twofacets::study {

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

std::string csvField(const std::string& field) {
  return field.find_first_of(",\"\r\n") == std::string::npos ? field : claims::csvQuote(field);
}

}  // namespace twofacets::study
