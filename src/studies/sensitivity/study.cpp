#include "studies/sensitivity/study.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "run/output.hpp"
#include "io/csv.hpp"
#include "core/error.hpp"
#include "io/folder_lock.hpp"
#include "studies/manifest.hpp"

namespace twofacets::study {
namespace {

std::string seedText(SeedRange r) {
  return std::to_string(r.first) + "-" + std::to_string(r.last);
}

std::string joinedSets(const std::vector<std::string>& sets) {
  std::string out;
  for (const auto& s : sets) out += (out.empty() ? "" : ";") + s;
  return out;
}

bool sharesKey(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const auto ka = setKeys(a), kb = setKeys(b);
  return std::any_of(ka.begin(), ka.end(), [&](const std::string& k) { return std::find(kb.begin(), kb.end(), k) != kb.end(); });
}

// The sets of the readings `chosen` (indices into plan.readings), in file order.
std::vector<std::string> combinedSets(const SensitivityPlan& plan, std::vector<std::size_t> chosen) {
  std::sort(chosen.begin(), chosen.end());
  std::vector<std::string> sets;
  for (auto i : chosen) sets.insert(sets.end(), plan.readings[i].sets.begin(), plan.readings[i].sets.end());
  return sets;
}

std::string combinedAmbiguities(const SensitivityPlan& plan, std::vector<std::size_t> chosen) {
  std::sort(chosen.begin(), chosen.end());
  std::string out;
  for (auto i : chosen) out += (out.empty() ? "" : ";") + plan.readings[i].ambiguity;
  return out;
}

nlohmann::ordered_json manifestDocument(const StudyContext& ctx, const SensitivityPlan& plan,
                                        const claims::ClaimsFile& claims, const SensitivityResult& r) {
  nlohmann::ordered_json j =
      studyManifest(ctx, "sensitivity to the ambiguity register (issue 4 item 6)", plan.file, plan.sha256, claims);
  j["post_hoc"] = kPostHocNote;
  j["search"] = "spec/algorithms.md Y1: greedy forward selection over the readings that alone reproduce more claims "
                "than the defaults, by count then file order, at most one reading per switch key";
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (const auto& row : r.rows) points.push_back({{"reading", row.id}, {"sets", row.sets}});
  j["points"] = points;
  nlohmann::ordered_json confirm = nlohmann::ordered_json::array();
  for (const auto& row : r.confirmed) confirm.push_back({{"reading", row.id}, {"sets", row.sets}});
  j["confirmation"] = {{"rule", "spec/algorithms.md Y1a: the defaults, every candidate of the search and the best "
                                "combination, run again on seeds disjoint from the exploratory ones"},
                       {"seeds", {{"first", r.confirmSeeds.first}, {"last", r.confirmSeeds.last},
                                  {"count", r.confirmSeeds.count()}}},
                       {"points", confirm}};
  nlohmann::ordered_json unvaried = nlohmann::ordered_json::object();
  for (const auto& u : plan.unvaried) unvaried[u.key] = u.why;
  j["unvaried_switches"] = unvaried;
  return j;
}

std::string searchCsv(const SensitivityResult& r) {
  std::string out = "step,added,settings,reproduced,kept,note\n";
  for (std::size_t i = 0; i < r.search.size(); ++i) {
    const auto& s = r.search[i];
    out += std::to_string(i + 1) + "," + csvField(s.added) + "," + csvField(joinedSets(s.sets)) + "," +
           std::to_string(s.reproduced) + "," + (s.kept ? "true" : "false") + "," + csvField(s.note) + "\n";
  }
  return out;
}

}  // namespace

SensitivityResult runSensitivity(const StudyContext& ctx, const SensitivityPlan& plan, const claims::ClaimsFile& claims,
                                 const std::string& out, const StudyReporter& reporter, SeedRange confirmSeeds) {
  if (confirmSeeds.first <= ctx.seeds.last && ctx.seeds.first <= confirmSeeds.last)
    throw InputError(plan.confirm.where + ": the confirmation seeds " + seedText(confirmSeeds) +
                     " overlap the exploratory seeds " + seedText(ctx.seeds) + " (Y1a: they must be disjoint)");
  const FolderLock alone = lockStudyFolder(ctx, out);
  SensitivityResult result;
  result.confirmSeeds = confirmSeeds;
  const std::size_t total = plan.readings.size() + 2;
  std::size_t index = 0;
  std::vector<std::string> evaluated;  // folders, for the search's reuse
  auto point = [&](const std::string& folder, const std::string& name, const std::vector<std::string>& sets,
                   std::size_t shown, std::size_t of) {
    PointSpec p;
    p.folder = folder;
    p.name = name;
    p.sets = sets;
    p.claims = claims;
    p.reuseFrom = evaluated;
    auto outcome = runPoint(ctx, p, shown, of, reporter);
    evaluated.push_back(folder);
    return outcome.rows;
  };
  auto makeRow = [](std::string id, std::string amb, std::string label, std::vector<std::string> sets,
                    std::vector<ClaimRow> rows) {
    ReadingResult r{std::move(id), std::move(amb), std::move(label), std::move(sets), std::move(rows), {}};
    r.counts = countVerdicts(r.rows);
    return r;
  };

  result.rows.push_back(makeRow("default", "", "the defaults of spec/ambiguities.md", {},
                                point(out + "/default", "default", {}, index++, total)));
  for (const auto& reading : plan.readings)
    result.rows.push_back(makeRow(reading.id, reading.ambiguity, reading.label, reading.sets,
                                  point(out + "/" + reading.id, reading.id, reading.sets, index++, total)));

  // The search (Y1). result.rows[i + 1] is plan.readings[i]. Each step depends on the last (O11).
  awaitEarlierPoints(ctx);
  const int base = result.rows.front().counts.reproduced;
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < plan.readings.size(); ++i)
    if (result.rows[i + 1].counts.reproduced > base) candidates.push_back(i);
  std::stable_sort(candidates.begin(), candidates.end(), [&](std::size_t a, std::size_t b) {
    return result.rows[a + 1].counts.reproduced > result.rows[b + 1].counts.reproduced;
  });
  std::vector<std::size_t> chosen;
  int bestCount = base;
  if (!candidates.empty()) {
    chosen.push_back(candidates.front());
    bestCount = result.rows[candidates.front() + 1].counts.reproduced;
    result.search.push_back({plan.readings[candidates.front()].id, plan.readings[candidates.front()].sets, bestCount,
                             true, "the candidate that alone reproduces the most claims"});
  }
  for (std::size_t c = 1; c < candidates.size(); ++c) {
    awaitEarlierPoints(ctx);
    const auto& reading = plan.readings[candidates[c]];
    const auto current = combinedSets(plan, chosen);
    if (sharesKey(current, reading.sets)) {
      result.search.push_back({reading.id, current, bestCount, false, "sets a key the combination already sets"});
      continue;
    }
    auto trial = chosen;
    trial.push_back(candidates[c]);
    const auto sets = combinedSets(plan, trial);
    const std::string name = "search/" + std::to_string(result.search.size() + 1) + "-" + reading.id;
    const auto rows = point(out + "/" + name, name, sets, index, total);
    const int count = countVerdicts(rows).reproduced;
    const bool kept = count > bestCount;
    result.search.push_back({reading.id, sets, count, kept,
                             kept ? "reproduces more claims than the combination without it" : "no gain: dropped"});
    if (kept) {
      chosen = trial;
      bestCount = count;
    }
  }
  awaitEarlierPoints(ctx);
  const auto bestSets = combinedSets(plan, chosen);
  result.rows.push_back(makeRow("best", combinedAmbiguities(plan, chosen),
                                "post hoc: the combination that reproduced the most claims (exploratory)", bestSets,
                                point(out + "/best", "best", bestSets, total - 1, total)));

  // The confirmation (Y1a), on fresh seeds: its own context, so no exploratory folder is reused.
  StudyContext fresh = ctx;
  fresh.seeds = confirmSeeds;
  std::vector<std::size_t> targets{0};  // indices into result.rows
  for (auto c : candidates) targets.push_back(c + 1);
  targets.push_back(result.rows.size() - 1);
  std::vector<std::string> confirmed;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const auto& row = result.rows[targets[k]];
    const std::string name = "confirm/" + row.id;
    PointSpec p;
    p.folder = out + "/" + name;
    p.name = name;
    p.sets = row.sets;
    p.claims = claims;
    p.reuseFrom = confirmed;
    auto outcome = runPoint(fresh, p, k, targets.size(), reporter);
    confirmed.push_back(p.folder);
    result.confirmed.push_back(makeRow(row.id, row.ambiguity, row.label, row.sets, std::move(outcome.rows)));
  }

  auto manifest = manifestDocument(ctx, plan, claims, result);
  writeStudyTables(out, std::move(manifest), {{"readings.csv", readingsCsv(result)},
                                              {"verdicts.csv", verdictsCsv(result)},
                                              {"table.csv", tableCsv(result)},
                                              {"search.csv", searchCsv(result)},
                                              {"confirm.csv", confirmCsv(result)},
                                              {"confirm-verdicts.csv", confirmVerdictsCsv(result)}});
  return result;
}

std::string readingsCsv(const SensitivityResult& r) {
  std::string out = std::string(kReadingsHeader) + "\n";
  for (const auto& row : r.rows)
    out += row.id + "," + csvField(row.ambiguity) + "," + csvField(row.label) + "," + csvField(joinedSets(row.sets)) +
           "," + std::to_string(row.counts.reproduced) + "," + std::to_string(row.counts.notReproduced) + "," +
           std::to_string(row.counts.inconclusive) + "\n";
  return out;
}

std::string verdictsCsv(const SensitivityResult& r) {
  std::string out = std::string(kVerdictsHeader) + "\n";
  for (const auto& row : r.rows)
    for (const auto& c : row.rows)
      out += c.claim + "," + row.id + "," + c.verdict + "," + c.effect + "," + c.ciLow + "," + c.ciHigh + "," +
             c.pAdjusted + "\n";
  return out;
}

std::string tableCsv(const SensitivityResult& r) {
  std::string out = "claim";
  for (const auto& row : r.rows) out += "," + row.id;
  out += "\n";
  const auto& first = r.rows.front().rows;
  for (std::size_t i = 0; i < first.size(); ++i) {
    out += first[i].claim;
    for (const auto& row : r.rows) out += "," + row.rows.at(i).verdict;
    out += "\n";
  }
  return out;
}

}  // namespace twofacets::study

namespace twofacets::study {

namespace {
const ReadingResult& exploratoryRow(const SensitivityResult& r, const std::string& id) {
  for (const auto& row : r.rows)
    if (row.id == id) return row;
  throw std::logic_error("no exploratory row " + id);
}
}  // namespace

std::string confirmCsv(const SensitivityResult& r) {
  std::string out = std::string(kConfirmHeader) + "\n";
  for (const auto& row : r.confirmed)
    out += row.id + "," + csvField(joinedSets(row.sets)) + "," + seedText(r.confirmSeeds) + "," +
           std::to_string(exploratoryRow(r, row.id).counts.reproduced) + "," + std::to_string(row.counts.reproduced) +
           "," + std::to_string(row.counts.notReproduced) + "," + std::to_string(row.counts.inconclusive) + "\n";
  return out;
}

std::string confirmVerdictsCsv(const SensitivityResult& r) {
  std::string out = std::string(kConfirmVerdictsHeader) + "\n";
  for (const auto& row : r.confirmed) {
    const auto& before = exploratoryRow(r, row.id).rows;
    for (std::size_t i = 0; i < row.rows.size(); ++i) {
      const auto& c = row.rows[i];
      out += c.claim + "," + row.id + "," + before.at(i).verdict + "," + c.verdict + "," + c.effect + "," + c.ciLow +
             "," + c.ciHigh + "," + c.pAdjusted + "\n";
    }
  }
  return out;
}

}  // namespace twofacets::study
