// src/claims/claims_file.hpp: reading spec/claims.toml; every bad input names file:line:col.
#include "claims/claims_file.hpp"

#include <gtest/gtest.h>

#include "claims_test_util.hpp"

namespace twofacets::claims {
namespace {

using test::inputErrorOf;
using test::writeTemp;

const std::string kFamily = "[family]\nalpha = 0.05\nbootstrap = 1000\nconfidence = 0.95\n";

// A valid compare claim; `extra` lines are appended to its table.
std::string compareClaim(const std::string& extra = "") {
  return "\n[[claim]]\n"
         "id = \"C1\"\n"
         "statement = \"a beats b\"\n"
         "scenario = \"S1\"\n"
         "metric = \"steps\"\n"
         "summary = \"mean\"\n"
         "windows = [[81, 200]]\n"
         "kind = \"compare\"\n"
         "agents = [\"a\", \"b\"]\n"
         "direction = \"less\"\n"
         "test = \"welch\"\n"
         "estimand = \"mean\"\n"
         "unit = \"seed\"\n"
         "pairing = \"independent\"\n" +
         extra;
}

TEST(ClaimsFile, ReadsEveryKindOfClaim) {
  const auto f = readClaimsFile(test::dataPath("claims/claims_example.toml"));
  EXPECT_EQ(f.family.alpha, 0.05);
  EXPECT_EQ(f.family.bootstrap, 1000u);
  ASSERT_EQ(f.claims.size(), 5u);
  EXPECT_EQ(f.sha256.size(), 64u);
  const Claim& w = f.claims[2];
  EXPECT_EQ(w.id, "within-t");
  EXPECT_EQ(w.kind, Kind::within);
  EXPECT_EQ(w.summary, Summary::change);
  ASSERT_EQ(w.windows.size(), 2u);
  EXPECT_EQ(w.windows[1].first, 5);
  EXPECT_EQ(w.minEffect, 10.0);
  EXPECT_EQ(w.direction, Direction::less);
  const Claim& a = f.claims[4];
  EXPECT_EQ(a.summary, Summary::adaptationEpoch);
  EXPECT_EQ(a.optimalSteps, 15);
  EXPECT_EQ(a.runLength, 2);
  EXPECT_EQ(a.test, claims::Test::rmst);
  EXPECT_EQ(a.estimand, Estimand::rmst);
  EXPECT_EQ(a.horizon, 7.0);
  EXPECT_EQ(a.pairing, Pairing::none);
  EXPECT_EQ(f.claims[3].metric, Metric::capped);
  EXPECT_EQ(f.claims[3].estimand, Estimand::share);
  EXPECT_EQ(f.claims[0].pairing, Pairing::independent);
  EXPECT_EQ(w.pairing, Pairing::within);
  EXPECT_FALSE(f.claims[0].previousTest.has_value());
}

TEST(ClaimsFile, PaperEffectIsOptionalAndSigned) {
  const auto path = writeTemp("paper.toml", kFamily + compareClaim("min_effect = 1.0\npaper_effect = -4.0\n"));
  const auto f = readClaimsFile(path);
  ASSERT_TRUE(f.claims[0].paperEffect.has_value());
  EXPECT_EQ(*f.claims[0].paperEffect, -4.0);
  EXPECT_FALSE(readClaimsFile(writeTemp("plain.toml", kFamily + compareClaim())).claims[0].paperEffect.has_value());
}

TEST(ClaimsFile, UnknownKeyNamesItsLine) {
  const auto path = writeTemp("unknown.toml", kFamily + compareClaim("colour = \"red\"\n"));
  const auto msg = inputErrorOf([&] { readClaimsFile(path); });
  EXPECT_EQ(msg.rfind(path + ":20:10: unknown key 'colour' in claim C1 (known: ", 0), 0u) << msg;
}

TEST(ClaimsFile, UnknownFamilyKeyAndTopLevelKey) {
  const auto a = writeTemp("family.toml", "[family]\nalpha = 0.05\nbootstrap = 1000\nconfidence = 0.95\nseed = 3\n" +
                                              compareClaim());
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(a); }).find(":5:8: unknown key 'seed' in [family] (known: alpha, bootstrap, confidence)"), std::string::npos);
  const auto b = writeTemp("top.toml", kFamily + "x = 1\n" + compareClaim());
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(b); }).find("unknown key 'x'"), std::string::npos);
}

TEST(ClaimsFile, BadValuesNameTheirLocation) {
  struct Case {
    std::string extra, replace, with, expected;
  };
  const std::vector<Case> cases{
      {"", "direction = \"less\"", "direction = \"up\"", ":15:13: claim C1: key 'direction' must be one of greater, less"},
      {"", "test = \"welch\"", "test = \"t\"", "estimand 'mean' with pairing 'independent' is tested by 'welch' (got 't')"},
      {"", "test = \"welch\"", "test = \"mann-whitney\"", "a rank test's effect is neither a mean nor a restricted mean"},
      {"", "estimand = \"mean\"", "estimand = \"median\"", "key 'estimand' must be one of mean, rmst, share"},
      {"", "unit = \"seed\"", "unit = \"maze\"", "unit 'maze' is the scale study's"},
      {"", "pairing = \"independent\"", "pairing = \"none\"", "kind 'compare' needs pairing 'independent' or 'paired'"},
      {"", "pairing = \"independent\"", "pairing = \"paired\"", "spec/algorithms.md R1"},
      {"", "metric = \"steps\"", "metric = \"capped\"", "metric 'capped' is a share of epochs, bounded in [0, 1]: estimand 'share'"},
      {"", "estimand = \"mean\"", "estimand = \"share\"", "estimand 'share' needs the per-seed share of capped epochs"},
      {"", "estimand = \"mean\"", "estimand = \"rmst\"", "estimand 'rmst' needs a time to an event"},
      {"horizon = 201.0\n", "", "", "key 'horizon' applies to estimand 'rmst' only"},
      {"previous_test = \"t\"\n", "", "", "key 'previous_test' must be one of welch, mann-whitney"},
      {"", "windows = [[81, 200]]", "windows = [[81, 200], [1, 2]]", "summary 'mean' needs 1 window, got 2"},
      {"", "windows = [[81, 200]]", "windows = [[200, 81]]", "1 <= first <= last"},
      {"", "agents = [\"a\", \"b\"]", "agents = [\"a\"]", "kind 'compare' needs 2 agents, got 1"},
      {"threshold = 3.0\n", "", "", "key 'threshold' applies to kind 'threshold' only"},
      {"min_effect = -1.0\n", "", "", "min_effect must be >= 0"},
      {"min_effect = 1.0\npaper_effect = -0.5\n", "", "", ":21:16: claim C1: paper_effect must lie beyond min_effect"},
      {"paper_effect = 2.0\n", "", "", "paper_effect must lie beyond min_effect in the claimed direction (< -0)"},
      {"paper_effect = \"big\"\n", "", "", "key 'paper_effect' must be a number"},
      {"run_length = 5\n", "", "", "applies to summary 'adaptation_epoch' only"},
      {"", "scenario = \"S1\"", "scenario = \"S/3\"", "scenario must be a scenario name"},
      {"", "summary = \"mean\"", "summary = \"total\"", "summary 'total' needs metric 'goals'"},
      {"family = \"book\"\n", "", "", "key 'family' must be one of paper, textbook"},
      {"", "metric = \"steps\"", "metric = 3", "key 'metric' must be a string"},
      {"", "statement = \"a beats b\"\n", "", ":6:1: claim C1 lacks the key 'statement'"},
  };
  int k = 0;
  for (const auto& c : cases) {
    std::string text = kFamily + compareClaim(c.extra);
    if (!c.replace.empty()) text.replace(text.find(c.replace), c.replace.size(), c.with);
    const auto path = writeTemp(test::numbered("bad", k++, ".toml"), text);
    const auto msg = inputErrorOf([&] { readClaimsFile(path); });
    EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

TEST(ClaimsFile, FamilyRangesAndDuplicates) {
  const auto a = writeTemp("alpha.toml", std::string("[family]\nalpha = 1.5\nbootstrap = 1000\nconfidence = 0.95\n") + compareClaim());
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(a); }).find(":2:9: [family]: alpha must be in (0, 1)"), std::string::npos);
  const auto b = writeTemp("dup.toml", kFamily + compareClaim() + compareClaim());
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(b); }).find("duplicate claim id 'C1'"), std::string::npos);
  const auto c = writeTemp("none.toml", kFamily);
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(c); }).find("no [[claim]] tables"), std::string::npos);
}

TEST(ClaimsFile, SyntaxErrorAndMissingFileAreOneLine) {
  const auto a = writeTemp("syntax.toml", kFamily + "[[claim]]\nid = \n");
  const auto msg = inputErrorOf([&] { readClaimsFile(a); });
  EXPECT_EQ(msg.rfind(a + ":", 0), 0u) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  const auto missing = inputErrorOf([&] { readClaimsFile("/nonexistent/claims.toml"); });
  EXPECT_EQ(missing, "/nonexistent/claims.toml: cannot open the claims file");
}

TEST(ClaimsFile, AdaptationEpochNeedsItsKeys) {
  std::string text = kFamily + compareClaim();
  text.replace(text.find("summary = \"mean\""), 16, "summary = \"adaptation_epoch\"");
  // A censored time: its mean (or median) is refused, its restricted mean needs the horizon.
  const auto mean = writeTemp("adapt-mean.toml", text);
  const auto why = inputErrorOf([&] { readClaimsFile(mean); });
  EXPECT_NE(why.find(":17:12: claim C1: an adaptation epoch is a time censored at the window's end + 1 (201 = never): a "
                     "mean of censored times is not defined without a horizon"),
            std::string::npos)
      << why;
  text.replace(text.find("estimand = \"mean\""), 17, "estimand = \"rmst\"");
  text.replace(text.find("test = \"welch\""), 14, "test = \"rmst\"");
  const auto noHorizon = writeTemp("adapt-nohorizon.toml", text);
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(noHorizon); }).find("lacks the key 'horizon'"), std::string::npos);
  const auto late = writeTemp("adapt-late.toml", text + "horizon = 202.0\n");
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(late); }).find("must lie in (81, 201]"), std::string::npos);
  text += "horizon = 201.0\n";
  const auto path = writeTemp("adapt.toml", text);
  EXPECT_NE(inputErrorOf([&] { readClaimsFile(path); }).find("lacks the key 'optimal_steps'"), std::string::npos);
  const auto ok = writeTemp("adapt-ok.toml", text + "optimal_steps = 15\ntolerance = 1.5\nrun_length = 5\n");
  EXPECT_EQ(readClaimsFile(ok).claims[0].runLength, 5);
  EXPECT_EQ(readClaimsFile(ok).claims[0].horizon, 201.0);
}

// spec/claims.toml states every claim's estimand, unit and pairing (the reader requires them);
// the 2026-12-22 change moved exactly the claims its change log names, keeping their registered
// test in previous_test.
TEST(ClaimsFile, TheSpecsClaimsStateTheirEstimands) {
  const auto f = readClaimsFile(twofacets::test::specDir() + "/claims.toml");
  std::size_t changed = 0;
  for (const auto& c : f.claims) {
    EXPECT_EQ(c.unit, Unit::seed) << c.id;
    if (c.summary == Summary::adaptationEpoch) {
      EXPECT_EQ(c.estimand, Estimand::rmst) << c.id;
      EXPECT_EQ(c.horizon, c.windows[0].last + 1.0) << c.id;
    }
    if (c.metric == Metric::capped) {
      EXPECT_EQ(c.estimand, Estimand::share) << c.id;
    }
    if (c.kind == Kind::compare) {
      EXPECT_EQ(c.pairing, Pairing::independent) << c.id;
    }
    changed += c.previousTest.has_value() ? 1u : 0u;
  }
  EXPECT_EQ(changed, 22u);  // 28 paper claims, of which C14-C17, C22 and C26 kept their test
}

}  // namespace
}  // namespace twofacets::claims
