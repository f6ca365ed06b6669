#pragma once
// The one shape of a study (docs/adding-a-study.md). A study is a folder src/studies/<name>/
// holding its plan reader, its run, its tables and its report fragment, behind this interface;
// the registry (registry.cpp) lists them, and from it come the command line (`twofacets <name>
// run|tex`, cli/study_command.cpp, the same flags for every study), the make rules
// (reproduce/make/<name>.mk, included through the generated gen/studies.mk) and the report's
// sections (the generated gen/studies.tex inputs report/<name>.tex in the registry's order).
//
// `run` computes the study into --out: its points through the shared machinery (point.hpp:
// StudyContext, ensurePoint, shards O11), then its tables and manifest, all or nothing. `tex`
// reads those tables back (every seal and identity checked) and returns the report's files:
// \tfdef values, table rows and figure data, never sentences (those live in report/<name>.tex).
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/staged_files.hpp"

namespace twofacets::study {

// The flags of `twofacets <study> run`. Empty text means "not given".
struct RunFlags {
  std::string plan;      // --plan: the study's plan (default reproduce/<name>.toml)
  std::string figures;   // --figures: the figures plan whose pairs the study runs
  std::string claims;    // --claims: the claims file (default spec/claims.toml of --spec)
  std::string results;   // --results: a folder of the main job's runs (the studies that read them)
  std::string study;     // the study's name (the command), set by the command line
  std::string out;       // --out: the study's folder (required)
  std::string seeds;     // --seeds: "" the plan's, "test" its small set, or A-B
  std::string spec;      // --spec
  std::string shard;     // --shard i/N (O11)
  int threads = 0;
  std::size_t powerReplicates = 2000;
  bool powerGiven = false;  // --power-replicates was given (some plans hold their own)
  bool replace = false;     // --replace: the folder may hold another study or points of other inputs (O11a)
  // The study's own flags that were given, by name ("--triples"): a value's text, a switch's
  // "" (present when given), a repeatable flag's values in `lists`.
  std::map<std::string, std::string> options;
  std::map<std::string, std::vector<std::string>> lists;
  std::vector<std::string> argv;               // the command, for the manifests
};

// The flags of `twofacets <study> tex` (and `plan`).
struct TexFlags {
  std::string plan, figures, legends, spec;
  std::string study;    // --study: the folder `run` wrote
  std::string results;  // --results: the main job's results, for the studies that read them
  std::string out;      // --out: the report's generated folder (gen/)
};

// The shared flags a study reads; a flag it does not read is refused when given, so that none
// is silently ignored.
enum Uses : unsigned {
  kUsesFigures = 1u << 0,
  kUsesClaims = 1u << 1,
  kUsesResults = 1u << 2,
  kUsesShard = 1u << 3,
  kUsesPower = 1u << 4,
  kUsesSeeds = 1u << 5,
  kUsesPlanStep = 1u << 6,  // has a `plan` step: make variables for runs Makefile.paper makes itself
};

// A flag of the study's own, beside the shared ones.
struct StudyOption {
  enum Kind { kValue, kList, kSwitch };  // one value; repeatable, each with a value; no value
  StudyOption(std::string flag_, std::string help_, Kind kind_ = kValue, std::string needs_ = {})
      : flag(std::move(flag_)), help(std::move(help_)), kind(kind_), needs(std::move(needs_)) {}
  std::string flag;  // "--triples"
  std::string help;
  Kind kind = kValue;
  std::string needs;  // another of the study's own flags this one is refused without ("--agent-cmd"), or ""
};

class Study {
 public:
  virtual ~Study() = default;
  virtual std::string_view name() const = 0;     // the command and the folder: "sensitivity"
  virtual std::string_view summary() const = 0;  // one line for --help
  virtual unsigned uses() const = 0;             // Uses, or-ed
  virtual std::vector<StudyOption> options() const { return {}; }
  virtual void run(const RunFlags& flags) const = 0;
  virtual Files tex(const TexFlags& flags) const = 0;
  // The files of the `plan` step (kUsesPlanStep): make variables and figure scripts.
  virtual Files plan(const TexFlags& flags) const;
};

// O11a: refuses (InputError, one line) an OUT whose manifest.json is not one this study wrote
// (another study's, a run's), unless `replace`. Its points are checked as they are met
// (ensurePoint: a complete point of other inputs is refused the same way).
void requireStudyFolder(const std::string& out, const std::string& study, bool replace);

// Every study, in the report's order.
const std::vector<const Study*>& studies();
// The study named `name`, or nullptr.
const Study* findStudy(std::string_view name);

// gen/studies.mk (STUDY_NAMES and the fragments' includes) and gen/studies.tex (the sections'
// \input lines), from the registry.
Files registryFiles();

}  // namespace twofacets::study
