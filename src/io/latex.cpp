#include "io/latex.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

namespace twofacets::tex {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 16);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    switch (c) {
      case '\\': out += "\\textbackslash{}"; break;
      case '{': out += "\\{"; break;
      case '}': out += "\\}"; break;
      case '$': out += "\\$"; break;
      case '&': out += "\\&"; break;
      case '#': out += "\\#"; break;
      case '%': out += "\\%"; break;
      case '_': out += "\\_"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '<': out += "\\textless{}"; break;
      case '>': out += "\\textgreater{}"; break;
      case '|': out += "\\textbar{}"; break;
      case '"': out += "\\textquotedbl{}"; break;
      case '\n': case '\r': case '\t': out += ' '; break;
      case '-': out += i + 1 < text.size() && text[i + 1] == '-' ? "-{}" : "-"; break;  // no en dash
      default: out += c;
    }
  }
  return out;
}

namespace {

// Math that may pass through: letters, digits, operators and these commands only. Anything
// else (\input, \def, \catcode, \write, ...) sends the whole span through escape().
bool safeMath(std::string_view math) {
  static const std::array<std::string_view, 22> allowed = {
      "text", "alpha", "gamma", "Phi", "sqrt", "frac", "sum", "inf", "mathrm", "cdot", "times",
      "le", "ge", "leq", "geq", "infty", "in", "max", "min", "ldots", "approx", "quad"};
  if (math.empty()) return false;
  for (std::size_t i = 0; i < math.size(); ++i) {
    const char c = math[i];
    if (c == '\\') {
      std::size_t j = i + 1;
      while (j < math.size() && std::isalpha(static_cast<unsigned char>(math[j]))) ++j;
      const std::string_view name = math.substr(i + 1, j - i - 1);
      bool ok = false;
      for (auto a : allowed) ok = ok || a == name;
      if (!ok) return false;
      i = j - 1;
    } else if (c == '%' || c == '#' || c == '&' || c == '~' || c == '\n') {
      return false;
    }
  }
  int depth = 0;  // braces must balance, or the rest of the document would be swallowed
  for (char c : math) {
    depth += c == '{' ? 1 : c == '}' ? -1 : 0;
    if (depth < 0) return false;
  }
  return depth == 0;
}

}  // namespace

namespace {

// Text cut at pairs of `delim`: the parts outside go through escape(), each span inside (the
// delimiters excluded) through `inside`; an unpaired delimiter is escaped as text.
template <class Inside>
std::string escapeAround(std::string_view text, char delim, Inside inside) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find(delim, i);
    const std::size_t close = open == std::string_view::npos ? open : text.find(delim, open + 1);
    if (close == std::string_view::npos) {
      out += escape(text.substr(i));
      break;
    }
    out += escape(text.substr(i, open - i));
    out += inside(text.substr(open + 1, close - open - 1), text.substr(open, close - open + 1));
    i = close + 1;
  }
  return out;
}

}  // namespace

std::string escapeQuote(std::string_view text) {
  return escapeAround(text, '$', [](std::string_view math, std::string_view whole) {
    return safeMath(math) ? std::string(whole) : escape(whole);
  });
}

std::string escapeMarkdown(std::string_view text) {
  return escapeAround(text, '`', [](std::string_view code, std::string_view) {
    std::string s = "\\texttt{";
    s += escape(code);
    s += '}';
    return s;
  });
}

std::string number(double value, int digits) {
  if (std::isnan(value)) return "--";
  if (std::isinf(value)) return value > 0 ? "$\\infty$" : "$-\\infty$";
  if (value == std::round(value) && std::fabs(value) < 1e9) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return std::string(buf) == "-0" ? "0" : buf;
  }
  const double magnitude = std::fabs(value);
  if (magnitude != 0.0 && (magnitude < 1e-3 || magnitude >= 1e6)) {
    const int e = static_cast<int>(std::floor(std::log10(magnitude)));
    char buf[64];
    std::snprintf(buf, sizeof buf, "$%.*f \\times 10^{%d}$", digits - 1, value / std::pow(10.0, e), e);
    return buf;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, value);
  std::string s = buf;
  if (s.find('e') != std::string::npos) {  // %g chose an exponent for a large integral part
    std::snprintf(buf, sizeof buf, "%.0f", value);
    s = buf;
  }
  return s;
}

std::string pValue(double p) {
  if (std::isnan(p)) return "--";
  if (p > 0.0 && p < 1e-4) {
    const int e = static_cast<int>(std::floor(std::log10(p)));
    std::string s = "$<10^{";
    s += std::to_string(e + 1);
    s += "}$";
    return s;
  }
  if (p == 0.0) return "$0$";
  return number(p, 3);
}

std::string define(std::string_view group, std::string_view key, std::string_view value) {
  std::string s = "\\tfdef{";
  s.append(group).append("}{").append(key).append("}{").append(value).append("}\n");
  return s;
}

std::string header(std::string_view what, std::string_view inputs) {
  std::string s = "% ";
  s.append(what).append("\n% Generated by `twofacets tex` from ").append(inputs);
  s.append("; do not edit (make -f Makefile.paper regenerates it).\n");
  return s;
}

}  // namespace twofacets::tex
