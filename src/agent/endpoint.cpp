#include "agent/endpoint.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace twofacets::agent {

namespace {

// The suite's messages are flat objects of strings, numbers and booleans (docs/agent-protocol.md),
// so a reader of exactly that is enough, and costs the agent far less than a general parser.
struct Field {
  std::string_view key;
  std::string_view text;  // a string's contents, or a number's or a literal's text
  bool isString = false;
};

bool parseFlat(std::string_view s, std::vector<Field>& out) {
  out.clear();
  std::size_t i = 0;
  auto ws = [&] {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
  };
  auto str = [&](std::string_view& v) {
    if (i >= s.size() || s[i] != '"') return false;
    const std::size_t start = ++i;
    while (i < s.size() && s[i] != '"') {
      if (s[i] == '\\') return false;  // the suite never escapes: its strings are names
      ++i;
    }
    if (i >= s.size()) return false;
    v = s.substr(start, i - start);
    ++i;
    return true;
  };
  ws();
  if (i >= s.size() || s[i++] != '{') return false;
  ws();
  if (i < s.size() && s[i] == '}') return ++i, ws(), i == s.size();
  for (;;) {
    Field f;
    ws();
    if (!str(f.key)) return false;
    ws();
    if (i >= s.size() || s[i++] != ':') return false;
    ws();
    if (i < s.size() && s[i] == '"') {
      if (!str(f.text)) return false;
      f.isString = true;
    } else {
      const std::size_t start = i;
      while (i < s.size() && s[i] != ',' && s[i] != '}' && s[i] != ' ') ++i;
      f.text = s.substr(start, i - start);
      if (f.text.empty()) return false;
    }
    out.push_back(f);
    ws();
    if (i >= s.size()) return false;
    if (s[i] == ',') {
      ++i;
      continue;
    }
    if (s[i++] != '}') return false;
    ws();
    return i == s.size();
  }
}

template <class T>
bool number(std::string_view t, T& v) {
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool boolean(std::string_view t, bool& v) {
  if (t == "true") return v = true, true;
  if (t == "false") return v = false, true;
  return false;
}

template <class T>
void appendNumber(std::string& out, T v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

bool writeAll(int fd, std::string_view s) {
  while (!s.empty()) {
    const ssize_t n = ::write(fd, s.data(), s.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    s.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

std::optional<SuiteMessage> parseSuiteMessage(std::string_view line, std::string& why) {
  std::vector<Field> fields;
  if (!parseFlat(line, fields)) return why = "not a flat JSON object", std::nullopt;
  auto find = [&](std::string_view key) -> const Field* {
    for (const auto& f : fields)
      if (f.key == key) return &f;
    return nullptr;
  };
  const Field* type = find("type");
  if (!type || !type->isString) return why = "no \"type\"", std::nullopt;
  SuiteMessage m;
  bool ok = true;
  auto need = [&](std::string_view key, auto& v) {
    const Field* f = find(key);
    if (!f || f->isString || !number(f->text, v)) ok = false;
  };
  auto needBool = [&](std::string_view key, bool& v) {
    const Field* f = find(key);
    if (!f || f->isString || !boolean(f->text, v)) ok = false;
  };
  if (type->text == "step") {
    m.type = SuiteMessage::Type::Step;
    need("reward", m.reward);
    need("state", m.state);
    needBool("terminated", m.terminated);
    needBool("truncated", m.truncated);
  } else if (type->text == "reset") {
    m.type = SuiteMessage::Type::Reset;
    need("epoch", m.epoch);
    need("state", m.state);
  } else if (type->text == "start") {
    m.type = SuiteMessage::Type::Start;
    need("seed", m.seed);
    need("agent_seed", m.agentSeed);
  } else if (type->text == "hello") {
    m.type = SuiteMessage::Type::Hello;
    need("protocol", m.protocol);
    need("states", m.hello.states);
    need("actions", m.hello.actions);
    need("discount", m.hello.discount);
    const Field* sc = find("scenario");
    if (!sc || !sc->isString) ok = false;
    else m.hello.scenario = std::string(sc->text);
  } else if (type->text == "bye") {
    m.type = SuiteMessage::Type::Bye;
  } else {
    return why = "unknown type '" + std::string(type->text) + "'", std::nullopt;
  }
  if (!ok) return why = "a field of '" + std::string(type->text) + "' is missing or malformed", std::nullopt;
  return m;
}

std::string readyLine(const std::vector<std::string>& columns) {
  std::string out = R"({"protocol":)" + std::to_string(kProtocolVersion);
  if (!columns.empty()) {
    out += R"(,"columns":[)";
    for (std::size_t i = 0; i < columns.size(); ++i) out += (i ? ",\"" : "\"") + columns[i] + "\"";
    out += ']';
  }
  out += '}';
  return out;
}

std::string actionLine(int action) {
  std::string out = R"({"action":)";
  appendNumber(out, action);
  out += '}';
  return out;
}

std::string reportLine(const EpochReport& r, const std::vector<std::string>& columns) {
  std::string out = "{";
  if (!r.values.empty()) {
    out += R"("values":[)";
    for (std::size_t i = 0; i < r.values.size(); ++i) {
      if (i) out += ',';
      appendNumber(out, r.values[i]);
    }
    out += ']';
  }
  std::string record;
  auto add = [&](const std::string& name, double v) {
    if (std::isnan(v)) return;
    record += (record.empty() ? "\"" : ",\"") + name + "\":";
    appendNumber(record, v);
  };
  if (r.detections >= 0) add("detections", r.detections);
  add("temperature", r.temperature);
  add("learning_rate", r.learningRate);
  for (std::size_t c = 0; c < columns.size() && c < r.extras.size(); ++c) add(columns[c], r.extras[c]);
  if (!record.empty()) out += std::string(out.size() > 1 ? "," : "") + R"("record":{)" + record + "}";
  out += '}';
  return out;
}

int serve(Policy& policy, int in, int out) {
  std::vector<char> buf(std::size_t{64} << 10);
  std::size_t begin = 0, end = 0;
  std::vector<std::string> columns;
  std::string answer;
  auto fail = [](const std::string& why) {
    std::fprintf(stderr, "agent: %s\n", why.c_str());
    return 2;
  };
  for (;;) {
    const char* nl = static_cast<const char*>(std::memchr(buf.data() + begin, '\n', end - begin));
    if (!nl) {
      if (begin > 0) {
        std::memmove(buf.data(), buf.data() + begin, end - begin);
        end -= begin;
        begin = 0;
      }
      if (end == buf.size()) {
        if (buf.size() > kMaxLineBytes) return fail("a line of the suite is too long");
        buf.resize(buf.size() * 2);
      }
      const ssize_t n = ::read(in, buf.data() + end, buf.size() - end);
      if (n == 0) return 0;  // the suite is gone: nothing more to answer
      if (n < 0) {
        if (errno == EINTR) continue;
        return fail(std::string("cannot read the suite's messages: ") + std::strerror(errno));
      }
      end += static_cast<std::size_t>(n);
      continue;
    }
    const std::string_view line(buf.data() + begin, static_cast<std::size_t>(nl - (buf.data() + begin)));
    begin = static_cast<std::size_t>(nl - buf.data()) + 1;
    std::string why;
    const auto m = parseSuiteMessage(line, why);
    if (!m) return fail(why + ": " + std::string(line.substr(0, kQuoteBytes)));
    answer.clear();
    switch (m->type) {
      case SuiteMessage::Type::Hello:
        if (m->protocol != kProtocolVersion)
          return fail("the suite speaks protocol " + std::to_string(m->protocol) + ", this agent " +
                      std::to_string(kProtocolVersion));
        columns = policy.hello(m->hello);
        answer = readyLine(columns);
        break;
      case SuiteMessage::Type::Start: policy.start(m->seed, m->agentSeed); continue;
      case SuiteMessage::Type::Reset: answer = actionLine(policy.reset(m->epoch, m->state)); break;
      case SuiteMessage::Type::Step:
        answer = m->terminated || m->truncated ? reportLine(policy.end(m->reward, m->state, m->terminated), columns)
                                               : actionLine(policy.step(m->reward, m->state));
        break;
      case SuiteMessage::Type::Bye: return 0;
    }
    answer += '\n';
    if (!writeAll(out, answer)) return fail(std::string("cannot write an answer: ") + std::strerror(errno));
  }
}

}  // namespace twofacets::agent
