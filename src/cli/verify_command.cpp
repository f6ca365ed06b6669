#include <cstdio>

#include "cli/commands.hpp"
#include "run/verify.hpp"

namespace twofacets::cli {

Action addVerify(CLI::App& app) {
  auto paths = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand(
      "verify", "Check the seals of results files and folders (chunks, epochs.csv with its manifest, tables, manifests)");
  cmd->add_option("paths", *paths, "Files or folders")->required();
  return [paths]() -> int {
    VerifySummary total;
    for (const auto& p : *paths) {
      const VerifySummary s = verifyPath(p);
      total.csvFiles += s.csvFiles;
      total.jsonFiles += s.jsonFiles;
      total.resultPairs += s.resultPairs;
    }
    std::fprintf(stderr, "verify: %llu CSV files, %llu JSON files, %llu results files (epochs.csv, steps.csv) with their manifests: intact\n",
                 static_cast<unsigned long long>(total.csvFiles), static_cast<unsigned long long>(total.jsonFiles),
                 static_cast<unsigned long long>(total.resultPairs));
    return 0;
  };
}

}  // namespace twofacets::cli
