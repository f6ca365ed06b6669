#include "agent/protocol.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace twofacets::agent {

namespace {

using nlohmann::json;

// The columns epochs.csv always has (O1): an agent's own column may not take one of these names.
constexpr std::string_view kFixedColumns[] = {"scenario", "agent", "seed", "epoch", "maze", "steps",
                                              "reached_goal", "estimation_error", "detections", "temperature",
                                              "learning_rate"};

template <class T>
void appendNumber(std::string& out, T v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// nlohmann's parser without exceptions: a discarded value for text that is not one JSON value.
json parseJson(std::string_view line) { return json::parse(line.begin(), line.end(), nullptr, false); }

// "a string", "an array"; a number is quoted as itself.
std::string typeName(const json& v) {
  if (v.is_number()) return v.dump();
  const std::string name = v.type_name();
  return (name == "array" || name == "object" ? "an " : "a ") + name;
}

bool isFinite(const json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

// "'x' (the answer to hello has the keys protocol, columns)"
std::string unknownKey(const std::string& key, const char* answer, const char* keys) {
  return "unknown key '" + key + "' (the answer to " + answer + " has the keys " + keys + ")";
}

std::string columnNameProblem(const std::string& name) {
  if (name.empty() || name.size() > kMaxColumnName)
    return "must be 1 to " + std::to_string(kMaxColumnName) + " characters";
  if (name[0] < 'a' || name[0] > 'z') return "must start with a lower-case letter";
  for (const char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return "may hold only a-z, 0-9 and _";
  if (std::find(std::begin(kFixedColumns), std::end(kFixedColumns), name) != std::end(kFixedColumns))
    return "is a column epochs.csv always has";
  return {};
}

}  // namespace

std::string helloLine(const Hello& h) {
  nlohmann::ordered_json j;  // the keys in the order docs/agent-protocol.md lists them
  j["type"] = "hello";
  j["protocol"] = kProtocolVersion;
  j["scenario"] = h.scenario;
  j["states"] = h.states;
  j["actions"] = h.actions;
  j["discount"] = h.discount;
  return j.dump();
}

namespace {
// {"type":"<type>","<a>":x,"<b>":y}: the suite's messages of two whole numbers.
template <class T>
std::string twoNumbers(std::string_view type, std::string_view a, T x, std::string_view b, T y) {
  std::string out = R"({"type":")";
  out.append(type).append(R"(",")").append(a).append("\":");
  appendNumber(out, x);
  out.append(",\"").append(b).append("\":");
  appendNumber(out, y);
  out += '}';
  return out;
}
}  // namespace

std::string startLine(std::uint64_t seed, std::uint64_t agentSeed) {
  return twoNumbers("start", "seed", seed, "agent_seed", agentSeed);
}

std::string resetLine(int epoch, int state) { return twoNumbers("reset", "epoch", epoch, "state", state); }

std::string byeLine() { return R"({"type":"bye"})"; }

void stepLine(std::string& out, double reward, int state, bool terminated, bool truncated) {
  out.clear();
  out += R"({"type":"step","reward":)";
  appendNumber(out, reward);  // shortest round trip; a finite double's form is valid JSON
  out += R"(,"state":)";
  appendNumber(out, state);
  out += terminated ? R"(,"terminated":true)" : R"(,"terminated":false)";
  out += truncated ? R"(,"truncated":true})" : R"(,"truncated":false})";
}

ReadyOrViolation parseReady(std::string_view line) {
  const json j = parseJson(line);
  if (j.is_discarded()) return {std::nullopt, {"the answer to hello is not JSON"}};
  if (!j.is_object()) return {std::nullopt, {"the answer to hello is " + typeName(j) + ", not an object"}};
  if (!j.contains("protocol")) return {std::nullopt, {"the answer to hello lacks the key 'protocol'"}};
  Ready r;
  for (const auto& [key, v] : j.items()) {
    if (key == "protocol") {
      if (!v.is_number_integer()) return {std::nullopt, {"'protocol' is " + typeName(v) + ", not a whole number"}};
      if (v.get<long long>() != kProtocolVersion)
        return {std::nullopt, {"the agent speaks protocol " + v.dump() + ", this suite speaks protocol " +
                               std::to_string(kProtocolVersion)}};
    } else if (key == "columns") {
      if (!v.is_array()) return {std::nullopt, {"'columns' is " + typeName(v) + ", not an array of names"}};
      if (v.size() > kMaxColumns)
        return {std::nullopt, {"'columns' has " + std::to_string(v.size()) + " names, at most " +
                               std::to_string(kMaxColumns) + " are allowed"}};
      for (const auto& c : v) {
        if (!c.is_string()) return {std::nullopt, {"'columns' holds " + typeName(c) + ", not a name"}};
        const auto name = c.get<std::string>();
        if (const auto why = columnNameProblem(name); !why.empty())
          return {std::nullopt, {"the column name '" + name + "' " + why}};
        if (std::find(r.columns.begin(), r.columns.end(), name) != r.columns.end())
          return {std::nullopt, {"the column '" + name + "' is declared twice"}};
        r.columns.push_back(name);
      }
    } else {
      return {std::nullopt, {unknownKey(key, "hello", "protocol, columns")}};
    }
  }
  return {std::move(r), {}};
}

ActionOrViolation parseAction(std::string_view line, int actions) {
  // The compact form every example writes, read without building a document; anything else
  // takes the full parser below, which accepts it the same way.
  constexpr std::string_view kPrefix = R"({"action":)";
  if (line.size() > kPrefix.size() + 1 && line.substr(0, kPrefix.size()) == kPrefix && line.back() == '}') {
    const char* first = line.data() + kPrefix.size();
    const char* last = line.data() + line.size() - 1;
    int a = 0;
    const auto r = std::from_chars(first, last, a);
    if (r.ec == std::errc() && r.ptr == last && *first != '-' && !(*first == '0' && last - first > 1) && a < actions)
      return {a, {}};
  }
  const json j = parseJson(line);
  if (j.is_discarded()) return {-1, {"the answer is not JSON"}};
  if (!j.is_object()) return {-1, {"the answer is " + typeName(j) + ", not an object"}};
  if (!j.contains("action")) return {-1, {"the answer lacks the key 'action'"}};
  for (const auto& [key, v] : j.items())
    if (key != "action") return {-1, {unknownKey(key, "reset or a step", "action")}};
  const json& v = j["action"];
  const std::string range = "from 0 to " + std::to_string(actions - 1);
  if (!v.is_number_integer())
    return {-1, {v.is_number() ? "the action " + v.dump() + " is not a whole number " + range
                               : "the action is " + typeName(v) + ", not a whole number " + range}};
  const auto a = v.get<long long>();
  if (a < 0 || a >= actions) return {-1, {"the action " + v.dump() + " is not " + range}};
  return {static_cast<int>(a), {}};
}

ReportOrViolation parseEpochReport(std::string_view line, int states, const std::vector<std::string>& columns) {
  const json j = parseJson(line);
  if (j.is_discarded()) return {std::nullopt, {"the epoch report is not JSON"}};
  if (!j.is_object()) return {std::nullopt, {"the epoch report is " + typeName(j) + ", not an object"}};
  EpochReport r;
  r.extras.assign(columns.size(), std::numeric_limits<double>::quiet_NaN());
  for (const auto& [key, v] : j.items()) {
    if (key == "values") {
      if (!v.is_array()) return {std::nullopt, {"'values' is " + typeName(v) + ", not an array of numbers"}};
      if (v.size() != static_cast<std::size_t>(states))
        return {std::nullopt, {"'values' has " + std::to_string(v.size()) + " numbers, the maze has " +
                               std::to_string(states) + " states"}};
      r.values.reserve(v.size());
      for (std::size_t s = 0; s < v.size(); ++s) {
        if (!isFinite(v[s]))
          return {std::nullopt, {"'values' holds " + (v[s].is_number() ? v[s].dump() : typeName(v[s])) +
                                 " for state " + std::to_string(s) + ", not a finite number"}};
        r.values.push_back(v[s].get<double>());
      }
    } else if (key == "record") {
      if (!v.is_object()) return {std::nullopt, {"'record' is " + typeName(v) + ", not an object of numbers"}};
      for (const auto& [name, x] : v.items()) {
        if (x.is_null()) continue;  // not recorded this epoch
        if (!isFinite(x))
          return {std::nullopt, {"the record '" + name + "' is " + (x.is_number() ? x.dump() : typeName(x)) +
                                 ", not a finite number"}};
        const double d = x.get<double>();
        if (name == "detections") {
          if (!x.is_number_integer() || d < 0 || d > 2147483647)
            return {std::nullopt, {"the record 'detections' is " + x.dump() + ", not a whole number from 0 to 2147483647"}};
          r.detections = d;
        } else if (name == "temperature") {
          r.temperature = d;
        } else if (name == "learning_rate") {
          r.learningRate = d;
        } else if (const auto it = std::find(columns.begin(), columns.end(), name); it != columns.end()) {
          r.extras[static_cast<std::size_t>(it - columns.begin())] = d;
        } else {
          return {std::nullopt, {"the record '" + name +
                                 "' is neither detections, temperature, learning_rate nor a column the agent declared"}};
        }
      }
    } else {
      return {std::nullopt, {unknownKey(key, "the step that ends an epoch", "values, record")}};
    }
  }
  return {std::move(r), {}};
}

std::string quoteLine(std::string_view line) {
  std::string out;  // appended, not `"'" + std::string(...)`, which g++ 12 -O2 misreads (-Wrestrict)
  out += '\'';
  out.append(line.substr(0, kQuoteBytes));
  if (line.size() <= kQuoteBytes) return out += '\'';
  out += "...' (";
  out += std::to_string(line.size());
  out += " bytes)";
  return out;
}

}  // namespace twofacets::agent
