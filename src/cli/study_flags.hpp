#pragma once
// The flags and set-up the two study commands (sensitivity, robustness) share; defined in
// sensitivity_command.cpp from the flags of common_flags.hpp.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "study/point.hpp"

namespace twofacets::cli {

struct StudyFlags {
  std::string plan, figures, claims, out, seeds, spec;
  std::string shard;  // i/N (O11); empty: the whole study
  int threads = 0;
  std::size_t powerReplicates = 2000;
};
void addStudyFlags(CLI::App* cmd, StudyFlags& f, const char* planHelp);
// Spec folder, figures plan, threads, root seed, power replicates; --out is created by the
// study once its plans have loaded. The seeds are left to the command (their defaults differ).
// With --shard the context numbers the points for shard i of N, and argv is recorded without the
// flag (a point a shard computes is the unsharded command's point, byte for byte).
study::StudyContext studyContext(const StudyFlags& f, const std::vector<std::string>& argv);
study::StudyReporter studyReporter();

}  // namespace twofacets::cli
