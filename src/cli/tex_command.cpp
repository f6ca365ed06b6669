// twofacets tex: the generated parts of the report (report/report.tex), written from the
// results, the plan and the spec so the report's text holds no typed-in number. Each
// subcommand computes all its files first and then writes them atomically.
#include <filesystem>
#include <optional>

#include "claims/claims_file.hpp"
#include "claims/report.hpp"
#include "claims/views_tex.hpp"
#include "cli/commands.hpp"
#include "io/files.hpp"
#include "io/seal.hpp"
#include "io/staged_files.hpp"
#include "cli/common_flags.hpp"
#include "core/error.hpp"
#include "run/output.hpp"
#include "run/plan.hpp"
#include "tex/claims_table.hpp"
#include "tex/discussion.hpp"
#include "tex/figures.hpp"
#include "tex/findings.hpp"
#include "io/latex.hpp"
#include "tex/provenance.hpp"
#include "tex/register_table.hpp"

namespace twofacets::cli {

namespace {

struct TexOptions {
  std::string out, spec, figures = "reproduce/figures.toml", legends = "report/legends.toml";
  std::string verdicts, claims, aa, registerFile, versions, command, date, findings, results, study;
  std::vector<std::string> calibration;
  std::vector<std::string> manifests, values;
  std::string facets, confirm, shares;
};

std::string withHeader(const std::string& what, const std::string& inputs, const std::string& body) {
  return tex::header(what, inputs) + body;
}

}  // namespace

Action addTex(CLI::App& app) {
  auto o = std::make_shared<TexOptions>();
  auto* cmd = app.add_subcommand("tex", "Write the report's generated LaTeX (tables, macros, figure scripts) from the results");
  cmd->require_subcommand(1);
  auto outOption = [o](CLI::App* c) {
    c->add_option("--out", o->out, "Output folder (created if missing)")->required();
  };
  auto* figures = cmd->add_subcommand("figures", "plan.mk, figures.tex and fig/*.gp, fig/maze-*.dat from the figures' plan");
  figures->add_option("--figures", o->figures, "Plan file")->capture_default_str();
  figures->add_option("--legends", o->legends, "Legend labels per agent preset")->capture_default_str();
  addSpecFlag(figures, o->spec);
  outOption(figures);
  auto* claimsCmd = cmd->add_subcommand("claims", "claims.tex, claims-table.tex (and aa-table.tex) from the verdicts");
  claimsCmd->add_option("--verdicts", o->verdicts, "Verdicts CSV written by `twofacets claims`")->required();
  addClaimsFlag(claimsCmd, o->claims, "Claims file (default: spec/claims.toml of --spec)");
  claimsCmd->add_option("--aa", o->aa, "A-vs-A CSV written by `twofacets aa`");
  addSpecFlag(claimsCmd, o->spec, "Spec folder");
  outOption(claimsCmd);
  auto* reg = cmd->add_subcommand("register", "register.tex, register-table.tex from the ambiguity register's summary");
  reg->add_option("--register", o->registerFile, "Register (default: ambiguities.md of --spec)");
  addSpecFlag(reg, o->spec, "Spec folder");
  outOption(reg);
  auto* prov = cmd->add_subcommand("provenance", "provenance*.tex from the runs' manifests and package versions");
  prov->add_option("--manifest", o->manifests, "A run's manifest.json (epochs.csv beside it); repeatable")->required();
  prov->add_option("--versions", o->versions, "File of 'package version' lines");
  prov->add_option("--command", o->command, "The command that built the report")->required();
  prov->add_option("--date", o->date, "The date to print")->required();
  prov->add_option("--value", o->values, "NAME=value, a setting the report quotes; repeatable");
  outOption(prov);
  auto* find = cmd->add_subcommand("findings", "findings.tex: the numbers the audit findings quote");
  find->add_option("--findings", o->findings, "Findings file (report/findings.toml)")->required();
  addResultsFlag(find, o->results);
  find->add_option("--calibration", o->calibration, "`twofacets calibrate` CSV files (the default mix of scales first)")
      ->required()
      ->allow_extra_args();
  outOption(find);
  auto* disc = cmd->add_subcommand("discussion", "discussion.tex, discussion-table.tex: the claims by facet of the thesis");
  disc->add_option("--facets", o->facets, "Facets file (report/facets.toml)")->required();
  disc->add_option("--verdicts", o->verdicts, "Verdicts CSV written by `twofacets claims`")->required();
  disc->add_option("--confirm", o->confirm, "confirm-verdicts.csv of `twofacets sensitivity`");
  disc->add_option("--shares", o->shares, "shares.csv of `twofacets robustness`");
  outOption(disc);

  return [=]() -> int {
    const std::string spec = specDir(o->spec);
    tex::Files files;
    if (figures->parsed()) {
      const Plan plan = loadPlan(o->figures, spec);
      files = tex::figureFiles(plan, tex::readLegends(o->legends), o->legends, spec);
    } else if (claimsCmd->parsed()) {
      const std::string claimsFile = claimsPath(o->claims, spec);
      // The paper's tables from the paper's family; the textbook's family in a table of its own.
      const auto all = claims::readClaimsFile(claimsFile);
      const auto claims = claims::paperFamily(all);
      const auto allVerdicts = twofacets::readCsvTable(o->verdicts);
      const auto verdicts = tex::familyRows(allVerdicts, claims::kPaperFamily);
      std::optional<twofacets::CsvTable> aa;
      if (!o->aa.empty()) aa = twofacets::readCsvTable(o->aa);
      const auto t = tex::claimsTex(claims, verdicts, aa ? &*aa : nullptr);
      const std::string inputs = o->verdicts + " and " + claimsFile;
      files["claims.tex"] = withHeader("Verdicts, one entry per claim", inputs, t.defs);
      files["claims-table.tex"] = withHeader("Rows of the claims table", inputs, t.table);
      auto textbook = all;
      std::erase_if(textbook.claims, [](const claims::Claim& c) { return c.family != claims::kTextbookFamily; });
      files["claims-textbook-table.tex"] =
          withHeader("Rows of the textbook claims table", inputs, tex::textbookTableTex(textbook, allVerdicts));
      if (aa) files["aa-table.tex"] = withHeader("Rows of the A-vs-A table", o->aa, t.aa);
      // The verdicts changed by issue 21's rule and the per-seed panels (claims/views_tex.hpp).
      const std::string json = claims::sidecarPath(o->verdicts);
      const auto views = claims::claimsViewsTex(all, allVerdicts, unsealCsv(readFileText(o->verdicts), o->verdicts).seal.inputs,
                                                readFileText(json), json);
      files["claims.tex"] += views.defs;
      files["verdict-changes.tex"] = withHeader("Rows of the verdict-change table", inputs, views.changes);
      files["fig/claims-views.csv"] = sealCsv(views.data, InputsHash().add("format", "twofacets tex claims views v1")
                                                              .add("claims_sha256", sha256File(json)).hex());
      files["fig/claims-views-panels.gp"] = views.panels;
    } else if (reg->parsed()) {
      const std::string file = o->registerFile.empty() ? spec + "/ambiguities.md" : o->registerFile;
      const auto t = tex::registerTex(readFileText(file, kSpecFileLimit), file);
      files["register.tex"] = withHeader("The register's size", file, t.defs);
      files["register-table.tex"] = withHeader("Rows of the register summary", file, t.table);
    } else if (prov->parsed()) {
      tex::ProvenanceInput in{o->manifests, o->versions.empty() ? "" : readFileText(o->versions, kSpecFileLimit), o->command, o->date, o->values};
      const auto t = tex::provenanceTex(in);
      files["provenance.tex"] = withHeader("Provenance", "the runs' manifests", t.defs);
      files["provenance-runs.tex"] = withHeader("Rows: runs", "the runs' manifests", t.runs);
      files["provenance-commands.tex"] = withHeader("Items: commands", "the runs' manifests", t.commands);
      files["provenance-versions.tex"] = withHeader("Rows: packages", o->versions, t.versions);
    } else if (find->parsed()) {
      files["findings.tex"] =
          tex::findingsTex(o->findings, o->results) + tex::calibrationTex(o->calibration);
    }
    if (disc->parsed()) {
      std::optional<twofacets::CsvTable> confirm, shares;
      if (!o->confirm.empty()) confirm = twofacets::readCsvTable(o->confirm);
      if (!o->shares.empty()) shares = twofacets::readCsvTable(o->shares);
      const auto t = tex::discussionTex(tex::readFacets(o->facets), o->facets, twofacets::readCsvTable(o->verdicts), confirm,
                                        shares);
      const std::string inputs = o->facets + ", " + o->verdicts + (confirm ? ", " + o->confirm : "") +
                                 (shares ? ", " + o->shares : "");
      files["discussion.tex"] = withHeader("Discussion: the claims by facet", inputs, t.defs);
      files["discussion-table.tex"] = withHeader("Rows of the facets table", inputs, t.table);
    }
    writeFiles(o->out, files);
    return 0;
  };
}

}  // namespace twofacets::cli
