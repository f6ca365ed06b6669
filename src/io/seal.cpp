#include "io/seal.hpp"

#include "io/json_seal.hpp"

#include <charconv>

#include "core/error.hpp"
#include "io/files.hpp"

namespace twofacets {
namespace {

constexpr std::string_view kSha = " sha256=";

bool isHex64(std::string_view s) {
  if (s.size() != 64) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

std::uint64_t countLines(std::string_view body) {
  std::uint64_t n = 0;
  for (char c : body) n += c == '\n';
  return n;
}

// "lines=L inputs=I" into the seal; false if it is not exactly that.
bool parseFields(std::string_view fields, Seal& s) {
  constexpr std::string_view lines = "lines=", inputs = " inputs=";
  if (fields.substr(0, lines.size()) != lines) return false;
  fields.remove_prefix(lines.size());
  const auto sp = fields.find(' ');
  if (sp == std::string_view::npos || sp == 0 || (fields.front() == '0' && sp != 1)) return false;
  const auto [p, ec] = std::from_chars(fields.data(), fields.data() + sp, s.lines);
  if (ec != std::errc() || p != fields.data() + sp) return false;
  fields.remove_prefix(sp);
  if (fields.substr(0, inputs.size()) != inputs) return false;
  fields.remove_prefix(inputs.size());
  if (!isHex64(fields)) return false;
  s.inputs = std::string(fields);
  return true;
}

}  // namespace

bool hasSealSidecar(std::string_view path) {
  constexpr std::string_view csv = ".csv";
  return path.size() > csv.size() && path.substr(path.size() - csv.size()) == csv;
}

std::optional<SealSplit> splitSealLine(std::string_view text) {
  if (text.empty() || text.back() != '\n') return std::nullopt;
  const auto start = text.rfind('\n', text.size() - 2);
  const std::size_t at = start == std::string_view::npos ? 0 : start + 1;
  if (text.substr(at, kSealPrefix.size()) != kSealPrefix) return std::nullopt;
  return SealSplit{text.substr(0, at), text.substr(at)};
}

std::string sealCsv(std::string body, std::string_view inputs) {
  if (!isHex64(inputs)) throw std::logic_error("sealCsv: inputs is not a 64-digit hex hash");
  if (!body.empty() && body.back() != '\n') throw std::logic_error("sealCsv: the body's last line has no newline");
  const std::uint64_t lines = countLines(body);
  body += kSealPrefix;
  body += "lines=" + std::to_string(lines) + " inputs=";
  body += inputs;
  const std::string sha = sha256Hex(body);
  body += kSha;
  body += sha;
  body += '\n';
  return body;
}

Unsealed unsealCsv(std::string_view text, const std::string& origin) {
  auto fail = [&](const std::string& why) -> Unsealed { throw InputError(origin + ": " + why); };
  if (text.empty()) return fail("empty file (no header, no seal)");
  if (text.back() != '\n') return fail("cut short: the last line has no newline and no seal");
  const auto start = text.rfind('\n', text.size() - 2);
  const std::size_t sealAt = start == std::string_view::npos ? 0 : start + 1;
  const std::string_view line = text.substr(sealAt, text.size() - 1 - sealAt);
  if (line.substr(0, kSealPrefix.size()) != kSealPrefix)
    return fail("no seal line (cut short, or not written by twofacets; on disk a CSV's seal line is NAME.csv.seal beside it)");
  const auto shaAt = line.rfind(kSha);
  Seal s;
  if (shaAt == std::string_view::npos || !parseFields(line.substr(kSealPrefix.size(), shaAt - kSealPrefix.size()), s) ||
      !isHex64(line.substr(shaAt + kSha.size())))
    return fail("malformed seal line '" + std::string(line.substr(0, 200)) + "'");
  s.sha256 = std::string(line.substr(shaAt + kSha.size()));
  const std::string_view body = text.substr(0, sealAt);
  // A seal inside the body is the end of another file: two files were joined.
  for (std::size_t pos = 0, n = 1; pos < body.size(); ++n) {
    const auto end = body.find('\n', pos);
    if (body.substr(pos, kSealPrefix.size()) == kSealPrefix)
      return fail("line " + std::to_string(n) + " is a seal line inside the file (two files joined?)");
    pos = end + 1;
  }
  const std::uint64_t lines = countLines(body);
  if (lines != s.lines)
    return fail(std::to_string(lines) + " lines before the seal, the seal says " + std::to_string(s.lines) +
                " (lines added or removed after it was written)");
  if (sha256Hex(text.substr(0, sealAt + shaAt)) != s.sha256)
    return fail("the content does not match its seal (edited after it was written)");
  return {body, s};
}

Unsealed unsealCsv(std::string_view text, const std::string& origin, std::string_view expected,
                   const std::string& what) {
  Unsealed u = unsealCsv(text, origin);
  if (u.seal.inputs != expected)
    throw InputError(origin + ": made from other inputs than " + what + " (seal inputs " + u.seal.inputs.substr(0, 12) +
                     "..., expected " + std::string(expected.substr(0, 12)) + "...)");
  return u;
}

InputsHash& InputsHash::add(std::string_view key, std::string_view value) {
  auto escaped = [&](std::string_view s) {
    for (char c : s)
      if (c == '\\') text_ += "\\\\";
      else if (c == '\n') text_ += "\\n";
      else if (c == '=') text_ += "\\=";
      else text_ += c;
  };
  escaped(key);
  text_ += '=';
  escaped(value);
  text_ += '\n';
  return *this;
}

std::string InputsHash::hex() const { return sha256Hex(text_); }

std::string sealJson(nlohmann::ordered_json document) {
  if (!document.is_object()) throw std::logic_error("sealJson: not an object");
  document.erase("seal");
  const std::string sha = sha256Hex(document.dump());
  document["seal"] = sha;
  return document.dump(2) + "\n";
}

nlohmann::ordered_json unsealJson(std::string_view text, const std::string& origin) {
  nlohmann::ordered_json j;
  try {
    // Refused while parsing: the dump below recurses once a level, and 400 kB of '[' overflowed
    // the stack (tests/data/fuzz/seal/deep_json). Manifests nest 4 deep.
    using Json = nlohmann::ordered_json;
    j = Json::parse(text, [&](int depth, Json::parse_event_t, Json&) {
      if (depth > 64) throw InputError(origin + ": nested more than 64 deep (not a manifest)");
      return true;
    });
  } catch (const nlohmann::json::exception& e) {
    const std::string what = e.what();
    throw InputError(origin + ": not JSON (cut short or edited?): " + what.substr(0, what.find('\n')));
  }
  if (!j.is_object() || !j.contains("seal") || !j["seal"].is_string())
    throw InputError(origin + ": no seal (not written by this version of twofacets, or edited)");
  const std::string sha = j["seal"].get<std::string>();
  j.erase("seal");
  if (sha256Hex(j.dump()) != sha) throw InputError(origin + ": the content does not match its seal (edited after it was written)");
  return j;
}

}  // namespace twofacets
