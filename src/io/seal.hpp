#pragma once
// O5-O7 (spec/algorithms.md): the seal every results file carries, so that a file which was cut
// short, edited, joined with another or made from other inputs is refused when it is read back,
// never silently used.
//
// A sealed CSV's text ends with one seal line:
//
//   # twofacets-seal v1 lines=<L> inputs=<I> sha256=<S>
//
// On disk that line is kept beside the file (O5a): NAME.csv holds the body alone, plain RFC 4180
// that pandas, R and Python's csv module read with their defaults, and NAME.csv.seal the seal
// line. The file layer (io/files.hpp, io/staged_files.hpp) splits the text when it writes and
// joins the two files when it reads, so every reader, hash and check sees the same text as when
// the line was the file's last: a changed byte of either file is still refused.
//
// L: the lines before the seal (the header included); I: 64 hex digits, the hash of what the
// file was made from (for sweep chunks and epochs.csv, the resolved parameters: runParamsSha256
// in run/identity.hpp); S: SHA-256 of every byte before " sha256=" (the body and the seal's own
// fields, so an edited count or inputs hash is found too).
//
// JSON documents (manifests) are sealed by core/json_seal.hpp.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace twofacets {

inline constexpr std::string_view kSealPrefix = "# twofacets-seal v1 ";

struct Seal {
  std::uint64_t lines = 0;
  std::string inputs;
  std::string sha256;
  bool operator==(const Seal&) const = default;
};

// `body` (complete lines, each ending in '\n') followed by its seal line.
std::string sealCsv(std::string body, std::string_view inputs);

// O5a: the sidecar of a CSV path ("epochs.csv" -> "epochs.csv.seal"); only paths ending in .csv
// have one.
inline constexpr std::string_view kSealSidecarSuffix = ".seal";
bool hasSealSidecar(std::string_view path);
// A sealed text cut into its body and its seal line (both ending in '\n'); nullopt when the
// last line is not a seal line.
struct SealSplit {
  std::string_view body;
  std::string_view sealLine;
};
std::optional<SealSplit> splitSealLine(std::string_view text);

struct Unsealed {
  std::string_view body;  // everything before the seal line
  Seal seal;
};
// Checks `text` (the whole file) against its seal. InputError "<origin>: <what is wrong>": no seal
// (cut short, or not written by twofacets), a malformed seal, a second seal inside (two files
// joined), a line count or a hash that does not match (edited).
Unsealed unsealCsv(std::string_view text, const std::string& origin);
// The same, and the inputs must be `expected`; `what` says whose ("the sweep's parameters").
Unsealed unsealCsv(std::string_view text, const std::string& origin, std::string_view expected,
                   const std::string& what);

// The hash of a list of facts, each "key=value" on a line, in the order given: what a derived
// file was made from. Backslashes and newlines in values are escaped, so no two lists of facts
// give the same text.
class InputsHash {
 public:
  InputsHash& add(std::string_view key, std::string_view value);
  std::string hex() const;

 private:
  std::string text_;
};

}  // namespace twofacets
