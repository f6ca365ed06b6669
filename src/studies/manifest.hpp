#pragma once
// What every manifest the studies write starts with. Private to src/study (nlohmann::json is
// not part of twofacets::core's interface).
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "claims/claim.hpp"
#include "io/csv_table.hpp"
#include "io/folder_lock.hpp"
#include "studies/point.hpp"

namespace twofacets::study {

// tool, version, git_commit, command, threads. For the study's own manifest, so in a shard it
// throws ShardFinished (the tables are the finishing pass's, O11).
nlohmann::ordered_json manifestHead(const StudyContext& ctx);
// The head, then the study's name, its plan, the figures plan and the claims file (each with its
// SHA-256), the seeds, the root seed and the power replicates.
nlohmann::ordered_json studyManifest(const StudyContext& ctx, const std::string& study, const std::string& planFile,
                                     const std::string& planSha256, const claims::ClaimsFile& claims);

// Creates OUT and takes its study lock for the study's life (O8): two studies writing points
// into one folder at once would each trust the other's half-written point.
FolderLock lockStudyFolder(const std::string& out);
// The same for a study that shards (O11): without --shard as above; for shard i/N the study lock
// shared (shards run side by side; the finishing pass, exclusive, waits for none of them and is
// refused while one runs) and OUT/.twofacets-study-shard-<i>-of-<N>.lock exclusive (the same
// shard twice is refused; that lock is kept in ctx.shard). A shard refuses to compute a point
// without it.
FolderLock lockStudyFolder(const StudyContext& ctx, const std::string& out);

// The study's tables and its manifest in OUT, all new or all as they were (core/staged_files.hpp):
// each table sealed (core/seal.hpp) with studyInputs(manifest), whose "outputs" records their
// seals; the manifest sealed too. `written`: sealed files the study wrote into OUT before (the
// scale study's claims.csv), recorded in "outputs" by their seals as well.
void writeStudyTables(const std::string& out, nlohmann::ordered_json manifest,
                      const std::vector<std::pair<std::string, std::string>>& tables,
                      const std::vector<std::string>& written = {});
// O11a: a file of the study folder STUDY as `tex` reads it: its seal intact and the one
// STUDY/manifest.json records under "outputs" (a table copied from another run of the study, or
// left from an earlier one, is refused: "STUDY/NAME: not the NAME STUDY/manifest.json records
// (...)").
CsvTable readStudyTable(const std::string& folder, const std::string& name);
// The hash of what a study's tables were made from: its manifest without the command line, the
// thread count and the code version (which do not change the tables).
std::string studyInputs(const nlohmann::ordered_json& manifest);

}  // namespace twofacets::study
