// O5 and O7 (spec/algorithms.md): a sealed file reads back only as it was written.
#include "io/seal.hpp"

#include <gtest/gtest.h>

#include "io/files.hpp"
#include "io/json_seal.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

const std::string kInputs(64, 'a');
const std::string kBody = "h1,h2\n1,2\n3,4\n";

std::string errorOf(std::string_view text) {
  return test::inputErrorOf([&] { (void)unsealCsv(text, "f.csv"); });
}

TEST(Seal, O5_RoundTripGivesTheBodyAndTheFields) {
  const std::string sealed = sealCsv(kBody, kInputs);
  EXPECT_EQ(sealed.substr(0, kBody.size()), kBody);
  const Unsealed u = unsealCsv(sealed, "f.csv");
  EXPECT_EQ(u.body, kBody);
  EXPECT_EQ(u.seal.lines, 3u);
  EXPECT_EQ(u.seal.inputs, kInputs);
  EXPECT_EQ(u.seal.sha256.size(), 64u);
  // The hash covers the body and the seal's own fields, up to " sha256=".
  const std::string line = sealed.substr(kBody.size());
  EXPECT_EQ(line.rfind("# twofacets-seal v1 lines=3 inputs=" + kInputs + " sha256=", 0), 0u);
  EXPECT_EQ(u.seal.sha256, sha256Hex(sealed.substr(0, sealed.rfind(" sha256="))));
}

TEST(Seal, O5_EveryKindOfDamageIsRefusedWithOneLineNamingTheFile) {
  const std::string sealed = sealCsv(kBody, kInputs);
  struct Case {
    std::string name, text, expect;
  };
  std::string digit = sealed;
  digit[7] = '9';  // "1,2" -> "9,2"
  std::string swapped = "h1,h2\n3,4\n1,2\n" + sealed.substr(kBody.size());
  std::string duplicated = "h1,h2\n1,2\n1,2\n3,4\n" + sealed.substr(kBody.size());
  std::string count = sealed;
  count.replace(count.find("lines=3"), 7, "lines=4");
  std::string inputs = sealed;
  inputs[inputs.find("inputs=") + 7] = 'b';
  const std::vector<Case> cases = {
      {"empty", "", "empty file"},
      {"cut in the seal", sealed.substr(0, sealed.size() - 10), "cut short"},
      {"cut at a line end", sealed.substr(0, kBody.size()), "no seal line"},
      {"cut inside the body", sealed.substr(0, 8), "cut short"},
      {"a digit", digit, "does not match its seal"},
      {"rows swapped", swapped, "does not match its seal"},
      {"a duplicated row", duplicated, "lines before the seal, the seal says 3"},
      {"the count edited", count, "lines before the seal, the seal says 4"},
      {"the inputs edited", inputs, "does not match its seal"},
      {"two files joined", sealed + sealed, "seal line inside the file"},
      {"a malformed seal", kBody + "# twofacets-seal v1 lines=x inputs=y sha256=z\n", "malformed seal"},
      {"no seal at all", kBody, "no seal line"},
  };
  for (const auto& c : cases) {
    const std::string msg = errorOf(c.text);
    EXPECT_TRUE(test::startsWith(msg, "f.csv: ")) << c.name << ": " << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << c.name << ": " << msg;
    EXPECT_TRUE(test::oneLine(msg)) << c.name;
  }
}

TEST(Seal, O5_OtherInputsAreRefusedWhenTheReaderKnowsWhatToExpect) {
  const std::string sealed = sealCsv(kBody, kInputs);
  EXPECT_EQ(unsealCsv(sealed, "f.csv", kInputs, "the run").body, kBody);
  const std::string msg = test::inputErrorOf([&] { (void)unsealCsv(sealed, "f.csv", std::string(64, 'c'), "the run"); });
  EXPECT_NE(msg.find("made from other inputs than the run"), std::string::npos) << msg;
}

TEST(Seal, O5_AnEmptyBodyAndAHeaderOnlyBodySeal) {
  EXPECT_EQ(unsealCsv(sealCsv("", kInputs), "f").seal.lines, 0u);
  EXPECT_EQ(unsealCsv(sealCsv("h\n", kInputs), "f").body, "h\n");
  EXPECT_THROW((void)sealCsv("h", kInputs), std::logic_error);          // a line without its newline
  EXPECT_THROW((void)sealCsv("h\n", "not a hash"), std::logic_error);  // inputs must be a hash
}

TEST(Seal, O5_InputsHashesDistinguishFactsThatEscapingKeepsApart) {
  const auto hash = [](std::vector<std::pair<std::string, std::string>> facts) {
    InputsHash h;
    for (const auto& [k, v] : facts) h.add(k, v);
    return h.hex();
  };
  EXPECT_EQ(hash({{"a", "1"}}), hash({{"a", "1"}}));
  EXPECT_NE(hash({{"a", "1"}}), hash({{"a", "2"}}));
  EXPECT_NE(hash({{"a", "1\nb=2"}}), hash({{"a", "1"}, {"b", "2"}}));
  EXPECT_NE(hash({{"a=b", "c"}}), hash({{"a", "b=c"}}));
  EXPECT_NE(hash({{"a", "1"}, {"b", "2"}}), hash({{"b", "2"}, {"a", "1"}}));  // order is part of it
}

TEST(Seal, O7_JsonRoundTripAndDamage) {
  nlohmann::ordered_json j = {{"b", 1}, {"a", {{"x", 0.1}, {"y", "text\n"}}}, {"big", 18446744073709551615ull}};
  const std::string sealed = sealJson(j);
  EXPECT_EQ(unsealJson(sealed, "m.json"), j);
  std::string edited = sealed;
  edited.replace(edited.find("0.1"), 3, "0.2");
  EXPECT_NE(test::inputErrorOf([&] { (void)unsealJson(edited, "m.json"); }).find("does not match its seal"),
            std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { (void)unsealJson(sealed.substr(0, sealed.size() / 2), "m.json"); }).find("not JSON"),
            std::string::npos);
  EXPECT_NE(test::inputErrorOf([&] { (void)unsealJson(j.dump(), "m.json"); }).find("no seal"), std::string::npos);
  // Reformatting (indentation) is not an edit: the seal covers the document, not its spaces.
  EXPECT_EQ(unsealJson(nlohmann::ordered_json::parse(sealed).dump(), "m.json"), j);
}

}  // namespace
}  // namespace twofacets
