// The study plans as data (reproduce/sensitivity.toml, reproduce/robustness.toml,
// spec/mazes/generator.toml): they load, they cover what they must, the maze-constant
// substitution gives back claims.toml on the paper's mazes, and bad entries are one-line
// errors naming file:line:col.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "claims/claims_file.hpp"
#include "maze/constraints.hpp"
#include "maze/optimal.hpp"
#include "io/number.hpp"
#include "io/register.hpp"
#include "studies/robustness/study.hpp"
#include "studies/sensitivity/plan.hpp"
#include "studies/robustness/statement_quotes.hpp"
#include "test_util.hpp"

namespace twofacets::study {
namespace {

const std::string kRepro = TWOFACETS_REPRODUCE_DIR;

StudyContext context() {
  StudyContext ctx;
  ctx.specDir = test::specDir();
  ctx.plan = loadPlan(kRepro + "/figures.toml", ctx.specDir);
  return ctx;
}

claims::ClaimsFile claimsFile() { return claims::readClaimsFile(test::specPath("claims.toml")); }

std::string plan(const std::string& reading) { return "[[reading]]\n" + reading; }

// The error of loading `text` as a sensitivity plan, which must name the file and a line.
std::string sensitivityError(const std::string& text) {
  test::TempDir dir;
  const std::string path = dir.write("s.toml", text);
  const std::string msg = test::inputErrorOf([&] { loadSensitivityPlan(path, context()); });
  EXPECT_TRUE(test::startsWith(msg, path + ":")) << msg;
  EXPECT_TRUE(test::oneLine(msg)) << msg;
  return msg;
}

TEST(SensitivityPlan, TheRealPlanLoadsAndEveryIdIsFileNameSafe) {
  const auto p = loadSensitivityPlan(kRepro + "/sensitivity.toml", context());
  EXPECT_GE(p.readings.size(), 20u);
  for (const auto& r : p.readings) {
    EXPECT_FALSE(r.sets.empty()) << r.id;
    EXPECT_TRUE(test::startsWith(r.id, r.ambiguity + "-")) << r.id << " should start with its entry";
  }
}

// Item 6: one reading per alternative for every switch but the seeds (A15) and mazes (A16).
TEST(SensitivityPlan, EverySwitchOfTheRegisterIsVariedOrSaysWhyNot) {
  const auto p = loadSensitivityPlan(kRepro + "/sensitivity.toml", context());
  std::set<std::string> covered;
  for (const auto& r : p.readings)
    for (const auto& k : setKeys(r.sets)) covered.insert(k);
  for (const auto& u : p.unvaried) covered.insert(u.key);
  for (const auto& e : readRegister(test::specDir()))
    for (const auto& s : e.switches) {
      if (isExcludedSwitch(s)) {
        EXPECT_EQ(covered.count(s), 0u) << s;
        continue;
      }
      EXPECT_EQ(covered.count(s), 1u) << e.id << " switch " << s << " has no reading and no [[unvaried]] reason";
    }
}

TEST(SensitivityPlan, BadEntriesAreErrorsAtTheirPlace) {
  const std::string ok = "id = \"A1-x\"\nambiguity = \"A1\"\nlabel = \"l\"\n";
  EXPECT_NE(sensitivityError(plan(ok + "set = [\"temperature.reset=episode\"]\ncolour = 1\n")).find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(sensitivityError(plan(ok + "set = [\"recency.weight=0.1\"]\n")).find("not a switch of A1"),
            std::string::npos);
  EXPECT_NE(sensitivityError(plan(ok + "set = [\"temperature.reset=sometimes\"]\n")).find("reading A1-x"),
            std::string::npos);
  EXPECT_NE(sensitivityError(plan(ok + "set = [\"temperature.reset\"]\n")).find("not key=value"), std::string::npos);
  EXPECT_NE(sensitivityError(plan("id = \"best\"\nambiguity = \"A1\"\nlabel = \"l\"\nset = [\"temperature.reset=episode\"]\n"))
                .find("file-name safe"),
            std::string::npos);
  EXPECT_NE(sensitivityError(plan("id = \"a/b\"\nambiguity = \"A1\"\nlabel = \"l\"\nset = [\"temperature.reset=episode\"]\n"))
                .find("file-name safe"),
            std::string::npos);
  EXPECT_NE(sensitivityError(plan("id = \"x\"\nambiguity = \"A99\"\nlabel = \"l\"\nset = [\"a=b\"]\n")).find("A99"),
            std::string::npos);
  EXPECT_NE(sensitivityError(plan("id = \"x\"\nambiguity = \"A16\"\nlabel = \"l\"\nset = [\"maze.before=M3.maze\"]\n"))
                .find("not varied by this study"),
            std::string::npos);
  const std::string twice = plan(ok + "set = [\"temperature.reset=episode\"]\n");
  EXPECT_NE(sensitivityError(twice + twice).find("used twice"), std::string::npos);
  EXPECT_NE(sensitivityError("[[unvaried]]\nswitch = \"no.such\"\nwhy = \"x\"\n" + twice).find("not a switch"),
            std::string::npos);
}

TEST(SensitivityPlan, TheConfirmationSeedsAreDeclaredAndApartFromTheExploratoryOnes) {
  const auto p = loadSensitivityPlan(kRepro + "/sensitivity.toml", context());
  const auto seeds = context().plan.seeds;
  EXPECT_TRUE(p.confirm.seeds.first > seeds.last || p.confirm.seeds.last < seeds.first) << "Y1a: disjoint";
  EXPECT_EQ(p.confirm.seeds.count(), seeds.count()) << "confirmed on as many seeds as were explored";
  const std::string reading = "[[reading]]\nid = \"A1-x\"\nambiguity = \"A1\"\nlabel = \"l\"\n"
                              "set = [\"temperature.reset=episode\"]\n";
  EXPECT_NE(sensitivityError(reading).find("confirm"), std::string::npos);
  EXPECT_NE(sensitivityError(reading + "[confirm]\nseeds = \"1000-1999\"\n").find("test_seeds"), std::string::npos);
  EXPECT_NE(sensitivityError(reading + "[confirm]\nseeds = \"9-2\"\ntest_seeds = \"10-19\"\n").find("seeds"),
            std::string::npos);
  EXPECT_NE(sensitivityError(reading + "[confirm]\nseeds = \"1000-1999\"\ntest_seeds = \"1990-2000\"\n")
                .find("overlaps"),
            std::string::npos);
  EXPECT_NE(sensitivityError(reading + "[confirm]\nseeds = \"1-2\"\ntest_seeds = \"3-4\"\nextra = 1\n")
                .find("unknown key 'extra'"),
            std::string::npos);
}

TEST(RobustnessPlan, TheRealPlanLoadsWithAtLeast100Triples) {
  const auto c = claimsFile();
  const auto p = loadRobustnessPlan(kRepro + "/robustness.toml", c, {"M1", "M2", "M3"});
  EXPECT_GE(p.triples, 100u);
  EXPECT_FALSE(p.derivations.empty());
  const auto stems = mazeStems(scenarioMazes(context()));
  EXPECT_EQ(stems, (std::vector<std::string>{"M1", "M2", "M3"}));
}

std::map<std::string, int> paperLengths() {
  std::map<std::string, int> out;
  for (const char* m : {"M1", "M2", "M3"}) out[m] = shortestPathLength(loadMaze(test::specPath(std::string("mazes/") + m + ".maze")));
  return out;
}

// Y2: on the paper's mazes the substitution is the identity, to the bit.
TEST(RobustnessPlan, TheSubstitutionGivesBackClaimsTomlOnThePapersMazes) {
  const auto c = claimsFile();
  const auto p = loadRobustnessPlan(kRepro + "/robustness.toml", c, {"M1", "M2", "M3"});
  const auto lengths = paperLengths();
  EXPECT_EQ(lengths, (std::map<std::string, int>{{"M1", 13}, {"M2", 15}, {"M3", 9}}));
  std::vector<std::pair<std::string, std::string>> applied;
  const auto d = deriveClaims(c, p.derivations, lengths, &applied);
  EXPECT_EQ(applied.size(), p.derivations.size());
  ASSERT_EQ(d.claims.size(), c.claims.size());
  for (std::size_t i = 0; i < c.claims.size(); ++i) {
    EXPECT_EQ(d.claims[i].optimalSteps, c.claims[i].optimalSteps) << c.claims[i].id;
    EXPECT_EQ(d.claims[i].threshold, c.claims[i].threshold) << c.claims[i].id;
    EXPECT_EQ(d.claims[i].minEffect, c.claims[i].minEffect) << c.claims[i].id;
    EXPECT_EQ(d.claims[i].statement, c.claims[i].statement) << c.claims[i].id;  // claims.csv byte-identical
  }
}

TEST(RobustnessPlan, TheSubstitutionFollowsAnotherTriplesLengths) {
  const auto c = claimsFile();
  const auto p = loadRobustnessPlan(kRepro + "/robustness.toml", c, {"M1", "M2", "M3"});
  const auto d = deriveClaims(c, p.derivations, {{"M1", 11}, {"M2", 17}, {"M3", 7}});
  std::map<std::string, const claims::Claim*> byId;
  for (const auto& x : d.claims) byId[x.id] = &x;
  EXPECT_EQ(byId["C3"]->optimalSteps, 17);
  EXPECT_EQ(byId["C7"]->threshold, 13.2);   // 1.2 x 11
  EXPECT_EQ(byId["C10"]->threshold, 20.4);  // 1.2 x 17
  EXPECT_EQ(byId["C13"]->minEffect, 0.7);   // 10% of 7
  EXPECT_EQ(byId["C23"]->threshold, 11.0);  // M1's route, still open in M3
  EXPECT_EQ(byId["C18"]->minEffect, 0.55);  // 5% of 11
  EXPECT_EQ(byId["C1"]->threshold, 0.9);    // not a maze length: kept
  // Every adaptation-epoch claim carries the paper's path length and must be substituted.
  std::set<std::string> derived;
  for (const auto& x : p.derivations)
    if (x.field == DerivedField::optimalSteps) derived.insert(x.claim);
  for (const auto& x : c.claims)
    if (x.summary == claims::Summary::adaptationEpoch) {
      EXPECT_EQ(derived.count(x.id), 1u) << x.id;
    }
}

std::map<std::string, const claims::Claim*> byId(const claims::ClaimsFile& f) {
  std::map<std::string, const claims::Claim*> out;
  for (const auto& x : f.claims) out[x.id] = &x;
  return out;
}

// A triple's statements quote the constants tested on it (hand-worked for M1 11, M2 17, M3 7).
TEST(RobustnessPlan, StatementsNameTheTriplesConstants) {
  const auto c = claimsFile();
  const auto p = loadRobustnessPlan(kRepro + "/robustness.toml", c, {"M1", "M2", "M3"});
  std::vector<std::pair<std::string, std::string>> applied;
  const auto d = deriveClaims(c, p.derivations, {{"M1", 11}, {"M2", 17}, {"M3", 7}}, &applied);
  auto id = byId(d);
  EXPECT_EQ(id["C3"]->statement,
            "In S1 the simple Q-learner with floor 1.5 finds the new 17-step path by epoch 130 on average (adaptation epoch < 130).");
  EXPECT_EQ(id["C7"]->statement, "In S1, epochs 20-80, DAE is near optimal: mean steps per epoch below 13.2 (1.2 x 11).");
  EXPECT_EQ(id["C10"]->statement,
            "In S1, epochs 150-200, RBE is near optimal on M2: mean steps per epoch below 20.4 (1.2 x 17).");
  EXPECT_EQ(id["C13"]->statement,
            "In S2, epochs 81-200, floor 2 takes more steps per epoch than floor 0.05, by at least 0.7 steps.");
  EXPECT_EQ(id["C18"]->statement,
            "In S2, epochs 20-80, DAE takes fewer steps per epoch than RBE, by at least 0.55 steps.");
  EXPECT_EQ(id["C23"]->statement,
            "In S2, epochs 150-200, RB-DAE takes the shortcut: mean steps per epoch below 10.3 (the old 11-step route minus 0.7).");
  // The bound in hundredths: 2 - 1.7 as a double sum would read 0.30000000000000004.
  EXPECT_EQ(byId(deriveClaims(c, p.derivations, {{"M1", 2}, {"M2", 17}, {"M3", 17}}))["C23"]->statement,
            "In S2, epochs 150-200, RB-DAE takes the shortcut: mean steps per epoch below 0.3 (the old 2-step route minus 1.7).");
  EXPECT_EQ(id["C27"]->statement,
            "In S2, epochs 150-200, floor 2 does not consistently take the shortcut: mean steps per epoch above 8.4 (1.2 x 7).");
  EXPECT_EQ(id["C11"]->statement, byId(c)["C11"]->statement);  // quotes no path length
  bool recorded = false;
  for (const auto& [k, v] : applied) recorded = recorded || (k == "C7.statement" && v == id["C7"]->statement);
  EXPECT_TRUE(recorded) << "the rewritten statement is a point input (manifest extra)";
}

// The numbers of a statement, by a regex of its own (not numbersIn).
std::vector<std::string> numbers(const std::string& text) {
  static const std::regex number(R"((^|[^A-Za-z0-9.])([0-9]+(\.[0-9]+)?))");
  std::vector<std::string> out;
  for (std::sregex_iterator it(text.begin(), text.end(), number), end; it != end; ++it) out.push_back((*it)[2]);
  return out;
}

std::string fieldText(const claims::Claim& x, DerivedField f) {
  return f == DerivedField::optimalSteps ? std::to_string(x.optimalSteps)
         : f == DerivedField::threshold  ? formatDouble(x.threshold)
                                         : formatDouble(x.minEffect);
}

// What a derived claim tests, as the numbers a statement may name: its derived fields, the
// derivations' maze lengths and, when its threshold or min_effect is derived, a threshold
// claim's bound threshold -+ min_effect.
std::set<std::string> testedNumbers(const claims::Claim& x, const std::vector<Derivation>& ds,
                                    const std::map<std::string, int>& lengths) {
  std::set<std::string> out;
  for (const auto& d : ds) {
    if (d.claim != x.id) continue;
    out.insert(std::to_string(lengths.at(d.maze)));
    out.insert(fieldText(x, d.field));
    if (x.kind == claims::Kind::threshold && d.field != DerivedField::optimalSteps)
      out.insert(formatDouble(std::round((x.threshold + stats::directionSign(x.direction) * x.minEffect) * 100) / 100));
  }
  return out;
}

// On every triple of the plan (the first 25) and on our mazes: a derived claim's statement
// names the same count of numbers as claims.toml's; each one is either a number of claims.toml's
// statement that is none of our mazes' tested constants (an epoch, a floor) or one tested on
// this triple; and each tested constant claims.toml's statement names is named. A statement
// that kept our mazes' "15-step" or "(1.2 x 13)" on another triple fails.
TEST(RobustnessPlan, NoTriplesStatementNamesAConstantItDidNotTest) {
  const auto c = claimsFile();
  const auto p = loadRobustnessPlan(kRepro + "/robustness.toml", c, {"M1", "M2", "M3"});
  const auto g = loadGeneratorSpec(test::specDir());
  const auto paper = paperLengths();
  std::vector<std::map<std::string, int>> triples{paper, {{"M1", 48}, {"M2", 5}, {"M3", 6}}};
  for (std::uint64_t k = 0; k < 25; ++k) {
    Rng rng = tripleStream(p.generatorSeed, k);
    const MazeTriple t = generateTriple(g.frame, g.params, rng);
    triples.push_back({{"M1", shortestPathLength(t.m1)}, {"M2", shortestPathLength(t.m2)}, {"M3", shortestPathLength(t.m3)}});
  }
  auto reference = byId(c);
  int rewritten = 0;
  for (const auto& lengths : triples) {
    const auto d = deriveClaims(c, p.derivations, lengths);
    for (const auto& x : d.claims) {
      const claims::Claim& ref = *reference[x.id];
      const auto ours = testedNumbers(ref, p.derivations, paper), tested = testedNumbers(x, p.derivations, lengths);
      const auto before = numbers(ref.statement), after = numbers(x.statement);
      ASSERT_EQ(after.size(), before.size()) << x.id << ": " << x.statement;
      for (const auto& n : after) {
        const bool kept = std::count(before.begin(), before.end(), n) > 0 && ours.count(n) == 0;
        EXPECT_TRUE(kept || tested.count(n) > 0)
            << x.id << " names " << n << ", which it did not test on M1 " << lengths.at("M1") << ", M2 "
            << lengths.at("M2") << ", M3 " << lengths.at("M3") << ": " << x.statement;
      }
      for (const auto& dv : p.derivations) {
        if (dv.claim != x.id) continue;
        const std::string was = fieldText(ref, dv.field), now = fieldText(x, dv.field);
        if (std::count(before.begin(), before.end(), was) > 0) {
          EXPECT_GT(std::count(after.begin(), after.end(), now), 0) << x.id << " does not name its " << now << ": "
                                                                   << x.statement;
        }
      }
      rewritten += x.statement != ref.statement ? 1 : 0;
    }
  }
  EXPECT_GT(rewritten, 100);  // the check is not vacuous: most triples change most statements
}

// The error of loading a robustness plan with one [[derive]] entry, which must be one line
// naming the file and a line.
const std::string kPlanHead = "triples = 100\ngenerator_seed = 1\nseeds = \"0-9\"\n[[derive]]\n";
std::string robustnessPlanError(const claims::ClaimsFile& c, const std::string& derive) {
  test::TempDir dir;
  const std::string path = dir.write("r.toml", kPlanHead + derive);
  const std::string msg = test::inputErrorOf([&] { loadRobustnessPlan(path, c, {"M1", "M2", "M3"}); });
  EXPECT_TRUE(test::startsWith(msg, path + ":")) << msg;
  EXPECT_TRUE(test::oneLine(msg)) << msg;
  return msg;
}

TEST(RobustnessPlan, NumbersInSkipsNames) {
  EXPECT_EQ(numbersIn("In S1, epochs 20-80, floor 1.5: below 15.6 (1.2 x 13). M2's 0.05."),
            (std::vector<std::string>{"20", "80", "1.5", "15.6", "1.2", "13", "0.05"}));
}

TEST(RobustnessPlan, BadQuotedTextsAreErrorsAtTheirPlace) {
  const auto c = claimsFile();
  auto error = [&](const std::string& derive) { return robustnessPlanError(c, derive); };
  const std::string c5 = "claim = \"C5\"\nfield = \"optimal_steps\"\nmaze = \"M2\"\npercent = 100\n";
  // Without `quoted` C5's "15-step" would stay 15 on every triple.
  EXPECT_NE(error(c5).find("names 15 (its optimal_steps) outside a quoted text"), std::string::npos);
  EXPECT_NE(error(c5 + "quoted = \"the new {value} step path\"\n").find("is not in the claim's statement"),
            std::string::npos);
  EXPECT_NE(error(c5 + "quoted = \"the new {steps}-step {path}\"\n").find("unknown placeholder {path}"),
            std::string::npos);
  EXPECT_NE(error(c5 + "quoted = \"the new 15-step path\"\n").find("no placeholder"), std::string::npos);
  EXPECT_NE(error(c5 + "quoted = \"the new {bound}-step path\"\n").find("{bound} needs the threshold or min_effect"),
            std::string::npos);
  EXPECT_NE(error("claim = \"C4\"\nfield = \"min_effect\"\nmaze = \"M1\"\npercent = 10\nquoted = \"at least {bound}\"\n")
                .find("{bound} needs the threshold or min_effect of a threshold claim"),
            std::string::npos);
  EXPECT_NE(error("claim = \"C4\"\nfield = \"min_effect\"\nmaze = \"M1\"\npercent = 7\nquoted = \"at least {value} "
                  "steps ({steps})\"\n")
                .find("{steps}"),
            std::string::npos);
  EXPECT_NE(error("claim = \"C23\"\nfield = \"threshold\"\nmaze = \"M1\"\npercent = 100\nquoted = \"the old {value}-step "
                  "route\"\n")
                .find("names 12.1 (its bound)"),
            std::string::npos);
  // The real entry, quoted the same, loads.
  test::TempDir dir;
  EXPECT_NO_THROW(loadRobustnessPlan(dir.write("ok.toml", kPlanHead + c5 + "quoted = \"the new {value}-step path\"\n"),
                                     c, {"M1", "M2", "M3"}));
}

TEST(RobustnessPlan, BadDerivationsAreErrorsAtTheirPlace) {
  const auto c = claimsFile();
  auto error = [&](const std::string& derive) { return robustnessPlanError(c, derive); };
  EXPECT_NE(error("claim = \"C99\"\nfield = \"threshold\"\nmaze = \"M1\"\npercent = 100\n").find("C99"), std::string::npos);
  EXPECT_NE(error("claim = \"C4\"\nfield = \"threshold\"\nmaze = \"M1\"\npercent = 100\n").find("no threshold"),
            std::string::npos);
  EXPECT_NE(error("claim = \"C4\"\nfield = \"optimal_steps\"\nmaze = \"M1\"\npercent = 100\n").find("no optimal_steps"),
            std::string::npos);
  EXPECT_NE(error("claim = \"C7\"\nfield = \"threshold\"\nmaze = \"M4\"\npercent = 120\n").find("M4"), std::string::npos);
  EXPECT_NE(error("claim = \"C3\"\nfield = \"optimal_steps\"\nmaze = \"M2\"\npercent = 120\n").find("percent must be 100"),
            std::string::npos);
  EXPECT_NE(error("claim = \"C7\"\nfield = \"threshold\"\nmaze = \"M1\"\npercent = 120\n[[derive]]\nclaim = \"C7\"\n"
                  "field = \"threshold\"\nmaze = \"M1\"\npercent = 120\n")
                .find("derived twice"),
            std::string::npos);
  EXPECT_NE(error("claim = \"C7\"\nfield = \"threshold\"\nmaze = \"M1\"\npercent = 120\nscale = 2\n").find("unknown key"),
            std::string::npos);
}

// The generator's spec file draws the plan's triples: every one passes the paper's checks.
TEST(GeneratorSpec, ThePlansTriplesPassTheConstraints) {
  const auto g = loadGeneratorSpec(test::specDir());
  const auto p = loadRobustnessPlan(kRepro + "/robustness.toml", claimsFile(), {"M1", "M2", "M3"});
  EXPECT_EQ(g.frame.rows, 7);
  EXPECT_EQ(g.frame.cols, 7);
  for (std::uint64_t k = 0; k < p.triples; ++k) {
    Rng rng = tripleStream(p.generatorSeed, k);
    const MazeTriple t = generateTriple(g.frame, g.params, rng);
    EXPECT_TRUE(checkS1(t.m1, t.m2).empty()) << k;
    EXPECT_TRUE(checkS2(t.m1, t.m3).empty()) << k;
  }
}

}  // namespace
}  // namespace twofacets::study
