// The agent protocol as text (src/agent/protocol.hpp, src/agent/endpoint.hpp, docs/agent-protocol.md):
// the suite's lines, every refusal of an answer, the agent side's reader and writer, and the
// command's words and agent file (src/agent/command.hpp).
#include "agent/protocol.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "agent/command.hpp"
#include "agent/endpoint.hpp"
#include "test_util.hpp"

namespace twofacets::agent {
namespace {

TEST(AgentProtocol, SuiteLinesAreTheDocumentedOnes) {
  EXPECT_EQ(helloLine({"S1", 49, 4, 0.999}),
            R"({"type":"hello","protocol":1,"scenario":"S1","states":49,"actions":4,"discount":0.999})");
  EXPECT_EQ(startLine(3, 18446744073709551615ULL), R"({"type":"start","seed":3,"agent_seed":18446744073709551615})");
  EXPECT_EQ(resetLine(1, 8), R"({"type":"reset","epoch":1,"state":8})");
  std::string line;
  stepLine(line, -2, 8, false, false);
  EXPECT_EQ(line, R"({"type":"step","reward":-2,"state":8,"terminated":false,"truncated":false})");
  stepLine(line, 10, 40, true, false);
  EXPECT_EQ(line, R"({"type":"step","reward":10,"state":40,"terminated":true,"truncated":false})");
  stepLine(line, 0.1, 2, false, true);
  EXPECT_EQ(line, R"({"type":"step","reward":0.1,"state":2,"terminated":false,"truncated":true})");
  EXPECT_EQ(byeLine(), R"({"type":"bye"})");
}

TEST(AgentProtocol, TheAgentSideReadsEverySuiteLine) {
  std::string why;
  auto hello = parseSuiteMessage(helloLine({"S2", 49, 4, 0.999}), why);
  ASSERT_TRUE(hello) << why;
  EXPECT_EQ(hello->type, SuiteMessage::Type::Hello);
  EXPECT_EQ(hello->protocol, kProtocolVersion);
  EXPECT_EQ(hello->hello.scenario, "S2");
  EXPECT_EQ(hello->hello.states, 49);
  EXPECT_EQ(hello->hello.discount, 0.999);
  auto start = parseSuiteMessage(startLine(7, 18446744073709551615ULL), why);
  ASSERT_TRUE(start);
  EXPECT_EQ(start->seed, 7u);
  EXPECT_EQ(start->agentSeed, 18446744073709551615ULL);
  std::string line;
  stepLine(line, -2.5, 12, false, true);
  auto step = parseSuiteMessage(line, why);
  ASSERT_TRUE(step);
  EXPECT_EQ(step->reward, -2.5);
  EXPECT_EQ(step->state, 12);
  EXPECT_FALSE(step->terminated);
  EXPECT_TRUE(step->truncated);
  // Keys a later minor version adds are ignored; white space is allowed.
  auto extra = parseSuiteMessage(R"( { "type" : "reset", "epoch": 2, "state": 5, "new": "x" } )", why);
  ASSERT_TRUE(extra) << why;
  EXPECT_EQ(extra->epoch, 2);
  EXPECT_FALSE(parseSuiteMessage(R"({"type":"reset","epoch":2})", why));
  EXPECT_FALSE(parseSuiteMessage(R"({"type":"warp"})", why));
  EXPECT_FALSE(parseSuiteMessage("not json", why));
}

TEST(AgentProtocol, ReadyAnswers) {
  auto ok = parseReady(R"({"protocol":1,"columns":["epsilon","alarms_2"]})");
  ASSERT_TRUE(ok.ready) << ok.violation.what;
  EXPECT_EQ(ok.ready->columns, (std::vector<std::string>{"epsilon", "alarms_2"}));
  EXPECT_TRUE(parseReady(readyLine({})).ready);
  EXPECT_EQ(parseReady(readyLine({"a", "b"})).ready->columns.size(), 2u);
  auto why = [](std::string_view line) { return parseReady(line).violation.what; };
  EXPECT_EQ(why("hello"), "the answer to hello is not JSON");
  EXPECT_EQ(why("[1]"), "the answer to hello is an array, not an object");
  EXPECT_EQ(why("{}"), "the answer to hello lacks the key 'protocol'");
  EXPECT_EQ(why(R"({"protocol":2})"), "the agent speaks protocol 2, this suite speaks protocol 1");
  EXPECT_EQ(why(R"({"protocol":"1"})"), "'protocol' is a string, not a whole number");
  EXPECT_EQ(why(R"({"protocol":1,"name":"x"})"), "unknown key 'name' (the answer to hello has the keys protocol, columns)");
  EXPECT_EQ(why(R"({"protocol":1,"columns":["steps"]})"), "the column name 'steps' is a column epochs.csv always has");
  EXPECT_EQ(why(R"({"protocol":1,"columns":["a","a"]})"), "the column 'a' is declared twice");
  EXPECT_EQ(why(R"({"protocol":1,"columns":["Eps"]})"), "the column name 'Eps' must start with a lower-case letter");
  EXPECT_EQ(why(R"({"protocol":1,"columns":["a,b"]})"), "the column name 'a,b' may hold only a-z, 0-9 and _");
  EXPECT_EQ(why(R"({"protocol":1,"columns":"a"})"), "'columns' is a string, not an array of names");
}

TEST(AgentProtocol, ActionAnswers) {
  EXPECT_EQ(parseAction(R"({"action":3})", 4).action, 3);
  EXPECT_EQ(parseAction(R"({"action":0})", 4).action, 0);
  EXPECT_EQ(parseAction(R"( {"action": 2} )", 4).action, 2);  // the full parser
  EXPECT_EQ(parseAction("{\"action\":2}\r", 4).action, 2);
  EXPECT_EQ(parseAction(actionLine(1), 4).action, 1);
  auto why = [](std::string_view line) { return parseAction(line, 4).violation.what; };
  EXPECT_EQ(why(R"({"action":4})"), "the action 4 is not from 0 to 3");
  EXPECT_EQ(why(R"({"action":-1})"), "the action -1 is not from 0 to 3");
  EXPECT_EQ(why(R"({"action":02})"), "the answer is not JSON");
  EXPECT_EQ(why(R"({"action":1.0})"), "the action 1.0 is not a whole number from 0 to 3");
  EXPECT_EQ(why(R"({"action":true})"), "the action is a boolean, not a whole number from 0 to 3");
  EXPECT_EQ(why(R"({"action":99999999999999999999})"), "the action 1e+20 is not a whole number from 0 to 3");
  EXPECT_EQ(why(R"({"acton":1})"), "the answer lacks the key 'action'");
  EXPECT_EQ(why(R"({"action":1,"why":"x"})"), "unknown key 'why' (the answer to reset or a step has the keys action)");
  EXPECT_EQ(why("{}"), "the answer lacks the key 'action'");
  EXPECT_EQ(why("2"), "the answer is 2, not an object");
  EXPECT_EQ(why(""), "the answer is not JSON");
  EXPECT_EQ(parseAction(R"({"action":1})", 1).violation.what, "the action 1 is not from 0 to 0");
}

TEST(AgentProtocol, EpochReports) {
  const std::vector<std::string> columns{"epsilon"};
  auto ok = parseEpochReport(R"({"values":[1,2.5,-3],"record":{"temperature":0.05,"detections":2,"epsilon":0.1}})", 3,
                             columns);
  ASSERT_TRUE(ok.report) << ok.violation.what;
  EXPECT_EQ(ok.report->values, (std::vector<double>{1, 2.5, -3}));
  EXPECT_EQ(ok.report->temperature, 0.05);
  EXPECT_EQ(ok.report->detections, 2);
  EXPECT_TRUE(std::isnan(ok.report->learningRate));
  ASSERT_EQ(ok.report->extras.size(), 1u);
  EXPECT_EQ(ok.report->extras[0], 0.1);
  auto empty = parseEpochReport("{}", 3, columns);
  ASSERT_TRUE(empty.report);
  EXPECT_TRUE(empty.report->values.empty());
  EXPECT_EQ(empty.report->detections, -1);
  EXPECT_TRUE(std::isnan(empty.report->extras[0]));
  auto nulls = parseEpochReport(R"({"record":{"epsilon":null}})", 3, columns);
  ASSERT_TRUE(nulls.report);
  EXPECT_TRUE(std::isnan(nulls.report->extras[0]));
  // The agent side writes what the suite reads back.
  EpochReport r;
  r.values = {0.5, 1e-300, 9.99};
  r.detections = 0;
  r.learningRate = 1;
  r.extras = {0.25};
  auto back = parseEpochReport(reportLine(r, columns), 3, columns);
  ASSERT_TRUE(back.report) << reportLine(r, columns);
  EXPECT_EQ(back.report->values, r.values);
  EXPECT_EQ(back.report->detections, 0);
  EXPECT_EQ(back.report->learningRate, 1);
  EXPECT_EQ(back.report->extras, r.extras);

  auto why = [&](std::string_view line) { return parseEpochReport(line, 3, columns).violation.what; };
  EXPECT_EQ(why(R"({"values":[1,2]})"), "'values' has 2 numbers, the maze has 3 states");
  EXPECT_EQ(why(R"({"values":[1,"a",3]})"), "'values' holds a string for state 1, not a finite number");
  EXPECT_EQ(why(R"({"values":[1,2,1e999]})"), "the epoch report is not JSON");  // no double holds it
  EXPECT_EQ(why(R"({"values":3})"), "'values' is 3, not an array of numbers");
  EXPECT_EQ(why(R"({"record":{"detections":1.5}})"), "the record 'detections' is 1.5, not a whole number from 0 to 2147483647");
  EXPECT_EQ(why(R"({"record":{"detections":-1}})"), "the record 'detections' is -1, not a whole number from 0 to 2147483647");
  EXPECT_EQ(why(R"({"record":{"alpha":1}})"),
            "the record 'alpha' is neither detections, temperature, learning_rate nor a column the agent declared");
  EXPECT_EQ(why(R"({"record":{"epsilon":"x"}})"), "the record 'epsilon' is a string, not a finite number");
  EXPECT_EQ(why(R"({"action":1})"), "unknown key 'action' (the answer to the step that ends an epoch has the keys values, record)");
  EXPECT_EQ(why("nope"), "the epoch report is not JSON");
}

TEST(AgentProtocol, QuotesAreCut) {
  EXPECT_EQ(quoteLine("abc"), "'abc'");
  const std::string longLine(500, 'x');
  EXPECT_EQ(quoteLine(longLine), "'" + std::string(200, 'x') + "...' (500 bytes)");
}

TEST(AgentCommand, WordsAreSplitAsAShellQuotesThem) {
  EXPECT_EQ(splitCommand("python3 my_agent.py --t0 9", "--agent-cmd"),
            (std::vector<std::string>{"python3", "my_agent.py", "--t0", "9"}));
  EXPECT_EQ(splitCommand(R"(a 'b c' "d \"e\"" f\ g  )", "--agent-cmd"),
            (std::vector<std::string>{"a", "b c", "d \"e\"", "f g"}));
  for (const char* bad : {"a | b", "a > out", "a; b", "a $HOME", "a `b`", "a 'b", "a \"b", "a \"$x\"", "a &"}) {
    const std::string e = test::inputErrorOf([&] { splitCommand(bad, "--agent-cmd"); });
    EXPECT_TRUE(test::startsWith(e, "--agent-cmd " + std::string(bad) + ": ")) << e;
  }
  EXPECT_EQ(test::inputErrorOf([] { splitCommand("   ", "--agent-cmd"); }), "--agent-cmd: the command is empty");
}

TEST(AgentCommand, TheAgentFileAndItsIdentity) {
  test::TempDir dir;
  const std::string file = dir.write("my_agent.py", "print()\n");
  const std::string conf = dir.write("conf.toml", "x = 1\n");
  const AgentCommand c = resolveAgentCommand("python3 " + file + " --config " + conf, "", "--agent-cmd", "--agent-file");
  EXPECT_EQ(c.file, file);
  EXPECT_EQ(c.identity, "python3 <agent-file> --config " + conf);
  EXPECT_EQ(c.fileSha256.size(), 64u);
  EXPECT_EQ(defaultAgentName(c), "my_agent");
  const AgentCommand chosen = resolveAgentCommand("python3 " + file + " " + conf, conf, "--agent-cmd", "--agent-file");
  EXPECT_EQ(chosen.file, conf);
  EXPECT_EQ(chosen.identity, "python3 " + file + " <agent-file>");
  const AgentCommand program = resolveAgentCommand(file + " 3", "", "--agent-cmd", "--agent-file");
  EXPECT_EQ(program.identity, "<agent-file> 3");
  const AgentCommand onPath = resolveAgentCommand("sh -c x", "", "--agent-cmd", "--agent-file");
  EXPECT_EQ(std::filesystem::path(onPath.file).filename(), "sh");
  EXPECT_EQ(onPath.identity, "<agent-file> -c x");
  // An interpreter by its path or with a version is still one.
  const AgentCommand versioned = resolveAgentCommand("/usr/bin/python3.11 " + file, "", "--agent-cmd", "--agent-file");
  EXPECT_EQ(versioned.file, file);
  EXPECT_EQ(versioned.identity, "python3.11 <agent-file>");
  EXPECT_EQ(test::inputErrorOf([&] { resolveAgentCommand(dir.path() + "/none", "", "--agent-cmd", "--agent-file"); }),
            "--agent-cmd " + dir.path() + "/none: no such program '" + dir.path() + "/none'");
  EXPECT_EQ(test::inputErrorOf([] { resolveAgentCommand("no-such-program-here", "", "--agent-cmd", "--agent-file"); }),
            "--agent-cmd no-such-program-here: no such program 'no-such-program-here' on PATH");
}

}  // namespace
}  // namespace twofacets::agent
