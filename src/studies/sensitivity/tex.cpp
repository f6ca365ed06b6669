#include "studies/sensitivity/tex.hpp"

#include "claims/verdict.hpp"
#include "core/error.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {

namespace {
// A settings list ("a=1;b=2") may break after each ';' in a narrow table column.
std::string breakable(const std::string& text) {
  std::string out;
  for (char c : text) {
    out += c;
    if (c == ';') out += "\\allowbreak{}";
  }
  return out;
}
}  // namespace

int verdictCode(const std::string& verdict, const std::string& where) {
  const std::string three = claims::threeWayClass(verdict);  // the five-way verdicts in the three codes
  if (three == "reproduced") return 1;
  if (three == "inconclusive") return 0;
  if (three == "not_reproduced") return -1;
  throw InputError(where + ": verdict '" + verdict +
                   "': expected reproduced, below_margin, contradicted, inconclusive, not_estimable or not_reproduced");
}

SensitivityTex sensitivityTex(const CsvTable& readings, const CsvTable& table) {
  SensitivityTex out;
  std::string columns;
  for (std::size_t r = 0; r < readings.rows.size(); ++r) {
    const std::string id = readings.text(r, "reading");
    table.column(id);  // the matrix must hold every reading
    const std::string counts = readings.text(r, "reproduced") + " & " + readings.text(r, "not_reproduced") + " & " +
                               readings.text(r, "inconclusive");
    out.table += std::string("\\texttt{") + escape(id) + "} & " + escape(readings.text(r, "ambiguity")) + " & " +
                 escape(readings.text(r, "label")) + " & {\\footnotesize\\texttt{" + breakable(escape(readings.text(r, "settings"))) +
                 "}} & " + counts + " \\\\\n";
    out.defs += define("sens", id + "-reproduced", readings.text(r, "reproduced"));
    out.defs += define("sens", id + "-label", escape(readings.text(r, "label")));
    out.defs += define("sens", id + "-settings", std::string("\\texttt{") + escape(readings.text(r, "settings")) + "}");
    columns += std::string(",") + escape(id);
  }
  out.defs += define("sens", "readings", std::to_string(readings.rows.size()));
  out.defs += define("sens", "claims", std::to_string(table.rows.size()));
  // gnuplot draws matrix row 0 at the bottom; the claims are written last to first so that C1
  // comes out on top, as in the claims table.
  out.heatmap = std::string("claim") + columns + "\n";
  for (std::size_t k = table.rows.size(); k-- > 0;) {
    std::string line = table.text(k, "claim");
    for (std::size_t r = 0; r < readings.rows.size(); ++r)
      line.append(",").append(std::to_string(verdictCode(table.text(k, readings.text(r, "reading")), table.where(k))));
    out.heatmap += line + "\n";
  }
  return out;
}

ConfirmTex confirmTex(const CsvTable& confirm, const CsvTable& verdicts) {
  if (confirm.rows.empty()) throw InputError(confirm.path + ": no rows");
  ConfirmTex out;
  for (std::size_t r = 0; r < confirm.rows.size(); ++r) {
    const std::string id = confirm.text(r, "reading");
    std::string moved;
    for (std::size_t k = 0; k < verdicts.rows.size(); ++k) {
      if (verdicts.text(k, "reading") != id) continue;
      const int before = verdictCode(verdicts.text(k, "exploratory"), verdicts.where(k));
      const int after = verdictCode(verdicts.text(k, "confirmatory"), verdicts.where(k));
      if (before == after) continue;
      moved += (moved.empty() ? "" : ", ") + escape(verdicts.text(k, "claim")) + "~" +
               (after > before ? "$\\uparrow$" : "$\\downarrow$");
    }
    out.table += std::string("\\texttt{") + escape(id) + "} & " + confirm.text(r, "exploratory_reproduced") + " & " +
                 confirm.text(r, "reproduced") + " & " + confirm.text(r, "not_reproduced") + " & " +
                 confirm.text(r, "inconclusive") + " & " + (moved.empty() ? "none" : moved) + " \\\\\n";
    out.defs += define("sens", "confirm-" + id + "-reproduced", confirm.text(r, "reproduced"));
  }
  out.defs += define("sens", "confirm-seeds", confirm.text(0, "seeds"));
  out.defs += define("sens", "confirmed", std::to_string(confirm.rows.size()));
  return out;
}

}  // namespace twofacets::tex
