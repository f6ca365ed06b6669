#include "run/results_check.hpp"

#include <filesystem>
#include <limits>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/json_seal.hpp"
#include "core/seal.hpp"

namespace twofacets {

std::string manifestPathOf(const std::string& epochsPath) {
  return (std::filesystem::path(epochsPath).parent_path() / "manifest.json").string();
}

CheckedEpochs readCheckedEpochs(const std::string& epochsPath, const std::string& scenario, const std::string& agent) {
  CheckedEpochs c;
  auto text = readFileIfPresent(epochsPath);
  if (!text) throw InputError(epochsPath + ": cannot open file (results of scenario " + scenario + ", agent " + agent + ")");
  c.text = std::move(*text);
  const Unsealed u = unsealCsv(c.text, epochsPath);
  c.bodySize = u.body.size();

  const std::string mpath = manifestPathOf(epochsPath);
  const auto mtext = readFileIfPresent(mpath);
  if (!mtext) throw InputError(mpath + ": missing: every epochs.csv needs the manifest.json that `run` or `merge` wrote beside it");
  const auto m = unsealJson(*mtext, mpath);
  auto fail = [&](const std::string& why) { throw InputError(mpath + ": " + why); };
  try {
    if (m.at("scenario").get<std::string>() != scenario || m.at("agent").get<std::string>() != agent)
      fail("the manifest of " + m.at("scenario").get<std::string>() + "/" + m.at("agent").get<std::string>() +
           ", not of " + scenario + "/" + agent);
    if (!m.contains("outputs") || !m.at("outputs").contains("epochs.csv"))
      fail("records no epochs.csv (a sweep folder that was not merged since its last sweep?)");
    const auto& r = m.at("outputs").at("epochs.csv");
    if (r.at("lines").get<std::uint64_t>() != u.seal.lines || r.at("inputs").get<std::string>() != u.seal.inputs ||
        r.at("sha256").get<std::string>() != u.seal.sha256)
      fail("does not match " + epochsPath + " (the epochs.csv it records has another seal: replaced or mixed)");
    if (m.at("params_sha256").get<std::string>() != u.seal.inputs)
      fail("its parameters are not those " + epochsPath + " was made with");
    c.paramsSha256 = u.seal.inputs;
    c.seeds = {r.at("seeds").at("first").get<std::uint64_t>(), r.at("seeds").at("last").get<std::uint64_t>()};
    const auto epochs = r.at("epochs").get<std::int64_t>();
    if (c.seeds.first > c.seeds.last || epochs < 1 || epochs > std::numeric_limits<int>::max())
      fail("the seeds or epochs it records are out of range");
    c.epochs = static_cast<int>(epochs);
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("not a run's or merge's manifest (") + e.what() + ")");
  }
  return c;
}

}  // namespace twofacets
