#pragma once
// RFC 4180 CSV for the studies' tables: reading back the claims tables they wrote, and writing
// rows whose text fields may hold commas, quotes or line breaks.
#include <string>
#include <vector>

namespace twofacets::study {

// Records of `text` (CRLF or LF line ends; quoted fields may hold ',', '"' doubled, newlines).
// A malformed quote is an InputError naming origin and line.
std::vector<std::vector<std::string>> parseCsv(const std::string& text, const std::string& origin);

// "a,b,c": the fields of a header record joined back (headers hold no quoted fields).
std::string joinCsvHeader(const std::vector<std::string>& fields);

// The field as written to a table: quoted (claims::csvQuote) if it holds ',', '"', CR or LF.
std::string csvField(const std::string& field);

}  // namespace twofacets::study
