#include <cstdio>
#include <iostream>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "twofacets/version_info.hpp"

int main(int argc, char** argv) {
  using namespace twofacets;
  const std::vector<std::string> args(argv, argv + argc);
  CLI::App app{"twofacets: reference implementation of Zhang & Pan (IAT 2006), RBE, DAE and RB-DAE"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(build::kVersion) + " (" + build::kGitCommit + ")");
  std::vector<std::pair<CLI::App*, cli::Action>> actions;
  const auto before = app.get_subcommands({});
  (void)before;
  cli::Action run = cli::addRun(app, args);
  cli::Action maze = cli::addMaze(app);
  cli::Action calibrate = cli::addCalibrate(app);
  cli::Action sweep = cli::addSweep(app, args);
  cli::Action merge = cli::addMerge(app);
  cli::Action claimsAction = cli::addClaims(app);
  cli::Action aaAction = cli::addAa(app);
  cli::Action curvesAction = cli::addCurves(app);
  cli::Action sensitivity = cli::addSensitivity(app, args);
  cli::Action robustness = cli::addRobustness(app, args);
  cli::Action texAction = cli::addTex(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    std::cerr << "twofacets: " << msg.substr(0, msg.find('\n')) << " (see --help)\n";
    return 2;
  }
  try {
    if (app.got_subcommand("run")) return run();
    if (app.got_subcommand("maze")) return maze();
    if (app.got_subcommand("calibrate")) return calibrate();
    if (app.got_subcommand("sweep")) return sweep();
    if (app.got_subcommand("merge")) return merge();
    if (app.got_subcommand("claims")) return claimsAction();
    if (app.got_subcommand("aa")) return aaAction();
    if (app.got_subcommand("curves")) return curvesAction();
    if (app.got_subcommand("sensitivity")) return sensitivity();
    if (app.got_subcommand("robustness")) return robustness();
    if (app.got_subcommand("tex")) return texAction();
  } catch (const InputError& e) {
    std::cerr << "twofacets: " << e.what() << "\n";
    return 2;
  }
  return 2;
}
