// src/run/steps_table.hpp (steps.csv read back), the goals summaries of claims on time
// steps (per_seed.hpp), the families of claims (Holm within each, onlyFamilies) and the check
// of each claim's scenario against the spec (claims_file.hpp checkClaimScenarios).
#include "run/steps_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/per_seed.hpp"
#include "claims/report.hpp"
#include "claims/claims_test_util.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "env/environment.hpp"
#include "maze/maze.hpp"
#include "maze/optimal.hpp"
#include "stats/holm.hpp"
#include "tex/claims_table.hpp"
#include "tex/discussion.hpp"

namespace twofacets::claims {
namespace {

namespace fs = std::filesystem;
using test::inputErrorOf;
using test::writeTemp;

const std::string kHeader = "scenario,agent,seed,step,cumulative_reward\n";

// DIR/<scenario>/<agent>/steps.csv holding `body` sealed, and the manifest beside it recording
// it as run_command does (O9: lines, inputs, sha256, seeds, steps). Returns the steps.csv path.
std::string writeSteps(const std::string& dir, const std::string& scenario, const std::string& agent,
                       const std::string& body, std::uint64_t firstSeed, std::uint64_t lastSeed, long long steps,
                       bool manifest = true) {
  const fs::path folder = fs::path(dir) / scenario / agent;
  fs::remove_all(folder);
  fs::create_directories(folder);
  const std::string params = sha256Hex("fixture " + folder.string());
  const std::string sealed = sealCsv(body, params);
  const Unsealed u = unsealCsv(sealed, "steps.csv");
  nlohmann::ordered_json m = {
      {"tool", "twofacets test fixture"}, {"scenario", scenario}, {"agent", agent}, {"params_sha256", params}};
  m["outputs"] = {{"steps.csv",
                   {{"lines", u.seal.lines},
                    {"inputs", u.seal.inputs},
                    {"sha256", u.seal.sha256},
                    {"seeds", {{"first", firstSeed}, {"last", lastSeed}}},
                    {"steps", steps}}}};
  writeFileAtomic((folder / "steps.csv").string(), sealed);
  if (manifest) writeFileAtomic((folder / "manifest.json").string(), sealJson(m));
  return (folder / "steps.csv").string();
}

// Rows of seeds first..last, `steps` each; seed s reaches the goal at every step that is a
// multiple of (2 + s % 3), so its cumulative at step t is t / (2 + s % 3).
std::string regularRows(const std::string& scenario, const std::string& agent, std::uint64_t first,
                        std::uint64_t last, long long steps) {
  std::string out;
  for (std::uint64_t s = first; s <= last; ++s)
    for (long long t = 1; t <= steps; ++t)
      out += scenario + "," + agent + "," + std::to_string(s) + "," + std::to_string(t) + "," +
             std::to_string(t / static_cast<long long>(2 + s % 3)) + "\n";
  return out;
}

std::string tempDir(const std::string& name) {
  return (fs::path(::testing::TempDir()) / ("twofacets_steps_test_" + std::to_string(::getpid())) / name).string();
}

TEST(StepTable, ReadsWhatTheWriterWrites) {
  const auto path = writeSteps(tempDir("ok"), "B", "x", kHeader + regularRows("B", "x", 3, 5, 12), 3, 5, 12);
  EXPECT_EQ(stepsPath(tempDir("ok"), "B", "x"), path);
  const auto t = readStepTable(path, "B", "x");
  EXPECT_EQ(t.seeds, (std::vector<std::uint64_t>{3, 4, 5}));
  EXPECT_EQ(t.steps, 12);
  ASSERT_EQ(t.cumulative.size(), 36u);
  EXPECT_EQ(t.sha256, sha256File(path));
  // Seed 3 scores every 2 steps, seed 4 every 3, seed 5 every 4.
  EXPECT_EQ(t.at(0, 12), 6);
  EXPECT_EQ(t.cumulative[t.index(1, 12)], 4);
  EXPECT_EQ(t.at(2, 0), 0);
  EXPECT_EQ(t.goals(0, 1, 12), 6);
  EXPECT_EQ(t.goals(0, 4, 7), 2);   // steps 4 and 6
  EXPECT_EQ(t.goals(1, 7, 12), 2);  // steps 9 and 12
  EXPECT_EQ(t.goals(2, 5, 7), 0);
}

TEST(StepTable, RefusesWhatTheWriterCannotHaveWritten) {
  struct Case {
    std::string name, body, expected;
  };
  // Seeds 0-1, 3 steps each, good rows: 0,1,1 / 0,1,1 cumulative 0,1,1 and 0,0,1.
  const std::string good = "B,x,0,1,0\nB,x,0,2,1\nB,x,0,3,1\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n";
  const std::vector<Case> cases{
      {"swapped", "B,x,1,1,0\nB,x,1,2,1\nB,x,1,3,1\nB,x,0,1,0\nB,x,0,2,0\nB,x,0,3,1\n",
       ":2: seed 1 step 1, expected seed 0 step 1"},
      {"relabelled", "B,x,0,1,0\nB,x,0,2,1\nB,x,1,3,1\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n",
       ":4: seed 1 step 3, expected seed 0 step 3"},
      {"falls", "B,x,0,1,0\nB,x,0,2,1\nB,x,0,3,0\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n",
       ":4: cumulative_reward 0 falls from 1"},
      {"jumps", "B,x,0,1,0\nB,x,0,2,2\nB,x,0,3,2\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n",
       ":3: cumulative_reward 2 rises from 0 by more than one goal"},
      {"agent", "B,x,0,1,0\nB,y,0,2,1\nB,x,0,3,1\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n", ":3: agent 'y', expected 'x'"},
      {"scenario", "C,x,0,1,0\nB,x,0,2,1\nB,x,0,3,1\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n",
       ":2: scenario 'C', expected 'B'"},
      {"fields", "B,x,0,1,0,7\nB,x,0,2,1\nB,x,0,3,1\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n", ":2: expected 5 fields"},
      {"negative", "B,x,0,1,-1\nB,x,0,2,1\nB,x,0,3,1\nB,x,1,1,0\nB,x,1,2,0\nB,x,1,3,1\n",
       ":2: cumulative_reward '-1' is not a whole number >= 0"},
      {"short", "B,x,0,1,0\nB,x,0,2,1\nB,x,0,3,1\nB,x,1,1,0\nB,x,1,2,0\n", ": ends at seed 1 step 3"},
      {"long", good + "B,x,2,1,0\n", ":8: seed 2 step 1: more rows than the manifest's seeds 0-1"},
  };
  for (const auto& c : cases) {
    const auto path = writeSteps(tempDir(c.name), "B", "x", kHeader + c.body, 0, 1, 3);
    const auto msg = inputErrorOf([&] { readStepTable(path, "B", "x"); });
    EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
  // The good rows are read: the cases fail for their one defect only.
  EXPECT_EQ(readStepTable(writeSteps(tempDir("good"), "B", "x", kHeader + good, 0, 1, 3), "B", "x").seeds.size(), 2u);
  const auto header = writeSteps(tempDir("header"), "B", "x", "scenario,agent,seed,epoch,cumulative_reward\n" + good, 0, 1, 3);
  EXPECT_NE(inputErrorOf([&] { readStepTable(header, "B", "x"); }).find(":1: the header is not"), std::string::npos);
}

TEST(StepTable, TheSealAndTheManifestMustRecordExactlyThisFile) {
  const std::string body = kHeader + regularRows("B", "x", 0, 1, 4);
  // An edited row behind the seal.
  const auto edited = writeSteps(tempDir("edited"), "B", "x", body, 0, 1, 4);
  std::string text = readFileText(edited);
  text.replace(text.find("B,x,1,4,1"), 9, "B,x,1,4,2");
  writeFileAtomic(edited, text);
  EXPECT_TRUE(twofacets::test::startsWith(inputErrorOf([&] { readStepTable(edited, "B", "x"); }), edited + ":"));
  // No manifest beside it.
  const auto orphan = writeSteps(tempDir("orphan"), "B", "x", body, 0, 1, 4, false);
  EXPECT_NE(inputErrorOf([&] { readStepTable(orphan, "B", "x"); }).find("manifest.json: missing"), std::string::npos);
  // A manifest of other seeds, another budget, another pair, another file.
  const auto wider = writeSteps(tempDir("wider"), "B", "x", body, 0, 2, 4);
  EXPECT_NE(inputErrorOf([&] { readStepTable(wider, "B", "x"); }).find("records seeds 0-2 x 4 steps, more rows than"),
            std::string::npos);
  const auto later = writeSteps(tempDir("later"), "B", "x", body, 1, 2, 4);
  EXPECT_NE(inputErrorOf([&] { readStepTable(later, "B", "x"); }).find(":2: seed 0 step 1, expected seed 1 step 1"),
            std::string::npos);
  const auto longer = writeSteps(tempDir("longer"), "B", "x", body, 0, 1, 5);
  EXPECT_NE(inputErrorOf([&] { readStepTable(longer, "B", "x"); }).find("more rows than"), std::string::npos);
  const auto other = writeSteps(tempDir("other"), "B", "x", body, 0, 1, 4);
  EXPECT_NE(inputErrorOf([&] { readStepTable(other, "B", "y"); }).find("the manifest of B/x, not of B/y"), std::string::npos);
  const auto swapped = writeSteps(tempDir("swapped"), "B", "x", body, 0, 1, 4);
  const auto another = writeSteps(tempDir("another"), "B", "x", kHeader + regularRows("B", "x", 0, 1, 4) + "\n", 0, 1, 4);
  for (const std::string suffix : {"", ".seal"})  // the file with its seal (O5a), as a user copies it
    fs::copy_file(another + suffix, swapped + suffix, fs::copy_options::overwrite_existing);
  EXPECT_NE(inputErrorOf([&] { readStepTable(swapped, "B", "x"); }).find("manifest.json: does not match"), std::string::npos);
  EXPECT_NE(inputErrorOf([&] { readStepTable(tempDir("none") + "/steps.csv", "B", "x"); }).find("cannot open file"),
            std::string::npos);
}

// A claims file of one [family] table and the given claims.
std::string claimsText(const std::string& claims) {
  return "[family]\nalpha = 0.05\nbootstrap = 1000\nconfidence = 0.95\n" + claims;
}

std::string goalsClaim(const std::string& id, const std::string& summary, const std::string& windows,
                       const std::string& tail) {
  return "[[claim]]\nid = \"" + id + "\"\nfamily = \"textbook\"\nstatement = \"s\"\nscenario = \"B\"\nmetric = \"goals\"\n"
         "summary = \"" + summary + "\"\nwindows = " + windows + "\n" + tail;
}

const std::string kStated = "estimand = \"mean\"\nunit = \"seed\"\npairing = \"none\"\n";
const std::string kThreshold = "kind = \"threshold\"\nagents = [\"x\"]\ndirection = \"greater\"\nthreshold = 1.0\ntest = \"t\"\n" + kStated;

TEST(StepTable, GoalsSummariesOfAHandMadeTable) {
  const auto path = writeSteps(tempDir("goals"), "B", "x", kHeader + regularRows("B", "x", 0, 2, 12), 0, 2, 12);
  const auto t = readStepTable(path, "B", "x");
  const auto file = readClaimsFile(writeTemp(
      "goals.toml", claimsText(goalsClaim("total", "total", "[[3, 12]]", kThreshold) +
                               goalsClaim("rate", "mean", "[[1, 12]]", kThreshold) +
                               goalsClaim("change", "change", "[[1, 4], [5, 12]]", kThreshold) +
                               goalsClaim("late", "total", "[[10, 13]]", kThreshold))));
  ASSERT_EQ(file.claims.size(), 4u);
  EXPECT_TRUE(onTimeSteps(file.claims[0]));
  EXPECT_EQ(file.claims[0].family, kTextbookFamily);
  // Seed 0 scores at 2,4,..,12; seed 1 at 3,6,9,12; seed 2 at 4,8,12.
  EXPECT_EQ(perSeedSummaries(t, file.claims[0]), (std::vector<double>{5, 4, 3}));  // goals in 3..12
  EXPECT_EQ(perSeedSummaries(t, file.claims[1]), (std::vector<double>{0.5, 4.0 / 12, 0.25}));
  // Rate over 5..12 minus rate over 1..4: (4/8 - 2/4), (3/8 - 1/4), (2/8 - 1/4).
  EXPECT_EQ(perSeedSummaries(t, file.claims[2]), (std::vector<double>{0.0, 0.125, 0.0}));
  const auto beyond = inputErrorOf([&] { perSeedSummaries(t, file.claims[3]); });
  EXPECT_NE(beyond.find("needs time steps 10-13 but the file has 12"), std::string::npos) << beyond;
  // A time-step claim never reads an epochs table, nor an epoch claim a steps table.
  const auto epochs = readEpochTable(test::resultsPath("S1", "fast"), "S1", "fast");
  EXPECT_NE(inputErrorOf([&] { perSeedSummaries(epochs, file.claims[0]); }).find("it reads steps.csv"), std::string::npos);
}

// The paper's synthetic claims (data/claims/claims_verdicts.toml, family paper) with two
// textbook claims appended, on a results folder holding both kinds of file.
TEST(Families, HolmRunsWithinEachFamily) {
  const std::string dir = test::sealedResults();
  writeSteps(dir, "B", "x", kHeader + regularRows("B", "x", 0, 9, 30), 0, 9, 30);
  const std::string paper = readFileText(test::dataPath("claims/claims_verdicts.toml"));
  const std::string textbook =
      goalsClaim("T1", "total", "[[1, 30]]",
                 "kind = \"threshold\"\nagents = [\"x\"]\ndirection = \"greater\"\nthreshold = 9.0\ntest = \"t\"\n" + kStated) +
      goalsClaim("T2", "total", "[[1, 30]]",
                 "kind = \"threshold\"\nagents = [\"x\"]\ndirection = \"less\"\nthreshold = 12.0\ntest = \"t\"\n" + kStated);
  EvaluateOptions o;
  o.rootSeed = 2006;
  o.powerReplicates = 100;
  const auto alone = evaluateClaims(readClaimsFile(writeTemp("paper.toml", paper)), dir, o);
  const auto both = evaluateClaims(readClaimsFile(writeTemp("both.toml", paper + "\n" + textbook)), dir, o);
  ASSERT_EQ(both.results.size(), alone.results.size() + 2);
  std::vector<double> pooled;
  for (const auto& r : both.results) pooled.push_back(r.pBeyond);
  const auto holmOverAll = stats::holmAdjust(pooled);
  bool poolingWouldChange = false;
  for (std::size_t i = 0; i < alone.results.size(); ++i) {
    EXPECT_EQ(both.results[i].claim.family, kPaperFamily);
    EXPECT_EQ(both.results[i].pBeyond, alone.results[i].pBeyond);
    EXPECT_EQ(both.results[i].pAdjusted, alone.results[i].pAdjusted) << both.results[i].claim.id;
    EXPECT_EQ(both.results[i].verdict, alone.results[i].verdict) << both.results[i].claim.id;
    poolingWouldChange = poolingWouldChange || holmOverAll[i] != alone.results[i].pAdjusted;
  }
  EXPECT_TRUE(poolingWouldChange) << "the check must tell Holm within families from Holm over the file";
  // The textbook pair is adjusted between its two claims only.
  const auto& t1 = both.results[alone.results.size()];
  const auto& t2 = both.results[alone.results.size() + 1];
  EXPECT_EQ(t1.claim.family, kTextbookFamily);
  const auto pair = stats::holmAdjust(std::vector<double>{t1.pBeyond, t2.pBeyond});
  EXPECT_EQ(t1.pAdjusted, pair[0]);
  EXPECT_EQ(t2.pAdjusted, pair[1]);
  // Goals in 1..30 per seed: 30 / (2 + s % 3) = 15, 10, 7, 15, ...: mean 11.1, against 9.
  EXPECT_EQ(t1.groups[0].values.front(), 15.0);
  EXPECT_NEAR(t1.effect, 11.1 - 9.0, 1e-12);
  EXPECT_EQ(t1.groups[0].file, stepsPath(dir, "B", "x"));
  EXPECT_EQ(both.inputHashes.at(stepsPath(dir, "B", "x")), sha256File(stepsPath(dir, "B", "x")));
  // claims.csv's family column, and the two families' verdicts in one table.
  const std::string csv = claimsCsv(both);
  EXPECT_NE(csv.find(",statement,family,role,estimand,"), std::string::npos);
  EXPECT_NE(csv.find(",textbook,confirmatory,mean,seed,none,t,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nR,"), std::string::npos);

  // onlyFamilies keeps one family, in the file's order, and records it in the inputs.
  const auto file = readClaimsFile(writeTemp("both2.toml", paper + "\n" + textbook));
  const auto tb = onlyFamilies(file, {kTextbookFamily}, "--family");
  ASSERT_EQ(tb.claims.size(), 2u);
  EXPECT_EQ(tb.claims[1].id, "T2");
  EXPECT_EQ(paperFamily(file).claims.size(), alone.results.size());
  EXPECT_NE(evaluationInputs(evaluateClaims(tb, dir, o)), evaluationInputs(evaluateClaims(file, dir, o)));
  EXPECT_NE(inputErrorOf([&] { onlyFamilies(file, {"book"}, "--family"); }).find("--family book: no claim of"),
            std::string::npos);
}

TEST(Families, EachClaimsScenarioIsResolvedInTheSpec) {
  const std::string spec = twofacets::test::specDir();
  auto check = [&](const std::string& name, const std::string& claims) {
    const auto path = writeTemp(name, claimsText(claims));
    return inputErrorOf([&] { checkClaimScenarios(readClaimsFile(path), spec); });
  };
  auto claim = [](const std::string& scenario, const std::string& metric, const std::string& windows) {
    return "[[claim]]\nid = \"X\"\nstatement = \"s\"\nscenario = \"" + scenario + "\"\nmetric = \"" + metric +
           "\"\nsummary = \"mean\"\nwindows = " + windows + "\n" + kThreshold;
  };
  EXPECT_NE(check("s3.toml", claim("S3", "steps", "[[1, 2]]")).find("claim X: scenario: unknown scenario 'S3'"),
            std::string::npos);
  EXPECT_NE(check("goals-s1.toml", claim("S1", "goals", "[[1, 2]]"))
                .find("metric 'goals' needs a scenario under a time-step budget"),
            std::string::npos);
  EXPECT_NE(check("steps-blocking.toml", claim("blocking", "steps", "[[1, 2]]")).find("the metric must be 'goals'"),
            std::string::npos);
  EXPECT_NE(check("late.toml", claim("blocking", "goals", "[[2001, 3001]]")).find("after the budget of 3000"),
            std::string::npos);
  EXPECT_NE(check("epoch.toml", claim("S1", "steps", "[[150, 201]]")).find("after its 200 epochs"), std::string::npos);
  // The spec's own claims file passes, and its textbook family is the five claims.
  const auto spec_claims = readClaimsFile(twofacets::test::specPath("claims.toml"));
  checkClaimScenarios(spec_claims, spec);
  const auto tb = onlyFamilies(spec_claims, {kTextbookFamily}, "--family");
  ASSERT_EQ(tb.claims.size(), 5u);
  for (const auto& c : tb.claims) EXPECT_TRUE(onTimeSteps(c)) << c.id;
}

// tex claims: the paper's table keeps the paper's rows, the textbook's family has its own.
TEST(Families, TheReportsTablesSplitByFamily) {
  const std::string header = std::string(kClaimsHeader) + "\n";
  const std::string paperRow = test::claimsRow({{"claim", "C1"}, {"statement", "\"a, b\""}});
  const std::string textbookRow = test::claimsRow({{"claim", "T1"},
                                                   {"statement", "\"t\""},
                                                   {"verdict", "inconclusive"},
                                                   {"p_adjusted", "0.4"},
                                                   {"informative", "no"},
                                                   {"family", "textbook"}});
  const auto both = twofacets::csvTableOf(header + paperRow + textbookRow, "claims.csv");
  EXPECT_EQ(tex::familyRows(both, kPaperFamily).rows.size(), 1u);
  ASSERT_EQ(tex::familyRows(both, kTextbookFamily).rows.size(), 1u);
  EXPECT_EQ(tex::familyRows(both, kTextbookFamily).text(0, "claim"), "T1");
  // A table without the column (hand-made, or from before the families): the paper's rows.
  const auto old = twofacets::csvTableOf("claim,verdict\nC1,reproduced\nC2,inconclusive\n", "old.csv");
  EXPECT_EQ(tex::familyRows(old, kPaperFamily).rows.size(), 2u);
  EXPECT_TRUE(tex::familyRows(old, kTextbookFamily).rows.empty());

  const auto file = readClaimsFile(writeTemp(
      "tex.toml", claimsText(goalsClaim("T1", "total", "[[1, 2]]", kThreshold) + "section = \"8.3\"\n")));
  const std::string table = tex::textbookTableTex(file, both);
  EXPECT_EQ(table.rfind("T1 & ", 0), 0u) << table;
  EXPECT_NE(table.find("\\tfverdict{inconclusive}"), std::string::npos) << table;
  EXPECT_NE(table.find("Textbook, section 8.3"), std::string::npos) << table;
  EXPECT_EQ(table.find("C1"), std::string::npos) << table;
  // Not evaluated at all: said in the table, not silently empty.
  const auto paperOnly = twofacets::csvTableOf(header + paperRow, "paper.csv");
  EXPECT_NE(tex::textbookTableTex(file, paperOnly).find("were not evaluated"), std::string::npos);
  // A textbook row the claims file does not hold is refused.
  const auto extra =
      twofacets::csvTableOf(header + textbookRow + test::claimsRow({{"claim", "T9"}, {"family", "textbook"}}), "x.csv");
  EXPECT_NE(inputErrorOf([&] { tex::textbookTableTex(file, extra); }).find("claim T9 is not in"), std::string::npos);
}

// tex discussion: the facets are the paper's thesis; a textbook row in claims.csv is in none.
TEST(Families, TheDiscussionReadsThePapersFamilyOnly) {
  const std::vector<tex::Facet> facets{{"a", "A", "thesis", {"C1"}}};
  const std::string header = "claim,verdict,family\n";
  const auto t = tex::discussionTex(facets, "facets.toml",
                                    twofacets::csvTableOf(header + "C1,reproduced,paper\nT1,inconclusive,textbook\n", "c.csv"),
                                    std::nullopt, std::nullopt);
  EXPECT_NE(t.defs.find("{total-claims}{1}"), std::string::npos) << t.defs;
  EXPECT_EQ(t.table.find("T1"), std::string::npos) << t.table;
  // A paper row outside every facet is still refused.
  EXPECT_NE(inputErrorOf([&] {
              tex::discussionTex(facets, "facets.toml", twofacets::csvTableOf(header + "C1,reproduced,paper\nC2,reproduced,paper\n", "c.csv"),
                                 std::nullopt, std::nullopt);
            }).find("claim C2 of c.csv is in no facet"),
            std::string::npos);
}

// Expected time steps from the start to the goal of an epsilon-greedy learner whose greedy
// moves follow shortest paths of `policy` (ties uniform; with probability epsilon a uniform move
// of the four), walking in `world`: value iteration on the expected steps to go.
double expectedEpisodeSteps(const Maze& policy, const Maze& world, double epsilon) {
  const auto dist = distancesFrom(policy, policy.goal);
  const Environment env(world);
  std::vector<double> togo(static_cast<std::size_t>(world.size()), 0.0), next = togo;
  for (int sweep = 0; sweep < 20000; ++sweep) {
    for (int s = 0; s < world.size(); ++s) {
      if (!world.isFree(s) || s == world.goal) continue;
      std::vector<int> greedy;
      int best = kUnreachable;
      for (int a = 0; a < kActions; ++a) {
        const int n = neighbour(policy, s, a);
        const int d = n < 0 ? kUnreachable : dist[static_cast<std::size_t>(n)];
        if (d == kUnreachable) continue;
        if (best == kUnreachable || d < best) {
          greedy.clear();
          best = d;
        }
        if (d == best) greedy.push_back(a);
      }
      double v = 1.0;
      for (int a = 0; a < kActions; ++a) {
        const bool isGreedy = std::find(greedy.begin(), greedy.end(), a) != greedy.end();
        const double p = epsilon / kActions + (isGreedy ? (1.0 - epsilon) / static_cast<double>(greedy.size()) : 0.0);
        v += p * togo[static_cast<std::size_t>(env.step(s, a).next)];
      }
      next[static_cast<std::size_t>(s)] = v;
    }
    togo.swap(next);
  }
  return togo[static_cast<std::size_t>(world.start)];
}

double round1(double x) { return std::round(10.0 * x) / 10.0; }

// spec/claims.md "The textbook's claims": the thresholds and margins of T1-T5 follow from the
// mazes and epsilon 0.1 alone, as registered.
TEST(Families, TheTextbookThresholdsFollowFromTheMazesAndEpsilon) {
  const auto maze = [](const char* name) { return loadMaze(twofacets::test::specPath(std::string("mazes/") + name)); };
  const Maze s1 = maze("shortcut-1.maze"), s2 = maze("shortcut-2.maze"), b2 = maze("blocking-2.maze");
  ASSERT_EQ(shortestPathLength(s1), 16);
  ASSERT_EQ(shortestPathLength(s2), 10);
  const double long16 = expectedEpisodeSteps(b2, b2, 0.1), short10 = expectedEpisodeSteps(s2, s2, 0.1);
  EXPECT_NEAR(long16, 17.92, 0.005);
  EXPECT_NEAR(short10, 11.264, 0.0005);
  EXPECT_NEAR(expectedEpisodeSteps(s1, s1, 0.1), long16, 1e-9);      // the same 16-step geometry
  EXPECT_NEAR(expectedEpisodeSteps(s1, s2, 0.1), long16, 0.01);      // the old policy in the new maze
  const double factor = (long16 / 16 + short10 / 10) / 2;
  const auto spec = readClaimsFile(twofacets::test::specPath("claims.toml"));
  auto claim = [&](const std::string& id) {
    const auto it = std::find_if(spec.claims.begin(), spec.claims.end(), [&](const Claim& c) { return c.id == id; });
    EXPECT_NE(it, spec.claims.end()) << id;
    return it == spec.claims.end() ? Claim{} : *it;
  };
  for (const char* id : {"T3", "T4", "T5"}) EXPECT_EQ(claim(id).threshold, round1(1000 / (13 * factor))) << id;
  EXPECT_EQ(claim("T1").minEffect, round1(0.05 * 2000 / long16));
  EXPECT_EQ(claim("T2").minEffect, round1(0.05 * 3000 / short10));
}

}  // namespace
}  // namespace twofacets::claims
