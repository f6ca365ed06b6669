#pragma once
// Text for the generated report (report/report.tex): LaTeX escaping, number formats and
// macro definitions. Every number the report prints goes through these, so the PDF shows what
// the results files hold, rounded in one place.
#include <string>
#include <string_view>

namespace twofacets::tex {

// Plain text made safe for LaTeX: the ten special characters become commands, and quotes,
// dashes and line breaks are kept readable. The result typesets `text` literally.
std::string escape(std::string_view text);

// Text quoted from the paper (claims.toml's `quote`): plain text escaped, but inline math
// `$...$` kept as math when it uses only ordinary symbols and a short list of harmless
// commands (\text, \alpha, \sqrt, ...); any other math is escaped like text.
std::string escapeQuote(std::string_view text);

// Markdown code spans (`key`) as \texttt{...}, the rest escaped (ambiguities.md's table).
std::string escapeMarkdown(std::string_view text);

// A number as the report prints it: `digits` significant digits, no exponent between 1e-3 and
// 1e6, "$x \times 10^{e}$" outside; "--" for NaN. Integral values print without a fraction.
std::string number(double value, int digits = 3);
// A p-value: "$<10^{-e}$" below 1e-4 (e the power of ten just above it), else 3 digits.
std::string pValue(double p);

// \tfdef{group}{key}{value}: one entry of the report's lookup table (report.tex defines
// \tfdef and \tf{group}{key}); keys may hold digits, which plain macro names cannot.
std::string define(std::string_view group, std::string_view key, std::string_view value);

// The header every generated file starts with: what wrote it and from which inputs.
std::string header(std::string_view what, std::string_view inputs);

}  // namespace twofacets::tex
