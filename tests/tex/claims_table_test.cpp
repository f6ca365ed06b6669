// The report's claims tables' helpers (src/tex/claims_table.cpp; issue 22 item 7, unit tests for
// the tex writers): the verdicts' words, the five verdicts' counts every study's text uses, and
// the rows of one family.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "tex/claims_table.hpp"

namespace twofacets::tex {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ClaimsTableTex, TheVerdictsWords) {
  EXPECT_EQ(verdictWords("reproduced"), "reproduced");
  EXPECT_EQ(verdictWords("below_margin"), "below margin");
  EXPECT_EQ(verdictWords("contradicted"), "contradicted");
  EXPECT_EQ(verdictWords("inconclusive"), "inconclusive");
  EXPECT_EQ(verdictWords("not_estimable"), "not estimable");
  EXPECT_EQ(verdictWords("not_reproduced"), "not reproduced");  // the previous rule's
  EXPECT_THROW((void)verdictWords("maybe"), InputError);
}

TEST(ClaimsTableTex, FiveCountsAndTheirSum) {
  const std::string d =
      verdictCountDefs("g", {"reproduced", "below_margin", "contradicted", "contradicted", "not_estimable", "reproduced"});
  EXPECT_TRUE(has(d, "\\tfdef{g}{reproduced}{2}")) << d;
  EXPECT_TRUE(has(d, "\\tfdef{g}{below_margin}{1}")) << d;
  EXPECT_TRUE(has(d, "\\tfdef{g}{contradicted}{2}")) << d;
  EXPECT_TRUE(has(d, "\\tfdef{g}{inconclusive}{0}")) << d;
  EXPECT_TRUE(has(d, "\\tfdef{g}{not_estimable}{1}")) << d;
  EXPECT_TRUE(has(d, "\\tfdef{g}{not_reproduced}{3}")) << d;  // below the margin plus contradicted
  EXPECT_TRUE(has(d, "\\tfdef{g}{claims}{6}")) << d;
  // The previous rule's three-way word is not one of the five.
  EXPECT_THROW((void)verdictCountDefs("g", {"not_reproduced"}), InputError);
}

TEST(ClaimsTableTex, OneFamilysRows) {
  const CsvTable t = csvTableOf("claim,family,verdict\nC1,paper,reproduced\nT1,textbook,inconclusive\nC2,paper,contradicted\n",
                                "claims.csv");
  const CsvTable paper = familyRows(t, "paper");
  ASSERT_EQ(paper.rows.size(), 2u);
  EXPECT_EQ(paper.text(1, "claim"), "C2");
  EXPECT_EQ(familyRows(t, "textbook").rows.size(), 1u);
  EXPECT_TRUE(familyRows(t, "scale").rows.empty());
  // A table without the column holds the paper's family only.
  const CsvTable old = csvTableOf("claim,verdict\nC1,reproduced\n", "old.csv");
  EXPECT_EQ(familyRows(old, "paper").rows.size(), 1u);
  EXPECT_TRUE(familyRows(old, "textbook").rows.empty());
}

}  // namespace
}  // namespace twofacets::tex
