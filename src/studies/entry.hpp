#pragma once
// What every study's entry point (src/studies/<name>/entry.cpp) shares: the context of its
// points built from the shared flags, the progress lines, the claims file, the seeds.
#include <string>

#include "claims/claim.hpp"
#include "studies/point.hpp"
#include "studies/study.hpp"

namespace twofacets::study {

// Spec folder, figures plan (when the study reads one), threads, root seed, power replicates,
// the command (without --shard, O11) and the shard; the seeds are left to the study (their
// defaults differ). --plan must be a file.
StudyContext contextOf(const RunFlags& flags, unsigned uses);
// Progress on stderr: a line per finished point; on a terminal also a status line.
StudyReporter stderrReporter();
// The spec folder of --spec, or the default.
std::string specOf(const std::string& specFlag);
// --claims, or SPEC/claims.toml.
std::string claimsFileOf(const RunFlags& flags);
// The paper's family of --claims (what the maze studies test), relabelled as the study's own
// exploratory family (issue 21 item 9: a study point's claims are exploratory).
claims::ClaimsFile paperClaimsOf(const RunFlags& flags, const std::string& family);

}  // namespace twofacets::study
