#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "studies/shard.hpp"
#include "twofacets/version_info.hpp"

namespace {

// Every failure is one line on stderr: a message may quote a path or a value with a line break
// (InputError's are escaped already, CLI11's and the others' are here).
void report(const std::string& what) {
  std::cerr << "twofacets: " << twofacets::detail::oneLineMessage(what) << "\n" << std::flush;
}

// What is left when an exception escapes where it must not (a destructor, a noexcept
// function): still one line and a status, not an abort.
[[noreturn]] void onTerminate() {
  std::string what = "internal error: std::terminate";
  if (const auto e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      what += " after " + std::string(x.what());
    } catch (...) {
      what += " after an unknown exception";
    }
  }
  report(what);
  std::_Exit(1);
}

int dispatch(int argc, char** argv) {
  using namespace twofacets;
  const std::vector<std::string> args(argv, argv + argc);
  CLI::App app{"twofacets: reference implementation of Zhang & Pan (IAT 2006), RBE, DAE and RB-DAE"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(build::kVersion) + " (" + build::kGitCommit + ")");
  cli::Action run = cli::addRun(app, args);
  cli::Action maze = cli::addMaze(app);
  cli::Action calibrate = cli::addCalibrate(app);
  cli::Action sweep = cli::addSweep(app, args);
  cli::Action merge = cli::addMerge(app);
  cli::Action claimsAction = cli::addClaims(app);
  cli::Action aaAction = cli::addAa(app);
  cli::Action curvesAction = cli::addCurves(app);
  cli::Action texAction = cli::addTex(app);
  cli::Action verifyAction = cli::addVerify(app);
  cli::Action studies = cli::addStudies(app, args);  // twofacets <study> run|tex|plan, from the registry
  cli::Action studiesList = cli::addStudiesList(app);
  cli::refuseEmptyValues(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string msg = e.what();
    report(msg.substr(0, msg.find('\n')) + " (see --help)");
    return 2;
  }
  if (app.got_subcommand("run")) return run();
  if (app.got_subcommand("maze")) return maze();
  if (app.got_subcommand("calibrate")) return calibrate();
  if (app.got_subcommand("sweep")) return sweep();
  if (app.got_subcommand("merge")) return merge();
  if (app.got_subcommand("claims")) return claimsAction();
  if (app.got_subcommand("aa")) return aaAction();
  if (app.got_subcommand("curves")) return curvesAction();
  if (app.got_subcommand("tex")) return texAction();
  if (app.got_subcommand("verify")) return verifyAction();
  if (app.got_subcommand("studies")) return studiesList();
  if (const int status = studies(); status >= 0) return status;
  return 2;
}

}  // namespace

// Bad input exits 2, everything else 1, each with one line saying what failed.
int main(int argc, char** argv) {
  std::set_terminate(onTerminate);
  // A file size limit (ulimit -f) would kill the process with no word; ignored, a write past it
  // fails with EFBIG, which the writers report (one line, exit 1, the old files left in place).
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    const int status = dispatch(argc, argv);
    // What a command printed (maze show, calibrate) must have reached its file, or the command fails.
    if (!std::cout.flush()) {
      report("standard output: write failed (a full disk or a file size limit?)");
      return 1;
    }
    return status;
  } catch (const twofacets::study::ShardFinished& s) {  // a study shard's part is done (O11)
    std::fprintf(stderr, "%s\n", s.summary.c_str());
    return 0;
  } catch (const twofacets::InputError& e) {
    report(e.what());
    return 2;
  } catch (const twofacets::ResourceError& e) {
    report(e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    report("out of memory: the work needs more memory than this process may have (fewer seeds, epochs or threads "
           "at once, or a larger memory limit)");
    return 1;
  } catch (const std::system_error& e) {
    report(std::string("system error: ") + e.what());
    return 1;
  } catch (const std::exception& e) {
    report(std::string("internal error: ") + e.what());
    return 1;
  } catch (...) {
    report("internal error: an unknown exception");
    return 1;
  }
}
