#include "studies/stochastic/study.hpp"

#include <algorithm>
#include <filesystem>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "io/number.hpp"
#include "run/identity.hpp"
#include "stats/descriptive.hpp"
#include "io/csv.hpp"
#include "io/csv_table.hpp"
#include "studies/manifest.hpp"
#include "studies/mechanism/plan.hpp"

namespace twofacets::study {
namespace {

constexpr const char* kVersion = "spec/algorithms.md Y5 v1: quiet-epoch alarms against the twin; 95% t bands";

// Mean and a 95% t interval over seeds (the interval is the mean itself below two values).
struct Band {
  double mean = 0, low = 0, high = 0;
};
Band tBand(const std::vector<double>& x) {
  const double m = stats::mean(x);
  if (x.size() < 2) return {m, m, m};
  const boost::math::students_t t(static_cast<double>(x.size() - 1));
  const double half = boost::math::quantile(boost::math::complement(t, 0.025)) *
                      std::sqrt(stats::sampleVariance(x) / static_cast<double>(x.size()));
  return {m, m - half, m + half};
}

std::string curveRows(const std::string& point, const std::string& slip, const std::string& scenario,
                      const std::string& agent, const std::vector<SeedResult>& results) {
  std::string out;
  if (results.empty()) return out;
  const std::size_t epochs = results.front().epochs.size();
  std::vector<double> steps(results.size()), error(results.size());
  for (std::size_t e = 0; e < epochs; ++e) {
    for (std::size_t i = 0; i < results.size(); ++i) {
      steps[i] = results[i].epochs.at(e).steps;
      error[i] = results[i].epochs.at(e).estimationError;
    }
    const Band s = tBand(steps), r = tBand(error);
    out += point + "," + slip + "," + scenario + "," + agent + "," + std::to_string(e + 1) + "," + formatFinite(s.mean) + "," +
           formatFinite(s.low) + "," + formatFinite(s.high) + "," + formatFinite(r.mean) + "," + formatFinite(r.low) + "," + formatFinite(r.high) + "\n";
  }
  return out;
}

std::string alarmCsvRow(const AlarmRow& a) {
  return a.point + "," + a.slip + "," + a.scenario + "," + a.agent + "," + a.twin + "," + std::to_string(a.seeds) + "," +
         formatFinite(a.alarmShare) + "," + formatFinite(a.alarmLow) + "," + formatFinite(a.alarmHigh) + "," + formatFinite(a.detectionsPerEpoch) + "," +
         formatFinite(a.stepsAgent) + "," + formatFinite(a.stepsTwin) + "," + formatFinite(a.cost) + "," + formatFinite(a.costLow) + "," + formatFinite(a.costHigh);
}

// A sealed table of this study, its header checked.
CsvTable readTable(const std::string& path, const char* header) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": cannot read the stochastic study's table");
  const CsvTable t = readCsvTable(path);
  t.expectHeader(header, "this table");
  return t;
}

std::vector<AlarmRow> readAlarms(const std::string& path) {
  const CsvTable t = readTable(path, kAlarmHeader);
  std::vector<AlarmRow> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    out.push_back({t.text(r, "point"), t.text(r, "slip"), t.text(r, "scenario"), t.text(r, "agent"), t.text(r, "twin"),
                   static_cast<int>(t.whole(r, "seeds")), t.number(r, "alarm_share"), t.number(r, "alarm_low"),
                   t.number(r, "alarm_high"), t.number(r, "detections_per_epoch"), t.number(r, "steps_agent"),
                   t.number(r, "steps_twin"), t.number(r, "cost"), t.number(r, "cost_low"), t.number(r, "cost_high")});
  return out;
}

std::string pointInputs(const StochasticPlan& plan, const StudyContext& ctx, const std::string& id) {
  InputsHash inputs;
  inputs.add("format", "twofacets stochastic point v1").add("point", id).add("plan_sha256", plan.sha256);
  inputs.add("seeds", std::to_string(ctx.seeds.first) + "-" + std::to_string(ctx.seeds.last));
  return inputs.hex();
}

SlipPoint runSlipPoint(const StudyContext& ctx, const StochasticPlan& plan, const claims::ClaimsFile& claims,
                       const std::string& out, const GridValue& slip, std::size_t index, std::size_t total,
                       const StudyReporter& reporter, std::vector<AlarmRow>& alarms, std::string& curves) {
  const std::string id = slipPointId(slip);
  const std::string folder = out + "/" + id;
  SlipPoint sp{slip, id, {}, {}};
  std::map<std::string, std::vector<QuietSeed>> quiet;  // "scenario/agent"
  std::string pointCurves;
  PointSpec p{folder, id, slipSets(slip), claims, {}, {}, {}};
  p.extraInputs = {{"stochastic", kVersion},
                   {"quiet", std::to_string(plan.quiet.first) + "-" + std::to_string(plan.quiet.last)},
                   {"claims_bootstrap", std::to_string(plan.bootstrap)}};
  // O11a: what else of the plan changes the point's files: its alarm pairs (alarms.csv) and its
  // figure agents (curves.csv), in the plan's order.
  std::string alarmPairs, figureAgents;
  for (const auto& a : plan.alarms) alarmPairs += (alarmPairs.empty() ? "" : " ") + a.agent + "/" + a.twin;
  for (const auto& a : plan.figureAgents) figureAgents += (figureAgents.empty() ? "" : " ") + a;
  p.extraInputs.emplace_back("alarms", alarmPairs);
  p.extraInputs.emplace_back("figure_agents", figureAgents);
  p.runPair = [&](const PlanPair& pair, const RunConfig& config, const Scenario& scenario, SeedRange seeds, int threads,
                  const ProgressFn& progress) {
    auto results = runSeeds(scenario, config.agent, config.rootSeed, seeds, threads, progress);
    auto& q = quiet[pair.scenario + "/" + pair.agent];
    for (const auto& r : results) q.push_back(quietSeed(r.epochs, plan.quiet));
    if (std::find(plan.figureAgents.begin(), plan.figureAgents.end(), pair.agent) != plan.figureAgents.end())
      pointCurves += curveRows(id, slip.text, pair.scenario, pair.agent, results);
    return results;
  };
  std::vector<AlarmRow> computed;
  p.extraOutputs = [&]() -> std::vector<std::pair<std::string, std::string>> {
    std::string body = std::string(kAlarmHeader) + "\n";
    for (const auto& pair : ctx.plan.pairs())
      for (const auto& a : plan.alarms) {
        if (pair.agent != a.agent) continue;
        const auto twin = quiet.find(pair.scenario + "/" + a.twin);
        if (twin == quiet.end()) continue;  // the figures plan does not run the twin in this scenario
        AlarmRow row = alarmRow(quiet.at(pair.scenario + "/" + a.agent), twin->second);
        row.point = id;
        row.slip = slip.text;
        row.scenario = pair.scenario;
        row.agent = a.agent;
        row.twin = a.twin;
        body += alarmCsvRow(row) + "\n";
        computed.push_back(row);
      }
    const std::string inputs = pointInputs(plan, ctx, id);
    return {{"alarms.csv", sealCsv(std::move(body), inputs)},
            {"curves.csv", sealCsv(std::string(kSlipCurvesHeader) + "\n" + pointCurves, inputs)}};
  };
  const PointOutcome outcome = runPoint(ctx, p, index, total, reporter);
  sp.rows = outcome.rows;
  sp.counts = countVerdicts(sp.rows);
  // A point left to another shard (O11) has no files yet; a shard writes nothing from it.
  const bool here = outcome.computed || outcome.deferred;
  const auto got = here ? computed : readAlarms(folder + "/alarms.csv");
  alarms.insert(alarms.end(), got.begin(), got.end());
  if (here) {
    curves += pointCurves;
  } else {
    for (const auto& r : readTable(folder + "/curves.csv", kSlipCurvesHeader).rows) curves += csvLine(r);
  }
  return sp;
}

}  // namespace

QuietSeed quietSeed(const std::vector<EpochRecord>& epochs, const EpochRange& quiet) {
  QuietSeed q;
  int n = 0;
  for (int e = quiet.first; e <= quiet.last; ++e) {
    const EpochRecord& r = epochs.at(static_cast<std::size_t>(e - 1));
    q.steps += r.steps;
    q.alarmShare += r.detections > 0 ? 1.0 : 0.0;
    q.detections += r.detections;
    ++n;
  }
  q.steps /= n;
  q.alarmShare /= n;
  q.detections /= n;
  return q;
}

AlarmRow alarmRow(const std::vector<QuietSeed>& agent, const std::vector<QuietSeed>& twin) {
  AlarmRow row;
  row.seeds = static_cast<int>(agent.size());
  std::vector<double> share, detections, steps, twinSteps;
  for (const auto& q : agent) {
    share.push_back(q.alarmShare);
    detections.push_back(q.detections);
    steps.push_back(q.steps);
  }
  for (const auto& q : twin) twinSteps.push_back(q.steps);
  const Band b = tBand(share);
  row.alarmShare = b.mean;
  row.alarmLow = b.low;
  row.alarmHigh = b.high;
  row.detectionsPerEpoch = stats::mean(detections);
  row.stepsAgent = stats::mean(steps);
  row.stepsTwin = stats::mean(twinSteps);
  row.cost = row.stepsAgent - row.stepsTwin;
  row.costLow = row.costHigh = row.cost;
  if (steps.size() >= 2 && twinSteps.size() >= 2) {
    const double va = stats::sampleVariance(steps) / static_cast<double>(steps.size());
    const double vt = stats::sampleVariance(twinSteps) / static_cast<double>(twinSteps.size());
    const double se = std::sqrt(va + vt);
    if (se > 0) {
      const double df = (va + vt) * (va + vt) /
                        (va * va / static_cast<double>(steps.size() - 1) + vt * vt / static_cast<double>(twinSteps.size() - 1));
      const double half = boost::math::quantile(boost::math::complement(boost::math::students_t(df), 0.025)) * se;
      row.costLow = row.cost - half;
      row.costHigh = row.cost + half;
    }
  }
  return row;
}

StochasticResult runStochastic(const StudyContext& ctx, const StochasticPlan& plan, const claims::ClaimsFile& claimsIn,
                               const std::string& out, const StudyReporter& reporter) {
  const FolderLock alone = lockStudyFolder(ctx, out);  // shards share it (O11)
  StudyContext c = ctx;
  c.powerReplicates = plan.powerReplicates;
  const claims::ClaimsFile claims = withBootstrap(claimsIn, plan.bootstrap);
  StochasticResult result;
  std::string curves;
  for (std::size_t i = 0; i < plan.slips.size(); ++i)
    result.points.push_back(
        runSlipPoint(c, plan, claims, out, plan.slips[i], i, plan.slips.size(), reporter, result.alarms, curves));

  const std::string seeds = std::to_string(c.seeds.first) + "-" + std::to_string(c.seeds.last);
  std::string table = std::string(kSlipTableHeader) + "\n";
  for (const auto& p : result.points)
    table += p.id + "," + p.slip.text + "," + seeds + "," + std::to_string(p.counts.reproduced) + "," +
             std::to_string(p.counts.notReproduced) + "," + std::to_string(p.counts.inconclusive) + "\n";
  std::string verdicts = "claim";
  for (const auto& p : result.points) verdicts += "," + p.id;
  verdicts += "\n";
  const auto& first = result.points.front().rows;
  for (std::size_t k = 0; k < first.size(); ++k) {
    verdicts += first[k].claim;
    for (const auto& p : result.points) verdicts += "," + p.rows.at(k).verdict;
    verdicts += "\n";
  }
  std::string alarms = std::string(kAlarmHeader) + "\n";
  for (const auto& a : result.alarms) alarms += alarmCsvRow(a) + "\n";

  auto manifest = studyManifest(c, "stochastic mazes: the claims, Figure 8 and false alarms at each slip (issue 15 item 1)",
                                plan.file, plan.sha256, claims);
  manifest["stochastic"] = kVersion;
  manifest["claims_bootstrap"] = plan.bootstrap;
  manifest["quiet"] = std::to_string(plan.quiet.first) + "-" + std::to_string(plan.quiet.last);
  std::vector<std::string> slips;
  for (const auto& s : plan.slips) slips.push_back(s.text);
  manifest["slips"] = slips;
  writeStudyTables(out, manifest,
                   {{"table.csv", table},
                    {"verdicts.csv", verdicts},
                    {"alarms.csv", alarms},
                    {"curves.csv", std::string(kSlipCurvesHeader) + "\n" + curves}});
  return result;
}

}  // namespace twofacets::study
