#include "tex/findings.hpp"

#include "run/results_check.hpp"

#include <algorithm>
#include <map>

#include "io/toml_file.hpp"
#include "io/toml_table.hpp"
#include "core/error.hpp"
#include "io/csv_table.hpp"
#include "io/latex.hpp"

namespace twofacets::tex {

namespace {

struct Finding {
  std::string key, scenario, agent, column, where;
  int first = 0, last = 0;
  double scale = 1.0;
  int digits = 3;
};

std::vector<Finding> readFindings(const std::string& file) {
  const toml::value root = parseTomlFile(file, file + ": cannot open findings file");
  const TomlTable top{root, file, "the findings file"};
  top.allowOnly({"finding"});
  const auto tables = top.tables("finding");
  if (tables.empty()) throw InputError(file + ": no [[finding]] entries");
  std::vector<Finding> out;
  for (const toml::value* v : tables) {
    const TomlTable t{*v, file, "[[finding]]"};
    t.allowOnly({"key", "scenario", "agent", "column", "epochs", "scale", "digits", "what"});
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
    const bool capped = f.column == "capped";  // 1 for an epoch that hit the cap
    const std::size_t col = t.column(capped ? "reached_goal" : f.column);
    const std::size_t epochCol = t.column("epoch");
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const double epoch = t.number(r, t.header[epochCol]);
      if (epoch < f.first || epoch > f.last) continue;
      const double v = t.number(r, t.header[col]);
      sum += capped ? 1.0 - v : v;
      ++n;
    }
    if (n == 0) throw InputError(f.where + ": no rows of " + path + " in epochs " + std::to_string(f.first) + "-" +
                                 std::to_string(f.last));
    out += define("finding", f.key, number(f.scale * sum / static_cast<double>(n), f.digits));
    out += define("finding", f.key + "-epochs",
                  f.first == f.last ? std::to_string(f.first) : std::to_string(f.first) + "--" + std::to_string(f.last));
  }
  return out;
}

std::string calibrationTex(const std::string& calibrationCsv) {
  const CsvTable t = readCsvTable(calibrationCsv);
  std::string out = header("Detector false-positive rates", calibrationCsv);
  std::map<std::string, std::pair<double, double>> range;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string variant = t.text(r, "variant");
    const std::string key = variant + "-" + number(t.number(r, "alpha"));
    const double rate = t.number(r, "rate");
    out += define("cal", key, number(rate));
    out += define("cal", key + "-ci", std::string("[") + number(t.number(r, "ci_low")) + ", " + number(t.number(r, "ci_high")) + "]");
    auto [pos, fresh] = range.emplace(variant, std::make_pair(rate, rate));
    if (!fresh) pos->second = {std::min(pos->second.first, rate), std::max(pos->second.second, rate)};
  }
  if (t.rows.empty()) throw InputError(calibrationCsv + ": no rows");
  for (const auto& [variant, mm] : range) {
    out += define("cal", variant + "-min", number(mm.first));
    out += define("cal", variant + "-max", number(mm.second));
  }
  out += define("cal", "trials", t.text(0, "trials"));
  out += define("cal", "window", t.text(0, "window"));
  return out;
}

}  // namespace twofacets::tex
