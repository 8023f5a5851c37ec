#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "aerobat/error.h"
#include "aerobat/io/csv.h"

namespace aerobat::io {
namespace {

using Cells = std::vector<std::string>;

TEST(CsvLine, SplitsAtCommasAndKeepsEmptyCells) {
  EXPECT_EQ(split_csv_line("t_s,x_m,y_m"), (Cells{"t_s", "x_m", "y_m"}));
  EXPECT_EQ(split_csv_line("1,,3,"), (Cells{"1", "", "3", ""}));
  EXPECT_EQ(split_csv_line(""), Cells{});
}

TEST(CsvLine, QuotedCellsHoldCommasAndDoubledQuotes) {
  EXPECT_EQ(split_csv_line("a,\"position error 50.1 m > 50 m, stopped\",c"),
            (Cells{"a", "position error 50.1 m > 50 m, stopped", "c"}));
  EXPECT_EQ(split_csv_line("\"say \"\"hi\"\"\",2"), (Cells{"say \"hi\"", "2"}));
  EXPECT_EQ(split_csv_line("1,\"\""), (Cells{"1", ""}));
}

// The one CSV reader: every error names the file, the line, the column and the offending text.

/// The InputError a callable throws (fails the test if it throws none).
template <typename F>
InputError error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("", 0, "", "");
}

const char* const kTable = "# a comment line\nalpha_deg,CL,CN\n0,0,0\n10,0.5,x0.5\n20,nan,1\n30,0.9\n";

TEST(CsvFile, ABadNumberNamesFileLineColumnAndValue) {
  const CsvFile csv = CsvFile::parse("alpha_deg,CL,CN\n0,0,0\n10,0.5,x0.5\n", "lift.csv");
  const InputError e = error_of([&] { csv.number(1, csv.column("CN")); });
  EXPECT_EQ(e.file(), "lift.csv");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "CN");
  EXPECT_EQ(e.value(), "x0.5");
  EXPECT_EQ(std::string(e.what()), "lift.csv:3: CN: not a number (got x0.5)");
}

TEST(CsvFile, AShortRowNamesFileLineItsFirstMissingColumnAndTheRow) {
  const InputError e = error_of([] { CsvFile::parse(kTable, "lift.csv"); });
  EXPECT_EQ(e.file(), "lift.csv");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.field(), "CN");
  EXPECT_EQ(e.value(), "30,0.9");
}

TEST(CsvFile, NanIsANumberButNotAFiniteOne) {
  const CsvFile csv = CsvFile::parse("alpha_deg,CL\n0,0\n20,nan\n", "lift.csv");
  EXPECT_TRUE(std::isnan(csv.number(1, 1))) << "the writers print nan; number() reads it back";
  const InputError e = error_of([&] { csv.finite(1, csv.column("CL")); });
  EXPECT_EQ(e.file(), "lift.csv");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "CL");
  EXPECT_EQ(e.value(), "nan");
  EXPECT_EQ(csv.finite(0, 1), 0.0);
}

TEST(CsvFile, AMissingColumnNamesTheHeadersLineAndTheCallersProblem) {
  const CsvFile csv = CsvFile::parse("# comment\nalpha_deg,CL\n0,0\n", "lift.csv");
  const InputError e = error_of([&] { csv.column("CN", "missing column (is this a sweep?)"); });
  EXPECT_EQ(std::string(e.what()), "lift.csv:2: CN: missing column (is this a sweep?)");
  EXPECT_EQ(csv.line(0), 3);
}

// The one CSV writer: %.<precision>g cells, comma-separated, with the line end.

TEST(CsvWriter, ARowIsItsNumbersAtFifteenDigitsByDefault) {
  EXPECT_EQ(csv_row({0.1, -2.0, 1e-20, -0.0}), "0.1,-2,1e-20,-0\n");
  EXPECT_EQ(csv_row({1.0 / 3.0}), "0.333333333333333\n");
  EXPECT_EQ(csv_row({1.0 / 3.0, 1.0 / 3.0}, std::vector<int>{3, 6}), "0.333,0.333333\n");
  EXPECT_EQ(csv_row({std::numeric_limits<double>::quiet_NaN()}), "nan\n");
  EXPECT_THROW(csv_row({1.0, 2.0}, std::vector<int>{3}), InternalError);
}

TEST(CsvWriter, AHeaderIsItsNamesCommaSeparated) { EXPECT_EQ(csv_header({"t_s", "x_m"}), "t_s,x_m\n"); }

TEST(CsvWriter, WhatItWritesReadsBackBitForBitAtSeventeenDigits) {
  const std::vector<double> values = {0.1, 1.0 / 3.0, -1e-300, 6.02214076e23};
  const CsvFile csv = CsvFile::parse(csv_header({"a", "b", "c", "d"}) + csv_row(values, 17), "round.csv");
  for (std::size_t c = 0; c < values.size(); ++c) EXPECT_EQ(csv.finite(0, c), values[c]) << c;
}

}  // namespace
}  // namespace aerobat::io
