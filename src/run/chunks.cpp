#include "run/chunks.hpp"

#include <charconv>

#include "core/error.hpp"
#include "io/seal.hpp"
#include "run/output.hpp"

namespace twofacets {
namespace {

template <class T>
bool wholeNumber(std::string_view s, T& out) {
  if (s.empty() || s.front() == '+' || s.front() == '-') return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

std::string padded(std::uint64_t n) {
  std::string s = std::to_string(n);
  if (s.size() < 7) s.insert(0, 7 - s.size(), '0');
  return s;
}

}  // namespace

std::uint64_t chunkCount(SeedRange seeds, std::uint64_t size) {
  return (seeds.count() + size - 1) / size;
}

SeedRange chunkRange(SeedRange seeds, std::uint64_t size, std::uint64_t c) {
  const std::uint64_t start = seeds.first + c * size;
  // Written so that no sum can pass the range's last seed (which may be near 2^64).
  const std::uint64_t end = seeds.last - start < size ? seeds.last : start + (size - 1);
  return {start, end};
}

std::string chunkFileName(SeedRange chunk) { return padded(chunk.first) + "-" + padded(chunk.last) + ".csv"; }

std::optional<SeedRange> parseChunkFileName(std::string_view name) {
  constexpr std::string_view ext = ".csv";
  if (name.size() <= ext.size() || name.substr(name.size() - ext.size()) != ext) return std::nullopt;
  name.remove_suffix(ext.size());
  const auto dash = name.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  SeedRange r;
  if (!wholeNumber(name.substr(0, dash), r.first) || !wholeNumber(name.substr(dash + 1), r.last) || r.first > r.last)
    return std::nullopt;
  return r;
}

Shard parseShard(const std::string& text, const std::string& flag) {
  const std::string_view t(text);
  const auto slash = t.find('/');
  Shard s;
  if (slash == std::string_view::npos || !wholeNumber(t.substr(0, slash), s.index) ||
      !wholeNumber(t.substr(slash + 1), s.count))
    throw InputError(flag + " " + text + ": expected i/N with whole numbers 0 <= i < N");
  if (s.count == 0) throw InputError(flag + " " + text + ": the shard count N must be at least 1");
  if (s.index >= s.count) throw InputError(flag + " " + text + ": the shard index i must be less than N");
  return s;
}

std::vector<ChunkJob> shardJobs(std::size_t pairs, SeedRange seeds, std::uint64_t size, Shard shard) {
  std::vector<ChunkJob> jobs;
  const std::uint64_t perPair = chunkCount(seeds, size);
  for (std::size_t p = 0; p < pairs; ++p)
    for (std::uint64_t c = 0; c < perPair; ++c) {
      const std::uint64_t global = p * perPair + c;
      if (shard.takes(global)) jobs.push_back({p, global, chunkRange(seeds, size, c)});
    }
  return jobs;
}

std::optional<EpochRow> parseEpochRow(std::string_view line) {
  // scenario, agent, seed, epoch, maze, steps, reached_goal, estimation_error, detections,
  // temperature, learning_rate (kEpochsHeader).
  std::string_view field[11];
  std::size_t n = 0, start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == ',') {
      if (n == 11) return std::nullopt;
      field[n++] = line.substr(start, i - start);
      start = i + 1;
    }
  }
  if (n != 11) return std::nullopt;
  EpochRow r;
  r.scenario = field[0];
  r.agent = field[1];
  if (!wholeNumber(field[2], r.seed) || !wholeNumber(field[3], r.epoch)) return std::nullopt;
  return r;
}

namespace {

// Why `body` (the seal removed) is not the rows `spec` names, or "".
std::string bodyProblem(std::string_view text, const ChunkSpec& spec) {
  const std::string_view header = kEpochsHeader;
  if (text.substr(0, header.size()) != header || text.size() == header.size() || text[header.size()] != '\n')
    return "the header is not epochs.csv's";
  if (spec.epochs < 1) return "the scenario has no epochs";
  const std::uint64_t rows = spec.seeds.count() * static_cast<std::uint64_t>(spec.epochs);
  std::uint64_t row = 0;
  std::size_t pos = header.size() + 1;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const auto r = parseEpochRow(text.substr(pos, end - pos));
    pos = end + 1;
    if (!r) return "row " + std::to_string(row + 1) + " is malformed";
    if (row == rows) return "more than " + std::to_string(rows) + " rows";
    const std::uint64_t seed = spec.seeds.first + row / static_cast<std::uint64_t>(spec.epochs);
    const auto epoch = static_cast<int>(row % static_cast<std::uint64_t>(spec.epochs)) + 1;
    if (r->scenario != spec.scenario || r->agent != spec.agent)
      return "row " + std::to_string(row + 1) + " is not of " + spec.scenario + "/" + spec.agent;
    if (r->seed != seed || r->epoch != epoch)
      return "row " + std::to_string(row + 1) + " is seed " + std::to_string(r->seed) + " epoch " +
             std::to_string(r->epoch) + ", expected seed " + std::to_string(seed) + " epoch " + std::to_string(epoch);
    ++row;
  }
  if (row != rows) return std::to_string(row) + " rows, expected " + std::to_string(rows);
  return "";
}

}  // namespace

std::string_view checkedChunkBody(std::string_view text, const ChunkSpec& spec, const std::string& path) {
  const Unsealed u = unsealCsv(text, path, spec.paramsSha256, "this sweep's parameters (another run's chunk?)");
  if (const std::string problem = bodyProblem(u.body, spec); !problem.empty())
    throw InputError(path + ": " + problem);
  return u.body;
}

std::string chunkProblem(std::string_view text, const ChunkSpec& spec) {
  try {
    checkedChunkBody(text, spec, "chunk");
  } catch (const InputError& e) {
    const std::string what = e.what();
    return what.substr(std::string_view("chunk: ").size());
  }
  return "";
}

}  // namespace twofacets
