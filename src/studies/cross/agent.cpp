#include "studies/cross/agent.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "agent/command.hpp"
#include "agent/session.hpp"
#include "claims/claims_file.hpp"
#include "claims/evaluate.hpp"
#include "claims/report.hpp"
#include "claims/root_seed.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/latex.hpp"
#include "io/staged_files.hpp"
#include "run/identity.hpp"
#include "run/manifest_document.hpp"
#include "run/output.hpp"
#include "run/results_check.hpp"
#include "run/run_folder.hpp"
#include "run/runner.hpp"
#include "run/steps_output.hpp"
#include "studies/entry.hpp"

namespace twofacets::study {

namespace fs = std::filesystem;

namespace {
constexpr const char* kAgentCmd = "--agent-cmd";
constexpr const char* kCrossFamily = "cross";
}  // namespace

std::vector<StudyOption> crossAgentOptions() {
  using K = StudyOption::Kind;
  return {
      {kAgentCmd,
       "An external agent (docs/agent-protocol.md) in the place of RBE, DAE and RB-DAE instead of the plan's learners; "
       "its runs go to RESULTS/<scenario>/<name>/ (reused when present), on the paper agents' seeds",
       K::kValue, ""},
      {"--agent-file", "With --agent-cmd: the file whose SHA-256 the manifests record", K::kValue, kAgentCmd},
      {"--agent-name", "With --agent-cmd: the agent's name (default: the agent file's stem)", K::kValue, kAgentCmd},
      {"--agent-timeout", "With --agent-cmd: seconds the agent may take for one answer (default 30)", K::kValue,
       kAgentCmd},
      {"--set",
       "With --agent-cmd: a scenario parameter key=value for the agent's runs, as the paper agents were run with; "
       "repeatable",
       K::kList, kAgentCmd},
      {"--seeds", "With --agent-cmd: the seeds A-B, which must be the paper agents' (default: theirs)", K::kValue,
       kAgentCmd},
      {"--agent-replace", "With --agent-cmd: play the agent again where its results are present", K::kSwitch,
       kAgentCmd},
  };
}

bool crossWithAgent(const RunFlags& f) { return f.options.count(kAgentCmd) > 0; }

claims::ClaimsFile agentCrossClaims(const claims::ClaimsFile& paper, const CrossPlan& plan, const std::string& name) {
  CrossPlan one = plan;
  one.learners = {name};
  // Derived from the paper's claims for an agent they never named: exploratory.
  return claims::asExploratory(crossClaims(paper, one), kCrossFamily);
}

namespace {

// What a run's rows depend on besides its agent, as its manifest records it (run/output.cpp).
struct RunBasis {
  std::string manifest;  // where it was read, for messages
  nlohmann::ordered_json rootSeed, scenarioParameters;
  SeedRange seeds;
};

RunBasis basisOf(const nlohmann::ordered_json& m, const std::string& where) {
  for (const char* key : {"root_seed", "scenario_parameters", "seeds"})
    if (!m.contains(key)) throw InputError(where + ": no '" + key + "' (not a run's manifest)");
  const auto& s = m["seeds"];
  if (!s.contains("first") || !s.contains("last") || !s["first"].is_number_unsigned() || !s["last"].is_number_unsigned())
    throw InputError(where + ": 'seeds' is not {first, last}");
  return {where, m["root_seed"], m["scenario_parameters"],
          SeedRange{s["first"].get<std::uint64_t>(), s["last"].get<std::uint64_t>()}};
}

std::string seedText(SeedRange s) { return std::to_string(s.first) + "-" + std::to_string(s.last); }

// The first key whose values differ, "key: A here, B there"; "" if the two are equal.
std::string firstDifference(const nlohmann::ordered_json& a, const nlohmann::ordered_json& b) {
  for (const auto& [k, v] : a.items())
    if (!b.contains(k)) return k + ": " + v.dump() + " here, absent there";
    else if (b[k] != v) return k + ": " + v.dump() + " here, " + b[k].dump() + " there";
  for (const auto& [k, v] : b.items())
    if (!a.contains(k)) return k + ": absent here, " + v.dump() + " there";
  return "";
}

struct PlannedRun {
  std::string scenario, folder;
  agent::ExternalRunConfig run;
  SeedRange seeds;
  bool reuse = false;
};

// Whether `folder` already holds this run's epochs.csv: intact, with its manifest, the same
// parameters and seeds. Anything else there is left to checkRunFolder (refused unless replace).
bool holdsThisRun(const std::string& folder, const PlannedRun& p, const std::string& name) {
  const std::string epochs = (fs::path(folder) / "epochs.csv").string();
  std::error_code ec;
  if (p.run.config.scenario.timeBudget() || !fs::is_regular_file(epochs, ec)) return false;
  try {
    const CheckedEpochs c = readCheckedEpochs(epochs, p.scenario, name);
    return c.paramsSha256 == runParamsSha256(p.run.config) && c.seeds.first == p.seeds.first &&
           c.seeds.last == p.seeds.last;
  } catch (const InputError&) {
    return false;
  }
}

std::string optionOr(const RunFlags& f, const std::string& flag, const std::string& otherwise = "") {
  const auto i = f.options.find(flag);
  return i == f.options.end() ? otherwise : i->second;
}

double secondsOf(const std::string& text, const std::string& flag) {
  double v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw InputError(flag + " " + text + ": expected a number of seconds");
  return v;
}

}  // namespace

std::vector<CrossAgentRun> runCrossAgent(const std::string& specDir, const std::string& resultsDir,
                                         const claims::ClaimsFile& swapped, const std::string& name,
                                         const CrossAgentOptions& o, const std::vector<std::string>& argv) {
  // The paper agents each scenario's substituted claims read, in the claims' order.
  std::vector<std::string> scenarios;
  std::map<std::string, std::vector<std::string>> paperAgents;
  for (const auto& c : swapped.claims) {
    if (std::find(scenarios.begin(), scenarios.end(), c.scenario) == scenarios.end()) scenarios.push_back(c.scenario);
    auto& agents = paperAgents[c.scenario];
    for (const auto& a : c.agents)
      if (a != name && std::find(agents.begin(), agents.end(), a) == agents.end()) agents.push_back(a);
    // A claim naming only the substituted agent still needs the one it replaced, for the basis.
    const std::string from = c.id.substr(c.id.find(':') + 1, c.id.find('=') - c.id.find(':') - 1);
    if (std::find(agents.begin(), agents.end(), from) == agents.end()) agents.push_back(from);
  }
  std::vector<PlannedRun> planned;
  for (const auto& s : scenarios) {
    std::optional<RunBasis> basis;
    for (const auto& a : paperAgents[s]) {
      const std::string path = resultsDir + "/" + s + "/" + a + "/manifest.json";
      const auto text = readFileIfPresent(path, kSpecFileLimit);
      if (!text)
        throw InputError(path + ": cannot open file (the run of " + a + " on " + s +
                         " that the substituted claims compare with; run the paper's agents first)");
      RunBasis b = basisOf(unsealJson(*text, path), path);
      if (!basis) {
        basis = std::move(b);
        continue;
      }
      if (b.seeds.first != basis->seeds.first || b.seeds.last != basis->seeds.last)
        throw InputError(path + ": seeds " + seedText(b.seeds) + ", but " + basis->manifest + " has " +
                         seedText(basis->seeds) + " (the substituted claims pair them seed by seed)");
      if (const std::string d = firstDifference(b.scenarioParameters, basis->scenarioParameters); !d.empty())
        throw InputError(path + ": scenario parameters differ from " + basis->manifest + "'s (" + d + ")");
      if (b.rootSeed != basis->rootSeed) throw InputError(path + ": root seed differs from " + basis->manifest + "'s");
    }
    PlannedRun p{s, resultsDir + "/" + s + "/" + name, agent::resolveExternalRun(specDir, s, o.agent, o.sets),
                 basis->seeds};
    if (p.run.config.agent.name != name)
      throw std::logic_error("cross --agent-cmd: the run's agent name is not the claims'");
    if (!o.seeds.empty()) {
      const SeedRange asked = parseSeedRange(o.seeds, "--seeds");
      if (asked.first != p.seeds.first || asked.last != p.seeds.last)
        throw InputError("--seeds " + o.seeds + ": the paper agents' runs in " + resultsDir + " have seeds " +
                         seedText(p.seeds) + " (" + basis->manifest + "), and the substituted claims pair the "
                         "external agent's seeds with theirs: give those seeds, or a results folder run with these");
    }
    const auto mine = manifestDocument(p.run.config, p.seeds, 1, {});
    if (const std::string d = firstDifference(mine["scenario_parameters"], basis->scenarioParameters); !d.empty())
      throw InputError("--agent-cmd on " + s + ": the external agent's scenario parameters differ from those of " +
                       basis->manifest + " (" + d + "); give the --set the paper agents were run with");
    if (mine["root_seed"] != basis->rootSeed)
      throw InputError("--agent-cmd on " + s + ": spec/run.toml's root seed differs from that of " + basis->manifest);
    if (p.run.config.scenario.timeBudget()) requireStepsFit(p.seeds, p.run.config.scenario.budgetSteps, "--seeds");
    else requireResultsFit(p.seeds, p.run.config.scenario.epochs, "--seeds");
    p.reuse = !o.replace && holdsThisRun(p.folder, p, name);
    if (std::error_code ec; !p.reuse && fs::exists(p.folder, ec))
      prepareRunFolder(p.folder, o.replace, "cross --agent-cmd: results of " + name + " on " + s + " in");
    planned.push_back(std::move(p));
  }
  // Only once every scenario passed: the new folders.
  for (const auto& p : planned)
    if (!p.reuse) fs::create_directories(p.folder);
  std::vector<CrossAgentRun> out;
  for (auto& p : planned) {
    if (!p.reuse) {
      const Scenario scenario = buildScenario(p.run.config.scenario);
      const std::string logs = (fs::path(p.folder) / "agent-logs").string();
      const auto results = agent::runExternalSeeds(scenario, p.run, o.agent.session, logs, p.seeds, o.threads);
      auto files = agent::externalRunFiles(scenario, p.run, results, p.seeds, o.threads, argv);
      writeRunFolder(p.folder, true, "cross --agent-cmd", files.dataName, std::move(files.data),
                     std::move(files.manifest));
    }
    out.push_back({p.scenario, p.folder, p.seeds, p.reuse});
  }
  return out;
}

void runCrossWithAgent(const RunFlags& f, const CrossPlan& plan, const std::string& specDir) {
  CrossAgentOptions o;
  o.agent.command = f.options.at(kAgentCmd);
  o.agent.agentFile = optionOr(f, "--agent-file");
  o.agent.name = optionOr(f, "--agent-name");
  o.agent.session.timeout = agent::agentTimeout(secondsOf(optionOr(f, "--agent-timeout", "30"), "--agent-timeout"));
  if (const auto sets = f.lists.find("--set"); sets != f.lists.end()) o.sets = sets->second;
  o.seeds = optionOr(f, "--seeds");
  o.threads = f.threads;
  o.replace = f.options.count("--agent-replace") > 0;
  const std::string name =
      !o.agent.name.empty()
          ? o.agent.name
          : agent::defaultAgentName(agent::resolveAgentCommand(o.agent.command, o.agent.agentFile, kAgentCmd, "--agent-file"));
  const claims::ClaimsFile swapped = agentCrossClaims(claims::readClaimsFile(claimsFileOf(f)), plan, name);
  // The paper agents' verdicts, when the main job's claims are there: read before any work, so
  // that a bad file fails fast.
  std::optional<twofacets::CsvTable> paper;
  const std::string paperPath = f.results + "/claims.csv";
  if (std::error_code ec; fs::exists(paperPath, ec)) paper = readCsvTable(paperPath);
  const auto runs = runCrossAgent(specDir, f.results, swapped, name, o, f.argv);
  for (const auto& r : runs)
    std::fprintf(stderr, "cross: %s on %s, seeds %llu-%llu: %s\n", name.c_str(), r.scenario.c_str(),
                 static_cast<unsigned long long>(r.seeds.first), static_cast<unsigned long long>(r.seeds.last),
                 (r.reused ? "reused " + r.folder : "played into " + r.folder).c_str());
  claims::EvaluateOptions options;
  options.rootSeed = claims::readRootSeed(specDir);
  options.powerReplicates = f.powerReplicates;
  options.threads = f.threads;
  options.mde = false;  // exploratory: the power at the stated alternative is enough
  const auto ev = claims::evaluateClaims(swapped, f.results, options);
  writeFiles(f.out, {{"cross.csv", claims::claimsCsv(ev)}, {"cross.json", claims::claimsJson(ev)}});
  // The verdicts beside the paper agent's, one line a claim.
  const twofacets::CsvTable cross = readCsvTable(f.out + "/cross.csv");
  std::map<std::string, std::size_t> paperRow;
  if (paper)
    for (std::size_t i = 0; i < paper->rows.size(); ++i) paperRow[paper->text(i, "claim")] = i;
  for (std::size_t i = 0; i < cross.rows.size(); ++i) {
    const std::string id = cross.text(i, "claim");
    std::string line = id + "\t" + name + ": " + cross.text(i, "verdict") + " (effect " + cross.text(i, "effect") + ")";
    if (const auto p = paperRow.find(id.substr(0, id.find(':'))); p != paperRow.end())
      line += "\tpaper's agent: " + paper->text(p->second, "verdict") + " (effect " + paper->text(p->second, "effect") + ")";
    std::printf("%s\n", line.c_str());
  }
}

std::string externalAgentOf(const CrossPlan& plan, const twofacets::CsvTable& cross) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < cross.rows.size(); ++i) {
    const std::string id = cross.text(i, "claim");
    const auto eq = id.find('=');
    if (eq == std::string::npos) throw InputError(cross.where(i) + ": claim '" + id + "' is not a substituted claim's id (C:agent=name)");
    names.insert(id.substr(eq + 1));
  }
  if (names == std::set<std::string>(plan.learners.begin(), plan.learners.end())) return "";
  if (names.size() == 1 && std::find(plan.learners.begin(), plan.learners.end(), *names.begin()) == plan.learners.end())
    return *names.begin();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(cross.path + ": substitutes " + list + ": neither the learners of " + plan.file +
                   " nor one external agent (`cross run --agent-cmd`)");
}

std::string agentCrossTableTex(const std::string& name, const twofacets::CsvTable& paper,
                               const twofacets::CsvTable& cross) {
  std::map<std::string, std::size_t> paperRow;
  for (std::size_t i = 0; i < paper.rows.size(); ++i) paperRow[paper.text(i, "claim")] = i;
  auto verdict = [](const twofacets::CsvTable& t, std::size_t row) {
    std::string v = t.text(row, "verdict");
    std::replace(v.begin(), v.end(), '_', ' ');
    // A claim that is not estimable has no effect (a blank cell).
    const std::string effect = t.text(row, "effect").empty() ? "--" : tex::number(t.number(row, "effect"), 2);
    return (v == "reproduced" ? "\\textbf{reproduced}" : tex::escape(v)) + " " + effect;
  };
  std::map<std::string, int> counts;
  for (std::size_t i = 0; i < cross.rows.size(); ++i) ++counts[cross.text(i, "verdict")];
  std::string s = "% generated by twofacets cross tex from " + paper.path + " and " + cross.path + "\n";
  s += "Of the " + std::to_string(cross.rows.size()) + " claims with \\texttt{" + tex::escape(name) +
       "} in the place of RBE, DAE or RB-DAE:";
  bool first = true;
  for (const auto& [v, n] : counts) {
    std::string label = v;
    std::replace(label.begin(), label.end(), '_', ' ');
    s += std::string(first ? " " : ", ") + std::to_string(n) + " " + tex::escape(label);
    first = false;
  }
  s += ".\n\n\\begin{longtable}{llrrp{0.42\\textwidth}}\n\\toprule\n";
  s += "claim & replaces & paper's agent & \\texttt{" + tex::escape(name) + "} & statement \\\\\n\\midrule\n\\endhead\n";
  for (std::size_t i = 0; i < cross.rows.size(); ++i) {
    const std::string id = cross.text(i, "claim");
    const auto colon = id.find(':'), eq = id.find('=');
    if (colon == std::string::npos || eq == std::string::npos || eq < colon)
      throw InputError(cross.where(i) + ": claim '" + id + "' is not a substituted claim's id (C:agent=name)");
    const std::string claim = id.substr(0, colon), from = id.substr(colon + 1, eq - colon - 1);
    const auto p = paperRow.find(claim);
    if (p == paperRow.end()) throw InputError(paper.path + ": no row for claim " + claim + " (named by " + cross.path + ")");
    std::string statement = cross.text(i, "statement");
    if (const auto close = statement.find("] "); statement.starts_with("[") && close != std::string::npos)
      statement = statement.substr(close + 2);
    s += tex::escape(claim) + " & \\texttt{" + tex::escape(from) + "} & " + verdict(paper, p->second) + " & " +
         verdict(cross, i) + " & " + tex::escape(statement) + " \\\\\n";
  }
  s += "\\bottomrule\n\\caption{The paper's claims with \\texttt{" + tex::escape(name) +
       "} in the place of the agent each names (exploratory family \\texttt{cross}, Holm over it alone): the "
       "verdict of the paper's agent (pre-registered family) and of the substituted agent, each with its effect in "
       "the claim's units.}\n\\label{tab:card-claims}\n\\end{longtable}\n";
  return s;
}

}  // namespace twofacets::study
