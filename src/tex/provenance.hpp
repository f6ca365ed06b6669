#pragma once
// The report's provenance section: what produced the results (the runs' manifest.json files:
// commit, compiler, version, root seed, seeds, the exact command of every run, and the SHA-256
// of the epochs.csv beside each), with which packages (a "package version" list the Makefile
// takes from dpkg), when, and by which top-level command.
#include <string>
#include <vector>

namespace twofacets::tex {

struct ProvenanceInput {
  std::vector<std::string> manifests;  // DIR/manifest.json, epochs.csv expected in DIR
  std::string versionsText;            // lines "package version"
  std::string command;                 // the make command that built the report
  std::string date;                    // as the Makefile gives it (UTC)
  std::vector<std::string> values;     // "NAME=value": the Makefile's settings the text quotes
};

struct ProvenanceTex {
  std::string defs;      // commit, compiler, version, root seed, seeds, command, date
  std::string runs;      // table rows: pair, seeds, epochs.csv SHA-256 (first 16 hex digits)
  std::string commands;  // one \item per run: its exact command line
  std::string versions;  // table rows: package, version
};

// A manifest that cannot be read, is not JSON or lacks a field is an InputError naming it;
// runs from different commits, compilers or root seeds are an InputError too (the report
// would otherwise mix experiments without saying so).
ProvenanceTex provenanceTex(const ProvenanceInput& in);

}  // namespace twofacets::tex
