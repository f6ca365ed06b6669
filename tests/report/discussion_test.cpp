// The Discussion's facets (tex/discussion.hpp): the facets file is checked, every claim is in
// exactly one facet, and the per-facet counts are those of the verdict tables.
#include "tex/discussion.hpp"

#include <gtest/gtest.h>

#include <string>

#include "claims/claims_file.hpp"
#include "io/files.hpp"
#include "test_util.hpp"

namespace twofacets::tex {
namespace {

const std::string kFacets =
    "[[facet]]\nid = \"a\"\ntitle = \"First\"\nthesis = \"x\"\nclaims = [\"C1\", \"C2\"]\n"
    "[[facet]]\nid = \"b\"\ntitle = \"Second\"\nthesis = \"y\"\nclaims = [\"C3\"]\n";
const std::string kClaims = "claim,verdict\nC1,reproduced\nC2,not_reproduced\nC3,inconclusive\n";
const std::string kConfirm =
    "claim,reading,exploratory,confirmatory\n"
    "C1,default,reproduced,not_reproduced\nC2,default,not_reproduced,not_reproduced\nC3,default,inconclusive,reproduced\n"
    "C1,best,reproduced,reproduced\nC2,best,reproduced,reproduced\nC3,best,reproduced,reproduced\n";
const std::string kShares = "claim,share\nC1,0.5\nC2,0.25\nC3,1\n";

std::string facetsError(const std::string& text) {
  test::TempDir dir;
  const std::string path = dir.write("facets.toml", text);
  const std::string msg = test::inputErrorOf([&] { readFacets(path); });
  EXPECT_TRUE(test::startsWith(msg, path + ":")) << msg;
  return msg;
}

TEST(Discussion, CountsPerFacetAreTheVerdictTablesCounts) {
  test::TempDir dir;
  const auto facets = readFacets(dir.write("facets.toml", kFacets));
  const auto t = discussionTex(facets, "facets.toml", csvTableOf(kClaims, "claims.csv"),
                               csvTableOf(kConfirm, "confirm.csv"), csvTableOf(kShares, "shares.csv"));
  for (const char* def : {"{a-claims}{2}", "{a-default}{1}", "{a-notrep}{1}", "{a-fresh}{0}", "{a-best}{2}",
                          "{a-triples}{0.38}", "{b-claims}{1}", "{b-default}{0}", "{b-fresh}{1}", "{b-best}{1}",
                          "{total-claims}{3}", "{total-default}{1}", "{total-fresh}{1}", "{total-best}{3}"})
    EXPECT_NE(t.defs.find(def), std::string::npos) << def << " not in\n" << t.defs;
  EXPECT_NE(t.table.find("C2 & \\tfverdict{not_reproduced}{N} & \\tfverdict{not_reproduced}{N} & "
                         "\\tfverdict{reproduced}{R} & 0.25"),
            std::string::npos)
      << t.table;
}

TEST(Discussion, WithoutTheStudiesTheirColumnsAreDashesAndTheirCountsAbsent) {
  test::TempDir dir;
  const auto t = discussionTex(readFacets(dir.write("facets.toml", kFacets)), "facets.toml",
                               csvTableOf(kClaims, "claims.csv"), std::nullopt, std::nullopt);
  EXPECT_NE(t.table.find("C3 & \\tfverdict{inconclusive}{I} & -- & -- & --"), std::string::npos) << t.table;
  EXPECT_EQ(t.defs.find("fresh"), std::string::npos);
  EXPECT_EQ(t.defs.find("triples"), std::string::npos);
}

TEST(Discussion, EveryClaimIsInExactlyOneFacet) {
  test::TempDir dir;
  const auto facets = readFacets(dir.write("facets.toml", kFacets));
  EXPECT_NE(test::inputErrorOf([&] {
              discussionTex(facets, "facets.toml", csvTableOf(kClaims + "C4,reproduced\n", "claims.csv"), std::nullopt,
                            std::nullopt);
            }).find("claim C4 of claims.csv is in no facet"),
            std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] {
              discussionTex(facets, "facets.toml", csvTableOf("claim,verdict\nC1,reproduced\nC2,reproduced\n", "c.csv"),
                            std::nullopt, std::nullopt);
            }).find("claim C3 is not in c.csv"),
            std::string::npos);
  EXPECT_NE(facetsError(kFacets + "[[facet]]\nid = \"c\"\ntitle = \"t\"\nthesis = \"z\"\nclaims = [\"C1\"]\n")
                .find("claim C1 is in two facets"),
            std::string::npos);
}

TEST(Discussion, BadFacetsFilesAreRefusedAtTheirPlace) {
  EXPECT_NE(facetsError("[[facet]]\nid = \"a-b\"\ntitle = \"t\"\nthesis = \"z\"\nclaims = [\"C1\"]\n").find("letters"),
            std::string::npos);
  EXPECT_NE(facetsError("[[facet]]\nid = \"a\"\ntitle = \"t\"\nthesis = \"z\"\nclaims = []\n").find("claims"),
            std::string::npos);
  EXPECT_NE(facetsError("[[facet]]\nid = \"a\"\ntitle = \"t\"\nthesis = \"z\"\nclaims = [\"C1\"]\ncolour = 1\n")
                .find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(facetsError("title = 1\n").find("unknown key"), std::string::npos);
  EXPECT_NE(facetsError("").find("at least one [[facet]]"), std::string::npos);
}

TEST(Discussion, TheReportsFacetsFileCoversTheSpecsClaims) {
  const auto facets = readFacets(test::specDir() + "/../report/facets.toml");
  std::size_t n = 0;
  for (const auto& f : facets) n += f.claims.size();
  // The facets are those of the paper's thesis: its family of claims (the textbook's are not).
  const auto claims = claims::paperFamily(claims::readClaimsFile(test::specPath("claims.toml")));
  const std::size_t registered = claims.claims.size();
  EXPECT_GE(registered, 28u);
  EXPECT_EQ(n, registered) << "every paper claim of spec/claims.toml in one facet of report/facets.toml";
}

}  // namespace
}  // namespace twofacets::tex
