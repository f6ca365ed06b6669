#include "run/output.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/json_seal.hpp"
#include "io/seal.hpp"
#include "run/identity.hpp"
#include "run/manifest_document.hpp"
#include "io/manifest.hpp"

namespace twofacets {

namespace {

// Appends text to a fixed buffer; a line of epochs.csv is far shorter than kLineMax.
struct LineBuffer {
  static constexpr std::size_t kLineMax = 512;
  char buf[kLineMax];
  char* p = buf;
  void text(std::string_view t) {
    if (t.size() > static_cast<std::size_t>(buf + kLineMax - p)) throw std::length_error("epochs.csv line too long");
    std::memcpy(p, t.data(), t.size());
    p += t.size();
  }
  // std::to_chars, as std::to_string (integers) and formatDouble (doubles) write them.
  template <class T>
  void number(T v) {
    const auto [end, ec] = std::to_chars(p, buf + kLineMax, v);
    if (ec != std::errc()) throw std::length_error("epochs.csv line too long");
    p = end;
  }
  // P6: what an external agent did not report is an empty field (NaN, or a count below 0).
  void optional(double v) {
    if (!std::isnan(v)) number(v);
  }
  void optionalCount(int v) {
    if (v >= 0) number(v);
  }
  void comma() { text(","); }
};

}  // namespace

void requireRowsFit(const SeedRange& seeds, std::uint64_t rowsPerSeed, std::uint64_t minRowBytes, const char* unit,
                    const char* file, const std::string& flag) {
  const std::uint64_t maxRows = kResultsFileLimit / minRowBytes;
  const std::uint64_t n = seeds.count();
  if (rowsPerSeed != 0 && n > maxRows / rowsPerSeed)
    throw InputError(flag + " " + std::to_string(seeds.first) + "-" + std::to_string(seeds.last) + ": " +
                     std::to_string(n) + " seeds x " + std::to_string(rowsPerSeed) + " " + unit + " is more than the " +
                     std::to_string(maxRows) + " rows " + file + " of at most " + std::to_string(kResultsFileLimit) +
                     " bytes can hold");
}

void requireResultsFit(const SeedRange& seeds, int epochs, const std::string& flag) {
  requireRowsFit(seeds, static_cast<std::uint64_t>(std::max(epochs, 0)), 22, "epochs", "an epochs.csv", flag);
}

std::string epochsCsvLines(const Scenario& scenario, const AgentParams& agent, const SeedResult& r,
                           std::span<const double> extras) {
  std::string out;
  out.reserve(r.epochs.size() * 80);
  const std::size_t perEpoch = r.epochs.empty() ? 0 : extras.size() / r.epochs.size();
  for (std::size_t k = 0; k < r.epochs.size(); ++k) {
    const EpochRecord& e = r.epochs[k];
    LineBuffer l;
    l.text(scenario.params.name), l.comma(), l.text(agent.name), l.comma();
    l.number(r.seed), l.comma();
    l.number(e.epoch), l.comma();
    l.text(scenario.phases[static_cast<std::size_t>(e.phase)].name), l.comma();
    l.number(e.steps), l.comma();
    l.text(e.reachedGoal ? "1," : "0,");
    l.optional(e.estimationError), l.comma();
    l.optionalCount(e.detections), l.comma();
    l.optional(e.temperature), l.comma();
    l.optional(e.learningRate);
    out.append(l.buf, l.p);
    for (std::size_t c = 0; c < perEpoch; ++c) {
      LineBuffer x;
      x.comma(), x.optional(extras[k * perEpoch + c]);
      out.append(x.buf, x.p);
    }
    out += '\n';
  }
  return out;
}

namespace {
std::string joinCsv(const std::vector<std::string>& parts, const std::vector<std::string>& extraColumns = {}) {
  std::string header = kEpochsHeader;
  for (const auto& c : extraColumns) header += "," + c;
  std::size_t size = header.size() + 1;
  for (const auto& p : parts) size += p.size();
  std::string out;
  out.reserve(size);
  out += header;
  out += '\n';
  for (const auto& p : parts) out += p;
  return out;
}
}  // namespace

std::string epochsCsv(const Scenario& scenario, const AgentParams& agent,
                      const std::vector<SeedResult>& results) {
  return epochsCsv(scenario, agent, results, {}, {});
}

std::string epochsCsv(const Scenario& scenario, const AgentParams& agent, const std::vector<SeedResult>& results,
                      const std::vector<std::string>& extraColumns, const std::vector<std::vector<double>>& extras) {
  std::vector<std::string> parts;
  parts.reserve(results.size());
  for (std::size_t i = 0; i < results.size(); ++i)
    parts.push_back(epochsCsvLines(scenario, agent, results[i],
                                   i < extras.size() ? std::span<const double>(extras[i]) : std::span<const double>()));
  return joinCsv(parts, extraColumns);
}

std::string runEpochsCsv(const Scenario& scenario, const AgentParams& agent, std::uint64_t rootSeed,
                         SeedRange seeds, int threads, const ProgressFn& progress) {
  const SeedFormatFn lines = [&](const SeedResult& r) { return epochsCsvLines(scenario, agent, r); };
  return joinCsv(runSeedsFormatted(scenario, agent, rootSeed, seeds, threads, lines, progress));
}

nlohmann::ordered_json manifestDocument(const RunConfig& c, SeedRange seeds, int threads,
                                        const std::vector<std::string>& argv) {
  using nlohmann::ordered_json;
  ordered_json j = manifestHead("twofacets");
#if defined(__clang__)
  j["compiler"] = std::string("clang ") + __clang_version__;
#else
  j["compiler"] = std::string("g++ ") + __VERSION__;
#endif
  j["command"] = argv;
  j["scenario"] = c.scenario.name;
  j["agent"] = c.agent.name;
  j["root_seed"] = c.rootSeed;
  j["seeds"] = {{"first", seeds.first}, {"last", seeds.last}, {"count", seeds.count()}};
  j["stream"] = "pcg64 per (root_seed, scenario, agent, seed), src/core/rng.hpp makeStream";
  j["threads"] = threads;
  auto params = [](const Layered& l) {
    ordered_json p, from;
    for (const auto& [k, s] : l.settings.entries()) {
      const auto& v = s.value;
      if (v.is_floating()) p[k] = v.as_floating();
      else if (v.is_integer()) p[k] = v.as_integer();
      else if (v.is_boolean()) p[k] = v.as_boolean();
      else p[k] = formatValue(v);
      from[k] = s.origin;
    }
    return std::pair{p, from};
  };
  auto [ap, af] = params(c.agentLayer);
  auto [sp, sf] = params(c.scenarioLayer);
  j["agent_parameters"] = ap;
  j["scenario_parameters"] = sp;
  j["parameter_origins"] = {{"agent", af}, {"scenario", sf}};
  if (c.external) {  // P6: the agent that played, as a process through the protocol
    const auto& x = *c.external;
    j["external_agent"] = {{"command", x.command},    {"identity", x.identity}, {"file", x.file},
                           {"file_sha256", x.fileSha256}, {"protocol", x.protocol}, {"columns", x.columns}};
  }
  ordered_json files = ordered_json::object();
  for (const auto& f : c.files) files[f] = sha256File(f, kSpecFileLimit);
  j["spec_files_sha256"] = files;
  j["params_sha256"] = runParamsSha256(c);
  return j;
}

nlohmann::ordered_json epochsOutputRecord(std::string_view sealedEpochs, const std::string& origin, SeedRange seeds,
                                          int epochs) {
  const Unsealed u = unsealCsv(sealedEpochs, origin);
  return {{"lines", u.seal.lines},
          {"inputs", u.seal.inputs},
          {"sha256", u.seal.sha256},
          {"seeds", {{"first", seeds.first}, {"last", seeds.last}}},
          {"epochs", epochs}};
}

std::string manifestJson(const RunConfig& c, SeedRange seeds, int threads, const std::vector<std::string>& argv,
                         std::string_view sealedEpochs) {
  auto j = manifestDocument(c, seeds, threads, argv);
  j["outputs"] = {{"epochs.csv", epochsOutputRecord(sealedEpochs, "epochs.csv", seeds, c.scenario.epochs)}};
  return sealJson(std::move(j));
}

}  // namespace twofacets
