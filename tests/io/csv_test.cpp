// CSV reading against RFC 4180's examples and the lab files' layout.
#include "irme/io/csv.hpp"

#include <gtest/gtest.h>

#include "irme/core/error.hpp"
#include "support/error_message.hpp"

namespace irme::io {
namespace {

using irme::test::message_of;

TEST(Csv, ParsesQuotedFieldsCrlfCommentsAndLineNumbers) {
  auto t = parse_csv("lane,condition,x\r\n# comment\r\n\"Lane 1\",\"a, \"\"b\"\"\",1.5\r\n\r\nL2,c,2e3\r\n", "f.csv");
  ASSERT_EQ(t.header.size(), 3u);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.cell(0, 1), "a, \"b\"");
  EXPECT_EQ(t.line_numbers[0], 3u);
  EXPECT_EQ(t.line_numbers[1], 5u);
  EXPECT_DOUBLE_EQ(t.number(1, t.require_column("x")), 2000.0);
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(message_of([] { parse_csv("a,b\n1,2\n3\n", "f.csv"); }), "f.csv:3: expected 2 cells, found 1");
  auto t = parse_csv("a,b\n1,x2\n", "f.csv");
  EXPECT_EQ(message_of([&] { t.number(0, 1); }), "f.csv:2: column 'b': expected a number, got \"x2\"");
  EXPECT_EQ(message_of([&] { t.require_column("c"); }), "f.csv: missing column 'c'; columns are: a, b");
  EXPECT_EQ(message_of([] { parse_csv("", "e.csv"); }), "e.csv: empty CSV file (no header)");
  EXPECT_EQ(message_of([] { parse_csv("a,a\n", "d.csv"); }), "d.csv:1: duplicate column 'a' in header");
  EXPECT_EQ(message_of([] { parse_csv("a\n\"x\n", "q.csv"); }), "q.csv:2: unterminated quoted field");
}

TEST(Csv, RenameAndSelect) {
  auto t = parse_csv("Lane,G,w\nL1,1,2\nL2,3,4\nL1,5,6\n", "f.csv");
  rename_columns(t, {{"modulus_Pa", "G"}});
  select_rows(t, "Lane", "L1");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.number(1, t.require_column("modulus_Pa")), 5.0);
  EXPECT_EQ(t.where(1), "f.csv:4");
  EXPECT_THROW(select_rows(t, "Lane", "L9"), InputError);
  EXPECT_EQ(parse_assignment("a=b c", "--where"), (std::pair<std::string, std::string>{"a", "b c"}));
  EXPECT_THROW(parse_assignment("ab", "--where"), InputError);
}

TEST(Csv, WritesEscapedCellsAndStableNumbers) {
  EXPECT_EQ(csv_line({"a", "b,c", "d\"e"}), "a,\"b,c\",\"d\"\"e\"\n");
  EXPECT_EQ(format_number(0.1 + 0.2), "0.3");
  EXPECT_EQ(format_number(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(format_number(2.5e-7), "2.5e-07");
}

}  // namespace
}  // namespace irme::io
