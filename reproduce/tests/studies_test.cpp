// The study plans as data (reproduce/sensitivity.toml, reproduce/robustness.toml,
// spec/mazes/generator.toml): they load, they cover what they must, the maze-constant
// substitution gives back claims.toml on the paper's mazes, and bad entries are one-line
// errors naming file:line:col.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "claims/claims_file.hpp"
#include "maze/constraints.hpp"
#include "maze/optimal.hpp"
#include "study/register.hpp"
#include "study/robustness.hpp"
#include "study/sensitivity_plan.hpp"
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

TEST(RobustnessPlan, BadDerivationsAreErrorsAtTheirPlace) {
  const auto c = claimsFile();
  const std::string head = "triples = 100\ngenerator_seed = 1\nseeds = \"0-9\"\n[[derive]]\n";
  auto error = [&](const std::string& derive) {
    test::TempDir dir;
    const std::string path = dir.write("r.toml", head + derive);
    const std::string msg = test::inputErrorOf([&] { loadRobustnessPlan(path, c, {"M1", "M2", "M3"}); });
    EXPECT_TRUE(test::startsWith(msg, path + ":")) << msg;
    return msg;
  };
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
