#include <charconv>
#include <iostream>
#include <stdexcept>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "config/spec.hpp"
#include "core/error.hpp"
#include "detect/calibration.hpp"

namespace twofacets::cli {

namespace {
struct CalibrateOptions {
  double alpha = 0;
  int window = 0;
  std::int64_t trials = 0;
  std::string seed = "0";
  std::string variant = "calibrated";
  int memory = 0;
};
}  // namespace

Action addCalibrate(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand(
      "calibrate", "Measure the change detector's false-positive rate on stationary Gaussian streams; print CSV");
  addNumberOption(cmd, "--alpha", o->alpha, "Test level, in (0, 1)")->required();
  addNumberOption(cmd, "--window", o->window, "Window length k, 1 to 64")->required();
  addNumberOption(cmd, "--trials", o->trials, "Number of streams (one test each)")->required();
  cmd->add_option("--seed", o->seed, "Seed of the trial stream, a whole number >= 0")->capture_default_str();
  cmd->add_option("--variant", o->variant, "calibrated (t test of window vs memory) or as-printed (Fig. 7)")
      ->capture_default_str();
  // Given or not, not a sentinel value: --memory 0 is refused like any other bad length.
  const CLI::Option* memory =
      addNumberOption(cmd, "--memory", o->memory, "Memory length m, 1 to 1024 (default: detector.memory of spec/agents)");
  return [o, memory]() -> int {
    CalibrationParams p;
    try {
      p.variant = parseDetectorTest(o->variant);
    } catch (const std::invalid_argument& e) {
      throw InputError("--variant " + o->variant + ": " + e.what());
    }
    p.alpha = o->alpha;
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
    std::cout << calibrationCsv(calibrate(p));
    return 0;
  };
}

}  // namespace twofacets::cli
