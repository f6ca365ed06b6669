#include "tex/provenance.hpp"

#include "io/json_seal.hpp"
#include "run/results_check.hpp"

#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "run/output.hpp"
#include "io/csv_table.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {

namespace {

std::string field(const nlohmann::ordered_json& j, const std::string& key, const std::string& path) {
  if (!j.contains(key)) throw InputError(path + ": no field '" + key + "'");
  const auto& v = j.at(key);
  return v.is_string() ? v.get<std::string>() : v.dump();
}

// The same value in every manifest, or an error naming the first that differs.
void same(std::string& seen, const std::string& value, const std::string& key, const std::string& path) {
  if (seen.empty()) seen = value;
  else if (seen != value)
    throw InputError(path + ": " + key + " '" + value + "' differs from the other runs' '" + seen + "'");
}

}  // namespace

ProvenanceTex provenanceTex(const ProvenanceInput& in) {
  if (in.manifests.empty()) throw InputError("--manifest: at least one manifest.json is needed");
  ProvenanceTex out;
  std::string commit, compiler, version, root, seeds;
  for (const auto& path : in.manifests) {
    const nlohmann::ordered_json j = unsealJson(readFileText(path), path);
    same(commit, field(j, "git_commit", path), "git_commit", path);
    same(compiler, field(j, "compiler", path), "compiler", path);
    same(version, field(j, "version", path), "version", path);
    same(root, field(j, "root_seed", path), "root_seed", path);
    if (!j.contains("seeds") || !j["seeds"].contains("first") || !j["seeds"].contains("last"))
      throw InputError(path + ": no field 'seeds' with first and last");
    const std::string range = j["seeds"]["first"].dump() + "--" + j["seeds"]["last"].dump();
    same(seeds, range + " (" + j["seeds"]["count"].dump() + " seeds)", "seeds", path);
    const std::string epochs = (std::filesystem::path(path).parent_path() / "epochs.csv").string();
    const std::string pair = field(j, "scenario", path) + "/" + field(j, "agent", path);
    (void)readCheckedEpochs(epochs, field(j, "scenario", path), field(j, "agent", path));  // O6: the pair is whole
    out.runs += std::string("\\texttt{") + escape(pair) + "} & " + range + " & \\texttt{" + sha256File(epochs).substr(0, 16) +
                "} \\\\\n";
    std::string command;
    if (!j.contains("command") || !j["command"].is_array()) throw InputError(path + ": no field 'command'");
    for (const auto& word : j["command"]) {
      std::string w = word.get<std::string>();
      if (command.empty()) w = std::filesystem::path(w).filename().string();  // the build folder is local
      command += (command.empty() ? "" : " ") + w;
    }
    out.commands += std::string("\\item \\texttt{") + escape(command) + "}\n";
  }
  out.defs += define("prov", "commit", escape(commit));
  out.defs += define("prov", "commitshort", escape(commit.substr(0, 12)));
  out.defs += define("prov", "compiler", escape(compiler));
  out.defs += define("prov", "version", escape(version));
  out.defs += define("prov", "rootseed", escape(root));
  out.defs += define("prov", "seeds", seeds);
  out.defs += define("prov", "runs", std::to_string(in.manifests.size()));
  out.defs += define("prov", "command", std::string("\\texttt{") + escape(in.command) + "}");
  out.defs += define("prov", "date", escape(in.date));
  for (const auto& v : in.values) {
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--value " + v + ": expected NAME=value");
    out.defs += define("make", v.substr(0, eq), escape(v.substr(eq + 1)));
  }
  std::istringstream lines(in.versionsText);
  std::string line;
  while (std::getline(lines, line)) {
    const auto space = line.find(' ');
    if (line.empty() || space == std::string::npos) continue;
    out.versions += std::string("\\texttt{") + escape(line.substr(0, space)) + "} & " + escape(line.substr(space + 1)) + " \\\\\n";
  }
  return out;
}

}  // namespace twofacets::tex
