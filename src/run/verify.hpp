#pragma once
// `twofacets verify`: the checks every reader makes (O5-O7), on files and folders, without
// computing anything. For a user who copied results from a cluster, or before a tool outside
// the suite (gnuplot) reads a table that cannot check a seal itself.
#include <cstdint>
#include <string>

namespace twofacets {

struct VerifySummary {
  std::uint64_t csvFiles = 0;     // sealed CSVs checked (chunks, epochs.csv, tables)
  std::uint64_t jsonFiles = 0;    // sealed manifests and sidecars checked
  std::uint64_t resultPairs = 0;  // epochs.csv or steps.csv checked against the manifest beside it
};

// A file: a .csv must carry an intact seal, a .json must be a sealed document; an epochs.csv is
// also checked against its manifest.json, and a study's manifest.json against the inputs of the
// points it records (O11a). A folder: every such file under it (names starting with '.' are the
// suite's locks and staging folders, and are skipped), and every sweep folder (sweep.json) as
// merge checks it (O6a: each pair's parameters those sweep.json records, its chunks whole and
// sealed with them). For both, a commit left half done in the path or the three folders above
// it (O8). What it cannot check is the identity a reader expects from its own spec (O6a): verify
// has none. Throws InputError naming the first file that fails and why; a path that is neither
// is an InputError too.
VerifySummary verifyPath(const std::string& path);

}  // namespace twofacets
