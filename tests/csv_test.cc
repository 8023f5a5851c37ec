#include <gtest/gtest.h>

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

}  // namespace
}  // namespace aerobat::io
