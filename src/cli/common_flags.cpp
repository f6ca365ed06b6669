#include "cli/common_flags.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <thread>

#include "claims/claims_file.hpp"
#include "claims/root_seed.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "io/files.hpp"

namespace twofacets::cli {

void addSpecFlag(CLI::App* cmd, std::string& spec, const char* help) { cmd->add_option("--spec", spec, help); }

std::string specDir(const std::string& specFlag) { return specFlag.empty() ? defaultSpecDir() : specFlag; }

void addClaimsFlag(CLI::App* cmd, std::string& claims, const char* help) { cmd->add_option("--claims", claims, help); }

std::string claimsPath(const std::string& claimsFlag, const std::string& specDir) {
  return claimsFlag.empty() ? specDir + "/claims.toml" : claimsFlag;
}

void addResultsFlag(CLI::App* cmd, std::string& results) {
  cmd->add_option("--results", results, "Results folder holding <scenario>/<agent>/epochs.csv")->required();
}

void addThreadsFlag(CLI::App* cmd, int& threads, const std::string& help) {
  addNumberOption(cmd, "--threads", threads, help)->capture_default_str();
}

std::string threadsOver(const std::string& what) {
  return "Worker threads over " + what + ", 0 to " + std::to_string(kMaxThreads) +
         " (0: all cores); results do not depend on it";
}

int resolveThreads(int threads, const std::string& flag) {
  if (threads < 0 || threads > kMaxThreads)
    throw InputError(flag + " " + std::to_string(threads) + ": must be from 0 to " + std::to_string(kMaxThreads) +
                     " (0: all cores)");
  if (threads == 0)
    return static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, static_cast<unsigned>(kMaxThreads)));
  return threads;
}

namespace {

// A value as a message quotes it (main.cpp escapes any control byte in it).
std::string shown(const std::string& s) { return "'" + s.substr(0, 40) + (s.size() > 40 ? "...'" : "'"); }

}  // namespace

CLI::Validator wholeNumberCheck(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        long long v = 0;
        const char* last = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), last, v);
        const std::string range = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
        if (text.empty() || p != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
          return "expected " + range + ", got " + shown(text);
        if (ec == std::errc::result_out_of_range || v < lo || v > hi) return shown(text) + " does not fit: expected " + range;
        text = std::to_string(v);  // no leading zeros: CLI11 would read them as octal
        return "";
      },
      "");
}

CLI::Validator unsignedNumberCheck(unsigned long long hi) {
  return CLI::Validator(
      [hi](std::string& text) -> std::string {
        unsigned long long v = 0;
        const char* last = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), last, v);
        const std::string range = "a whole number from 0 to " + std::to_string(hi);
        // from_chars takes no sign for an unsigned type, so "-1" ends here, not as 2^64 - 1.
        if (text.empty() || p != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
          return "expected " + range + ", got " + shown(text);
        if (ec == std::errc::result_out_of_range || v > hi) return shown(text) + " does not fit: expected " + range;
        text = std::to_string(v);
        return "";
      },
      "");
}

CLI::Validator finiteNumberCheck() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        const char* last = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), last, v);
        if (text.empty() || p != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
          return "expected a number, got " + shown(text);
        if (ec == std::errc::result_out_of_range)
          return shown(text) + " is too large or too small for a double";
        if (!std::isfinite(v)) return "expected a finite number, got " + shown(text);
        // Hexadecimal, which CLI11's strtold reads exactly: a decimal could round twice.
        char buf[64];
        const auto r = std::to_chars(buf, buf + sizeof buf, std::fabs(v), std::chars_format::hex);
        text = std::string(std::signbit(v) ? "-0x" : "0x") + std::string(buf, r.ptr);
        return "";
      },
      "");
}

CLI::Option* withNumberCheck(CLI::Option* option, const CLI::Validator& check) { return option->transform(check); }

void refuseEmptyValues(CLI::App& app) {
  const CLI::Validator nonEmpty([](std::string& text) { return text.empty() ? "an empty value is not allowed" : ""; },
                                "");
  for (CLI::Option* opt : app.get_options())
    if (opt->get_type_size_max() > 0) opt->check(nonEmpty);
  for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) refuseEmptyValues(*sub);
}

void addPowerReplicatesFlag(CLI::App* cmd, std::size_t& replicates) {
  addNumberOption(cmd, "--power-replicates", replicates, "Simulated experiments per claim for the power estimate")
      ->capture_default_str();
}

void requireAtLeastOne(std::size_t value, const std::string& flag) {
  if (value < 1) throw InputError(flag + ": must be >= 1");
}

void createParentFolder(const std::string& file, const std::string& flag) {
  const auto parent = std::filesystem::path(file).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec || !std::filesystem::is_directory(parent))
    throw InputError(flag + " " + file + ": cannot create the folder " + parent.string());
}

void addResultsFlags(CLI::App* cmd, ResultsFlags& f, const char* outHelp, bool withClaims) {
  addResultsFlag(cmd, f.results);
  if (withClaims) addClaimsFlag(cmd, f.claims);
  cmd->add_option("--out", f.out, outHelp)->required();
  addSpecFlag(cmd, f.spec, kRootSeedSpecHelp);
  addExpectedSetsFlag(cmd, f);
}

void addExpectedSetsFlag(CLI::App* cmd, ResultsFlags& f) {
  auto* set = cmd->add_option("--set", f.sets,
                              "The override key=value every pair read was run with (repeatable); a pair run otherwise "
                              "is refused (spec/algorithms.md O6a)");
  cmd->add_flag("--any-run", f.anyRun,
                "Read results whatever parameters and root seed made them (hand-made or synthetic results, which no "
                "preset of --spec made); only their integrity is checked")
      ->excludes(set);
}

ResultsInputs resolveResultsFlags(const ResultsFlags& f, std::size_t count, const std::string& countFlag,
                                  bool withClaims) {
  ResultsInputs in;
  in.threads = resolveThreads(f.threads, "--threads");
  requireAtLeastOne(count, countFlag);
  in.spec = specDir(f.spec);
  if (withClaims) in.claims = claims::readClaimsFile(claimsPath(f.claims, in.spec));
  in.rootSeed = claims::readRootSeed(in.spec);
  if (!f.anyRun) in.expected = {in.spec, f.sets};
  return in;
}

std::vector<std::string> withoutShardFlag(const std::vector<std::string>& argv) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] == "--shard") ++i;
    else if (argv[i].rfind("--shard=", 0) != 0) out.push_back(argv[i]);
  }
  return out;
}

}  // namespace twofacets::cli
