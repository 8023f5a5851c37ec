// The simulation log's one column table (simulation/log_schema.h): the writer, the reader and
// identification's flight-log reader all take their columns from it.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "aerobat/error.h"
#include "aerobat/identification/flight_log.h"
#include "aerobat/io/csv.h"
#include "aerobat/simulation/log_reader.h"
#include "aerobat/simulation/log_schema.h"
#include "aerobat/simulation/scenario.h"
#include "test_support.h"

namespace aerobat::simulation {
namespace {

constexpr int kRows = 12;  // the reader wants at least 10

/// A value for every column and row, exactly representable at the column's precision, distinct per column.
/// The quaternion is the identity and time increases, as the reader checks.
double value(std::size_t column, int row) {
  const LogColumn c = static_cast<LogColumn>(column);
  if (c == LogColumn::t_s) return 0.125 * row;
  if (c == LogColumn::qw) return 1.0;
  if (c == LogColumn::qx || c == LogColumn::qy || c == LogColumn::qz) return 0.0;
  return static_cast<double>(column) + 0.5 + 0.25 * row;
}

std::vector<LogColumn> written_columns() {
  std::vector<LogColumn> all;
  for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) all.push_back(static_cast<LogColumn>(i));
  return all;
}

std::string written_log() {
  std::string text = "# aerobat simulation log: aircraft=test; planform_fingerprint=0123456789abcdef\n" + log_header();
  for (int row = 0; row < kRows; ++row) {
    LogRow r;
    for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) r.set(static_cast<LogColumn>(i), value(i, row));
    text += r.csv();
  }
  return text;
}

TEST(LogSchema, AWrittenLogReadsBackWithEveryColumnEqualByName) {
  LogReadOptions options;
  options.extra_columns = written_columns();
  const LogData log = parse_log(written_log(), "written.csv", options);
  ASSERT_EQ(log.size(), static_cast<std::size_t>(kRows));
  EXPECT_EQ(log.aircraft, "test");
  ASSERT_TRUE(log.planform_fingerprint.has_value());
  EXPECT_EQ(*log.planform_fingerprint, 0x0123456789abcdefull);
  for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) {
    const LogColumn c = static_cast<LogColumn>(i);
    ASSERT_TRUE(log.has(c)) << column_name(c);
    for (int row = 0; row < kRows; ++row) EXPECT_EQ(log.at(c, row), value(i, row)) << column_name(c) << " row " << row;
  }
}

TEST(LogSchema, TheHeaderIsTheTablesNamesInTableOrder) {
  const std::vector<std::string> header = io::split_csv_line(log_header().substr(0, log_header().size() - 1));
  ASSERT_EQ(header.size(), kWrittenLogColumnCount);
  for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) {
    EXPECT_EQ(header[i], kLogColumns[i].name);
    EXPECT_EQ(find_log_column(header[i]), static_cast<LogColumn>(i)) << header[i];
  }
  EXPECT_EQ(find_log_column("no_such_column"), std::nullopt);
}

TEST(LogSchema, EveryColumnInTheTableReachesTheSimulatorsLogAndItsReader) {
  // A column added to the table shows up here without a test edit: the simulator's header and rows carry
  // it, and the reader finds it by name (a column the writer does not fill throws, next test).
  Scenario s = load_scenario(testing::source_path("data/scenarios/helix_coordinated.yaml"));
  s.options.duration_s = 0.05;
  s.transient_s = 0.0;
  std::ostringstream out;
  run_scenario(s, &out);
  const std::vector<std::string> lines = testing::lines_of(out.str());
  ASSERT_GE(lines.size(), 12u);
  EXPECT_EQ(lines[1] + "\n", log_header());
  for (std::size_t row = 2; row < lines.size(); ++row) {
    ASSERT_EQ(io::split_csv_line(lines[row]).size(), kWrittenLogColumnCount) << "line " << row + 1;
  }
  LogReadOptions options;
  options.extra_columns = written_columns();
  const LogData log = parse_log(out.str(), "helix.csv", options);
  EXPECT_EQ(log.size(), lines.size() - 2);
  for (const LogColumn c : written_columns()) {
    const std::vector<std::string> first_row = io::split_csv_line(lines[2]);
    double expected = 0.0;
    ASSERT_TRUE(io::parse_decimal(first_row[column_index(c)], expected));
    EXPECT_EQ(log.at(c, 0), expected) << column_name(c);
  }
}

TEST(LogSchema, ARowWithAColumnLeftUnsetIsNotWritten) {
  LogRow row;
  for (std::size_t i = 0; i + 1 < kWrittenLogColumnCount; ++i) row.set(static_cast<LogColumn>(i), 1.0);
  EXPECT_THROW(row.csv(), InternalError);
  row.set(static_cast<LogColumn>(kWrittenLogColumnCount - 1), 1.0);
  EXPECT_NO_THROW(row.csv());
}

TEST(LogSchema, EachColumnIsWrittenAtItsPrecision) {
  LogRow row;
  for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) row.set(static_cast<LogColumn>(i), 1.0 / 3.0);
  const std::vector<std::string> cells = io::split_csv_line(row.csv().substr(0, row.csv().size() - 1));
  ASSERT_EQ(cells.size(), kWrittenLogColumnCount);
  for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) {
    EXPECT_EQ(cells[i], "0." + std::string(static_cast<std::size_t>(kLogColumns[i].precision), '3')) << kLogColumns[i].name;
  }
}

TEST(LogSchema, TheFlightLogReaderTakesItsColumnsFromTheTableByName) {
  // Columns in reverse order: the positions come from the header, the names from the table.
  const std::vector<std::string> lines = testing::lines_of(written_log());
  std::string reversed;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    std::vector<std::string> cells = io::split_csv_line(lines[l]);
    for (std::size_t i = cells.size(); i-- > 0;) reversed += cells[i] + (i ? "," : "\n");
  }
  const identification::FlightLog log = identification::parse_flight_log(reversed, "reversed.csv");
  ASSERT_EQ(log.size(), static_cast<std::size_t>(kRows));
  const auto v = [](LogColumn c, int row) { return value(column_index(c), row); };
  for (int row = 0; row < kRows; ++row) {
    EXPECT_EQ(log.t_s[row], v(LogColumn::t_s, row));
    EXPECT_EQ(log.state[row].p_I_m.y(), v(LogColumn::y_m, row));
    EXPECT_EQ(log.state[row].v_B_mps.z(), v(LogColumn::w_B_mps, row));
    EXPECT_EQ(log.state[row].w_B_radps.x(), v(LogColumn::p_radps, row));
    EXPECT_EQ(log.thrust_N[row], v(LogColumn::thrust_N, row));
    EXPECT_EQ(log.thrust_rate_Nps[row], v(LogColumn::thrust_rate_Nps, row));
    EXPECT_EQ(log.thrust_ddot_Nps2[row], v(LogColumn::thrust_ddot_Nps2, row));
    EXPECT_EQ(log.moment_B_Nm[row].z(), v(LogColumn::moment_z_Nm, row));
  }
  EXPECT_TRUE(log.has_thrust_polynomial);
  EXPECT_TRUE(log.specific_force_B_mps2.empty()) << "the simulator writes no accelerometer columns";
}

TEST(LogSchema, AMissingExtraColumnIsNamedWithTheCallersReason) {
  std::string text = written_log();
  const std::string name = column_name(LogColumn::qd_w);
  text.replace(text.find("," + name + ","), name.size() + 1, ",qd_W");
  LogReadOptions options;
  options.extra_columns = {LogColumn::qd_w};
  options.extra_columns_reason = "the replay draws it";
  try {
    parse_log(text, "renamed.csv", options);
    FAIL() << "a missing extra column must be an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "qd_w");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("the replay draws it"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerobat::simulation
