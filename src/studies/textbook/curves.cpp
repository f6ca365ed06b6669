#include "studies/textbook/curves.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "io/number.hpp"
#include "stats/descriptive.hpp"
#include "io/csv_table.hpp"

namespace twofacets::textbook {

const CurvePoint& TextbookCurve::at(long long step) const {
  for (const auto& p : points)
    if (p.step == step) return p;
  throw InputError("curves of " + scenario + "/" + agent + ": no row for step " + std::to_string(step));
}

TextbookCurve computeTextbookCurve(const twofacets::StepTable& table, long long every, double confidence) {
  const std::size_t n = table.seeds.size();
  if (n < 2) throw InputError(table.path + ": " + std::to_string(n) + " seed(s); the curves' bands need at least 2");
  if (every < 1 || table.steps % every != 0)
    throw std::invalid_argument("textbook curves: every must divide the steps");
  const double t = boost::math::quantile(boost::math::students_t(static_cast<double>(n - 1)), (1 + confidence) / 2);
  for (std::size_t s = 1; s < n; ++s)
    if (table.seeds[s] != table.seeds[0] + s) throw InputError(table.path + ": the seeds are not one range A-B");
  TextbookCurve curve{table.scenario, table.agent, table.seeds.front(), table.seeds.back(), {}};
  std::vector<double> values(n);
  for (long long step = every; step <= table.steps; step += every) {
    for (std::size_t s = 0; s < n; ++s) values[s] = table.at(s, step);
    const double m = stats::mean(values);
    const double half = t * std::sqrt(stats::sampleVariance(values) / static_cast<double>(n));
    curve.points.push_back({step, m, m - half, m + half});
  }
  return curve;
}

std::string curvesFileName(const std::string& scenario) { return scenario + ".csv"; }

std::string curvesInputs(const TextbookPlan& plan, const std::string& scenario, const std::vector<std::string>& stepsSha256) {
  InputsHash h;
  h.add("format", kTextbookCurvesFormat).add("plan_sha256", plan.sha256).add("every", std::to_string(plan.every));
  h.add("scenario", scenario);
  for (std::size_t i = 0; i < plan.agents.size() && i < stepsSha256.size(); ++i)
    h.add("steps_sha256." + plan.agents[i], stepsSha256[i]);
  return h.hex();
}

std::string textbookCurvesCsv(const std::vector<TextbookCurve>& curves, const std::string& inputs) {
  std::string out = std::string(kTextbookCurvesHeader) + "\n";
  for (const auto& c : curves)
    for (const auto& p : c.points)
      out += c.scenario + "," + c.agent + "," + std::to_string(c.firstSeed) + "," + std::to_string(c.lastSeed) + "," +
             std::to_string(p.step) + "," +
             formatDouble(p.mean) + "," + formatDouble(p.low) + "," + formatDouble(p.high) + "\n";
  return sealCsv(std::move(out), inputs);
}

std::vector<TextbookCurve> readTextbookCurves(const std::string& path, const std::string& inputs, const TextbookPlan& plan,
                                              const std::string& scenario) {
  const std::string text = readFileText(path);
  const auto unsealed = unsealCsv(text, path, inputs, "the plan's and the steps files' (textbook-curves)");
  const twofacets::CsvTable table = twofacets::csvTableOf(std::string(unsealed.body), path);
  if (table.header != std::vector<std::string>{"scenario", "agent", "first_seed", "last_seed", "step", "mean", "low", "high"})
    throw InputError(path + ":1: header is not '" + std::string(kTextbookCurvesHeader) + "'");
  const long long budget = plan.scenario(scenario).budget;
  const auto perAgent = static_cast<std::size_t>(budget / plan.every);
  if (table.rows.size() != perAgent * plan.agents.size())
    throw InputError(path + ": " + std::to_string(table.rows.size()) + " rows, expected " +
                     std::to_string(perAgent * plan.agents.size()) + " (" + std::to_string(perAgent) + " steps for each of " +
                     std::to_string(plan.agents.size()) + " agents)");
  std::vector<TextbookCurve> out;
  std::size_t r = 0;
  for (const auto& agent : plan.agents) {
    TextbookCurve c{scenario, agent, 0, 0, {}};
    for (std::size_t k = 0; k < perAgent; ++k, ++r) {
      const long long step = static_cast<long long>(k + 1) * plan.every;
      if (table.text(r, "scenario") != scenario || table.text(r, "agent") != agent ||
          table.text(r, "step") != std::to_string(step))
        throw InputError(table.where(r) + ": expected the row of " + scenario + "/" + agent + " at step " + std::to_string(step));
      const std::string first = table.text(r, "first_seed"), last = table.text(r, "last_seed");
      const CurvePoint p{step, table.number(r, "mean"), table.number(r, "low"), table.number(r, "high")};
      if (!std::isfinite(p.mean) || !std::isfinite(p.low) || !std::isfinite(p.high) || !(p.low <= p.mean && p.mean <= p.high))
        throw InputError(table.where(r) + ": expected finite numbers with low <= mean <= high");
      if (k == 0) {
        const SeedRange range = parseSeedRange(first + "-" + last, table.where(r) + ": first_seed-last_seed");
        if (range.count() < 2) throw InputError(table.where(r) + ": fewer than 2 seeds");
        c.firstSeed = range.first;
        c.lastSeed = range.last;
      } else if (first != std::to_string(c.firstSeed) || last != std::to_string(c.lastSeed)) {
        throw InputError(table.where(r) + ": the seeds differ between rows of " + scenario + "/" + agent);
      }
      c.points.push_back(p);
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace twofacets::textbook
