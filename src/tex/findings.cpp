#include "tex/findings.hpp"

#include "run/results_check.hpp"

#include <algorithm>
#include <map>

#include "io/toml_file.hpp"
#include "io/toml_table.hpp"
#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "io/latex.hpp"
#include "stats/clopper_pearson.hpp"

namespace twofacets::tex {

namespace {

struct Finding {
  std::string key, scenario, agent, column, where;
  int first = 0, last = 0;
  double scale = 1.0;
  int digits = 3;
  bool perRun = false;  // per = "run": the share of seeds with the indicator in any epoch of the range
};

// The indicator columns: 1 for an epoch that hit the cap; 1 for an epoch with at least one
// detection (the detector's alarms, false in epochs before the change).
bool isIndicator(const std::string& column) { return column == "capped" || column == "alarmed"; }

std::vector<Finding> readFindings(const std::string& file) {
  const toml::value root = parseTomlFile(file, file + ": cannot open findings file");
  const TomlTable top{root, file, "the findings file"};
  top.allowOnly({"finding"});
  const auto tables = top.tables("finding");
  if (tables.empty()) throw InputError(file + ": no [[finding]] entries");
  std::vector<Finding> out;
  for (const toml::value* v : tables) {
    const TomlTable t{*v, file, "[[finding]]"};
    t.allowOnly({"key", "scenario", "agent", "column", "epochs", "scale", "digits", "what", "per"});
    Finding f;
    f.where = t.where();
    f.key = t.text("key");
    f.scenario = t.text("scenario");
    f.agent = t.text("agent");
    f.column = t.text("column");
    (void)t.text("what");  // required: says what the number means
    const auto& w = t.get("epochs");
    if (!w.is_array() || w.as_array().size() != 2 || !w.as_array()[0].is_integer() || !w.as_array()[1].is_integer())
      t.fail(w, "'epochs' must be [first, last]");
    // Checked before the cast to int, which would wrap 4294967297 round to 1.
    const long long first = w.as_array()[0].as_integer(), last = w.as_array()[1].as_integer();
    if (first < 1 || last < first || last > 1'000'000) t.fail(w, "'epochs' must be 1 <= first <= last <= 1000000");
    f.first = static_cast<int>(first);
    f.last = static_cast<int>(last);
    if (t.has("scale")) {
      f.scale = t.number("scale");
      if (!(f.scale > 0)) t.fail(t.get("scale"), "'scale' must be a positive number");
    }
    if (t.has("digits")) f.digits = static_cast<int>(t.integer("digits", 1, 10));
    if (t.has("per")) {
      f.perRun = t.choice("per", {"epoch", "run"}) == "run";
      if (f.perRun && !isIndicator(f.column))
        t.fail(t.get("per"), "per = \"run\" counts the seeds with an event: column must be capped or alarmed, not '" +
                                 f.column + "'");
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace

std::string findingsTex(const std::string& findingsFile, const std::string& resultsDir) {
  std::map<std::string, CsvTable> tables;  // each epochs.csv read once
  std::string out = header("Numbers quoted by the audit findings", findingsFile + " and " + resultsDir);
  for (const auto& f : readFindings(findingsFile)) {
    const std::string path = resultsDir + "/" + f.scenario + "/" + f.agent + "/epochs.csv";
    auto it = tables.find(path);
    if (it == tables.end()) {
      const CheckedEpochs checked = readCheckedEpochs(path, f.scenario, f.agent);  // O6
      it = tables.emplace(path, csvTableOf(std::string(checked.body()), path)).first;
    }
    const CsvTable& t = it->second;
    const std::size_t col = t.column(f.column == "capped" ? "reached_goal" : f.column == "alarmed" ? "detections" : f.column);
    auto value = [&](std::size_t r) {
      const double v = t.number(r, t.header[col]);
      return f.column == "capped" ? 1.0 - v : f.column == "alarmed" ? (v > 0 ? 1.0 : 0.0) : v;
    };
    const std::size_t epochCol = t.column("epoch"), seedCol = t.column("seed");
    double sum = 0.0;
    std::size_t n = 0;
    std::map<double, double> anyOfSeed;  // per = run: seed -> 1 if any epoch of the range has it
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const double epoch = t.number(r, t.header[epochCol]);
      if (epoch < f.first || epoch > f.last) continue;
      const double v = value(r);
      sum += v;
      ++n;
      double& any = anyOfSeed[t.number(r, t.header[seedCol])];
      any = std::max(any, v);
    }
    if (n == 0) throw InputError(f.where + ": no rows of " + path + " in epochs " + std::to_string(f.first) + "-" +
                                 std::to_string(f.last));
    if (f.perRun) {
      std::uint64_t events = 0;
      for (const auto& [seed, any] : anyOfSeed) events += any > 0 ? 1 : 0;
      const auto runs = static_cast<std::uint64_t>(anyOfSeed.size());
      const auto ci = stats::clopperPearson(events, runs, 0.95);
      out += define("finding", f.key, number(f.scale * static_cast<double>(events) / static_cast<double>(runs), f.digits));
      std::string interval = std::string("[") + number(f.scale * ci.low, f.digits);
      interval += ", ";
      interval += number(f.scale * ci.high, f.digits);
      interval += "]";
      out += define("finding", f.key + "-ci", interval);
      out += define("finding", f.key + "-runs", std::to_string(runs));
    } else {
      out += define("finding", f.key, number(f.scale * sum / static_cast<double>(n), f.digits));
    }
    out += define("finding", f.key + "-epochs",
                  f.first == f.last ? std::to_string(f.first) : std::to_string(f.first) + "--" + std::to_string(f.last));
  }
  return out;
}

std::string calibrationTex(const std::vector<std::string>& calibrationCsvs) {
  if (calibrationCsvs.empty()) throw InputError("--calibration: no file given");
  std::string out;
  std::map<std::string, std::pair<double, double>> range;
  std::string trials, window;
  for (const auto& file : calibrationCsvs) {
    const CsvTable t = readCsvTable(file);
    if (t.rows.empty()) throw InputError(file + ": no rows");
    out += header("Detector false-positive rates", file);
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const std::string variant = t.text(r, "variant");
      // A fixed sd (issue 21 item 10) names its row "<variant>-<alpha>-sd-<sd>"; the default
      // mix of scales alone makes the range over levels.
      const double low = t.number(r, "sd_low"), high = t.number(r, "sd_high");
      const std::string key = variant + "-" + number(t.number(r, "alpha")) + (low == high ? "-sd-" + number(low) : "");
      const double rate = t.number(r, "rate");
      out += define("cal", key, number(rate));
      out += define("cal", key + "-ci", std::string("[") + number(t.number(r, "ci_low")) + ", " + number(t.number(r, "ci_high")) + "]");
      if (low == high) continue;
      auto [pos, fresh] = range.emplace(variant, std::make_pair(rate, rate));
      if (!fresh) pos->second = {std::min(pos->second.first, rate), std::max(pos->second.second, rate)};
      if (trials.empty()) trials = t.text(r, "trials"), window = t.text(r, "window");
    }
  }
  if (trials.empty()) throw InputError(calibrationCsvs.front() + ": no row of the default mix of scales (sd_low < sd_high)");
  for (const auto& [variant, mm] : range) {
    out += define("cal", variant + "-min", number(mm.first));
    out += define("cal", variant + "-max", number(mm.second));
  }
  out += define("cal", "trials", trials);
  out += define("cal", "window", window);
  return out;
}

}  // namespace twofacets::tex
