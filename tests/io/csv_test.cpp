// src/io/csv.hpp and csv_table.hpp: RFC 4180 records, quoting, and tables read by column name.
#include "io/csv.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/csv_table.hpp"
#include "io/seal.hpp"
#include "test_util.hpp"

namespace twofacets {
namespace {

TEST(Csv, QuotedFieldsRoundTrip) {
  const std::string text = "a,b,c\r\n1,\"x, \"\"y\"\"\nz\",\n\"\",2,3";
  const auto r = parseCsv(text, "t.csv");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(r[1], (std::vector<std::string>{"1", "x, \"y\"\nz", ""}));
  EXPECT_EQ(r[2], (std::vector<std::string>{"", "2", "3"}));
  EXPECT_EQ(parseCsv(csvField("x, \"y\"\nz") + "\n", "t.csv")[0][0], "x, \"y\"\nz");
  EXPECT_EQ(csvField("plain"), "plain");
}

TEST(Csv, MalformedQuotesAreErrorsWithTheLine) {
  EXPECT_TRUE(test::startsWith(test::inputErrorOf([] { parseCsv("a\nb\"c\n", "t.csv"); }), "t.csv:2:"));
  EXPECT_TRUE(test::startsWith(test::inputErrorOf([] { parseCsv("\"open\n", "t.csv"); }), "t.csv:2:"));
  EXPECT_TRUE(test::startsWith(test::inputErrorOf([] { parseCsv("\"a\"b\n", "t.csv"); }), "t.csv:1:"));
}

TEST(Csv, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(csvQuote("a \"b\", c"), "\"a \"\"b\"\", c\"");
  EXPECT_EQ(csvLine({"C1", "a, b", "1.5"}), "C1,\"a, b\",1.5\n");
  EXPECT_EQ(parseCsv(csvLine({"x\ny", "\"", ""}), "t.csv")[0], (std::vector<std::string>{"x\ny", "\"", ""}));
}

TEST(CsvWriter, WritesRowsOfTheHeadersWidth) {
  CsvWriter w("a,b");
  w.row({"1", "x,y"}).row({"", "2"});
  EXPECT_EQ(w.text(), "a,b\n1,\"x,y\"\n,2\n");
  EXPECT_EQ(w.columns(), 2u);
  EXPECT_THROW(w.row({"1"}), std::logic_error);
  const CsvTable t = csvTableOf(w.text(), "w.csv");
  EXPECT_EQ(t.text(0, "b"), "x,y");
}

TEST(CsvTable, ReadsByColumnName) {
  const CsvTable t = csvTableOf("b,a,n\nx,1,nan\ny,2,-3\n", "t.csv");
  EXPECT_EQ(t.text(1, "b"), "y");
  EXPECT_EQ(t.whole(0, "a"), 1);
  EXPECT_TRUE(std::isnan(t.number(0, "n")));
  EXPECT_EQ(t.number(1, "n"), -3);
  EXPECT_EQ(t.where(1), "t.csv:3");
  EXPECT_EQ(test::inputErrorOf([&] { t.column("c"); }), "t.csv:1: no column 'c'");
  EXPECT_EQ(test::inputErrorOf([&] { t.whole(0, "n"); }), "t.csv:2: column 'n': 'nan' is not a whole number");
  EXPECT_EQ(test::inputErrorOf([&] { t.expectHeader("a,b,n", "a test table"); }),
            "t.csv:1: not a test table (expected the header a,b,n)");
  EXPECT_EQ(test::inputErrorOf([] { csvTableOf("a,b\n1\n", "t.csv"); }), "t.csv:2: 1 fields, the header has 2");
}

TEST(CsvTable, ChecksTheSealAndItsInputs) {
  test::TempDir dir;
  const std::string inputs(64, 'a'), other(64, 'b');
  const std::string path = dir.write("t.csv", sealCsv("a\n1\n", inputs));
  EXPECT_EQ(readCsvTable(path, inputs, "the test's inputs").text(0, "a"), "1");
  EXPECT_TRUE(test::startsWith(test::inputErrorOf([&] { readCsvTable(path, other, "the test's inputs"); }),
                               path + ": made from other inputs than the test's inputs"));
}

}  // namespace
}  // namespace twofacets
