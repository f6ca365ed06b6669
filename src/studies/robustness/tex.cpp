#include "studies/robustness/tex.hpp"

#include "core/error.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {

std::string robustnessTex(const CsvTable& shares) {
  std::string out;
  if (shares.rows.empty()) throw InputError(shares.path + ": no rows");
  for (std::size_t r = 0; r < shares.rows.size(); ++r) {
    const std::string claim = shares.text(r, "claim");
    out += define("rob", claim, number(shares.number(r, "share"), 2) + " [" + number(shares.number(r, "ci_low"), 2) +
                                    ", " + number(shares.number(r, "ci_high"), 2) + "]");
  }
  out += define("rob", "triples", shares.text(0, "triples"));
  return out;
}

}  // namespace twofacets::tex
