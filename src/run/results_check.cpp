#include "run/results_check.hpp"

#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "run/identity.hpp"
#include "run/manifest_document.hpp"

namespace twofacets {
namespace {

std::string shown(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "(absent)";
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// O6a: the first difference between what the manifest records and the run the reader expects.
// An external agent's run (P6) is expected with the scenario, root seed and discount the
// reader's spec and --set resolve, as `run --agent-cmd` resolves them, and with the program the
// manifest records: a reader cannot know the agent's file, but the rest of the run it can.
RunConfig expectedConfig(const nlohmann::ordered_json& m, const std::string& scenario, const std::string& agent,
                         const ExpectedRuns& expected) {
  if (!m.contains("external_agent")) return resolveRun(expected.specDir, scenario, agent, expected.sets);
  RunConfig c = resolveRunWith(expected.specDir, scenario, baseAgentLayer(expected.specDir, agent), expected.sets);
  c.agentLayer.settings = c.agentLayer.settings.only({"learning.gamma"});
  const auto& x = m.at("external_agent");
  c.external = ExternalAgentInfo{x.value("command", std::string()), x.value("identity", std::string()),
                                 x.value("file", std::string()), x.value("file_sha256", std::string()),
                                 x.value("protocol", 0)};
  return c;
}

void requireExpectedRun(const std::string& path, const nlohmann::ordered_json& m, const std::string& scenario,
                        const std::string& agent, const ExpectedRuns& expected) {
  const RunConfig want = expectedConfig(m, scenario, agent, expected);
  const std::string wantSha = runParamsSha256(want);
  if (m.at("params_sha256").get<std::string>() == wantSha) return;
  const auto doc = manifestDocument(want, SeedRange{0, 0}, 1, {});
  std::string diff;
  if (m.value("root_seed", nlohmann::ordered_json()) != doc.at("root_seed")) {
    diff = "root seed " + shown(m.value("root_seed", nlohmann::ordered_json())) + ", expected " + shown(doc.at("root_seed"));
  } else {
    for (const char* section : {"agent_parameters", "scenario_parameters"}) {
      const nlohmann::ordered_json got = m.value(section, nlohmann::ordered_json::object());
      const nlohmann::ordered_json& exp = doc.at(section);
      std::vector<std::string> keys;
      for (const auto& [k, v] : exp.items()) keys.push_back(k);
      for (const auto& [k, v] : got.items())
        if (!exp.contains(k)) keys.push_back(k);
      for (const auto& k : keys) {
        const nlohmann::ordered_json g = got.value(k, nlohmann::ordered_json()), e = exp.value(k, nlohmann::ordered_json());
        if (g != e) {
          diff = k + "=" + shown(g) + ", expected " + shown(e);
          break;
        }
      }
      if (!diff.empty()) break;
    }
  }
  // The same values from other files: a maze's content, or an external agent's program.
  if (diff.empty()) diff = "other inputs (params_sha256 " + m.at("params_sha256").get<std::string>() + ", expected " + wantSha + ")";
  std::string sets;
  for (const auto& s : expected.sets) sets += " --set " + s;
  throw InputError(path + ": made with " + diff + " (expected the " + scenario + "/" + agent + " of " +
                   expected.specDir + sets + ", spec/algorithms.md O6a)");
}

}  // namespace

std::string manifestPathOf(const std::string& epochsPath) {
  return (std::filesystem::path(epochsPath).parent_path() / "manifest.json").string();
}

RecordedResults checkRecordedResults(const std::string& path, const Seal& seal, const ResultsKind& kind,
                                     const std::string& scenario, const std::string& agent,
                                     const ExpectedRuns& expected) {
  const std::string mpath = manifestPathOf(path);
  // A run commits into the pair's folder, a merge into the results folder above it (O8).
  const std::filesystem::path pair = std::filesystem::path(path).parent_path();
  requireNoInterruptedCommit(pair.string());
  if (pair.has_parent_path()) requireNoInterruptedCommit(pair.parent_path().string());
  const auto mtext = readFileIfPresent(mpath);
  if (!mtext)
    throw InputError(mpath + ": missing: every " + kind.file + " needs the manifest.json that " + kind.writers +
                     " wrote beside it");
  const auto m = unsealJson(*mtext, mpath);
  auto fail = [&](const std::string& why) { throw InputError(mpath + ": " + why); };
  RecordedResults out;
  try {
    if (m.at("scenario").get<std::string>() != scenario || m.at("agent").get<std::string>() != agent)
      fail("the manifest of " + m.at("scenario").get<std::string>() + "/" + m.at("agent").get<std::string>() +
           ", not of " + scenario + "/" + agent);
    if (!m.contains("outputs") || !m.at("outputs").contains(kind.file))
      fail(std::string("records no ") + kind.file + " (" + kind.noRecordHint + ")");
    const auto& r = m.at("outputs").at(kind.file);
    if (r.at("lines").get<std::uint64_t>() != seal.lines || r.at("inputs").get<std::string>() != seal.inputs ||
        r.at("sha256").get<std::string>() != seal.sha256)
      fail("does not match " + path + " (the " + kind.file + " it records has another seal: replaced or mixed)");
    if (m.at("params_sha256").get<std::string>() != seal.inputs)
      fail("its parameters are not those " + path + " was made with");
    if (!expected.empty()) requireExpectedRun(path, m, scenario, agent, expected);
    out.paramsSha256 = seal.inputs;
    out.seeds = {r.at("seeds").at("first").get<std::uint64_t>(), r.at("seeds").at("last").get<std::uint64_t>()};
    out.count = r.at(kind.countKey).get<std::int64_t>();
    if (out.seeds.first > out.seeds.last || out.count < 1)
      fail(std::string("the seeds or ") + kind.countKey + " it records are out of range");
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("not ") + kind.manifestKind + " manifest (" + e.what() + ")");
  }
  return out;
}

CheckedEpochs readCheckedEpochs(const std::string& epochsPath, const std::string& scenario, const std::string& agent,
                                const ExpectedRuns& expected) {
  CheckedEpochs c;
  auto text = readFileIfPresent(epochsPath);
  if (!text) throw InputError(epochsPath + ": cannot open file (results of scenario " + scenario + ", agent " + agent + ")");
  c.text = std::move(*text);
  const Unsealed u = unsealCsv(c.text, epochsPath);
  c.bodySize = u.body.size();

  const RecordedResults r = checkRecordedResults(epochsPath, u.seal, kEpochsKind, scenario, agent, expected);
  if (r.count > std::numeric_limits<int>::max())
    throw InputError(manifestPathOf(epochsPath) + ": the seeds or epochs it records are out of range");
  c.seeds = r.seeds;
  c.epochs = static_cast<int>(r.count);
  c.paramsSha256 = r.paramsSha256;
  return c;
}

}  // namespace twofacets
