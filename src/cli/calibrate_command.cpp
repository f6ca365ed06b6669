#include <charconv>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "io/number.hpp"
#include "detect/calibration.hpp"

namespace twofacets::cli {

namespace {
struct CalibrateOptions {
  std::vector<double> alphas;
  int window = 0;
  std::int64_t trials = 0;
  std::string seed = "0";
  std::vector<std::string> variants{"calibrated"};
  std::string out;
  int memory = 0;
  std::vector<double> sds;
};
}  // namespace

Action addCalibrate(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand(
      "calibrate", "Measure the change detector's false-positive rate on stationary Gaussian streams; write CSV");
  withNumberCheck(cmd->add_option("--alpha", o->alphas, "Test levels, each in (0, 1); one row per variant and level"),
                  finiteNumberCheck())
      ->required()
      ->allow_extra_args();
  addNumberOption(cmd, "--window", o->window, "Window length k, 1 to 64")->required();
  addNumberOption(cmd, "--trials", o->trials, "Number of streams (one test each)")->required();
  cmd->add_option("--seed", o->seed, "Seed of the trial stream, a whole number >= 0")->capture_default_str();
  cmd->add_option("--variant", o->variants, "calibrated (t test of window vs memory) or as-printed (Fig. 7); several allowed")
      ->capture_default_str()
      ->allow_extra_args();
  withNumberCheck(cmd->add_option("--sd", o->sds,
                                  "Fix every stream's sd at each value given, one row per variant, level and sd "
                                  "(default: sd log-uniform in [0.01, 100))"),
                  finiteNumberCheck())
      ->allow_extra_args();
  cmd->add_option("--out", o->out, "Output CSV (sealed, written atomically; default: standard output)");
  // Given or not, not a sentinel value: --memory 0 is refused like any other bad length.
  const CLI::Option* memory =
      addNumberOption(cmd, "--memory", o->memory, "Memory length m, 1 to 1024 (default: detector.memory of spec/agents)");
  return [o, memory]() -> int {
    CalibrationParams p;
    p.window = o->window;
    p.trials = o->trials;
    const char* first = o->seed.data();
    const char* last = first + o->seed.size();
    const auto [end, ec] = std::from_chars(first, last, p.seed);
    if (o->seed.empty() || ec != std::errc() || end != last)
      throw InputError("--seed " + o->seed + ": expected a whole number from 0 to 18446744073709551615");
    if (memory->count() > 0) {
      p.memory = o->memory;
    } else {
      const Layered dae = loadAgentSettings(defaultSpecDir(), "dae", "--memory");
      p.memory = agentFromSettings(dae.name, dae.settings).detector.memory;
    }
    std::vector<CalibrationParams> cells;
    for (const auto& v : o->variants) {
      try {
        p.variant = parseDetectorTest(v);
      } catch (const std::invalid_argument& e) {
        throw InputError("--variant " + v + ": " + e.what());
      }
      for (double a : o->alphas) {
        p.alpha = a;
        std::vector<std::optional<double>> sds;
        for (double sd : o->sds) sds.emplace_back(sd);
        if (sds.empty()) sds.emplace_back(std::nullopt);
        for (const auto& sd : sds) {
          p.sd = sd;
          validate(p);  // every cell is refused before any is computed
          cells.push_back(p);
        }
      }
    }
    std::string body = std::string(kCalibrationHeader) + "\n";
    InputsHash inputs;
    inputs.add("format", "twofacets calibrate v2");  // v2: sd_low, sd_high
    for (const auto& c : cells) {
      const std::string csv = calibrationCsv(calibrate(c));
      body += csv.substr(csv.find('\n') + 1);
      inputs.add("cell", std::string(toString(c.variant)) + " alpha " + formatDouble(c.alpha) + " window " +
                             std::to_string(c.window) + " memory " + std::to_string(c.memory) + " trials " +
                             std::to_string(c.trials) + " seed " + std::to_string(c.seed) +
                             (c.sd ? " sd " + formatDouble(*c.sd) : std::string()));
    }
    const std::string sealed = sealCsv(std::move(body), inputs.hex());
    if (o->out.empty()) {
      std::cout << sealed;
    } else {
      createParentFolder(o->out, "--out");
      writeFileAtomic(o->out, sealed);
    }
    return 0;
  };
}

}  // namespace twofacets::cli
