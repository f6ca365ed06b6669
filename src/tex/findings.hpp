#pragma once
// The numbers the report's audit findings quote, computed from the results rather than typed:
//  - report/findings.toml lists window means of an epochs.csv column (for instance the share
//    of capped epochs of one agent in epochs 20-80), each under a key the text cites;
//  - the detector calibration (the concatenated output of `twofacets calibrate` runs) gives
//    the false-positive rate of each variant at each alpha.
#include <string>
#include <vector>

namespace twofacets::tex {

// findings.toml's [[finding]] entries, each evaluated on RESULTS/<scenario>/<agent>/epochs.csv.
// Unknown keys, a bad window, a column epochs.csv lacks, or an empty window are InputErrors
// naming findings.toml:line:col or the results file.
std::string findingsTex(const std::string& findingsFile, const std::string& resultsDir);

// \tfdef{cal}{<variant>-<alpha>}{rate}, ...{cal}{<variant>-<alpha>-ci}{[low, high]}, and the
// range of each variant's rate over the alphas ({cal}{<variant>-min}, -max), and trials, from
// the rows of the default mix of scales; a row of one fixed sd is {cal}{<variant>-<alpha>-sd-<sd>}
// (and -ci). The files are `twofacets calibrate` outputs, read in order.
std::string calibrationTex(const std::vector<std::string>& calibrationCsvs);

}  // namespace twofacets::tex
