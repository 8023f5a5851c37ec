// `aerobat report`: the report writer (all-or-nothing directories, gnuplot without a terminal, clear
// errors) and the aerodynamic sections' numbers against the known answers of anchors.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/report/report_writer.h"
#include "test_support.h"

namespace aerobat::report {
namespace {

namespace fs = std::filesystem;

/// Sets (or unsets, with nullopt) an environment variable for the lifetime of the object.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, std::optional<std::string> value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) ::setenv(name, value->c_str(), 1);
    else ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_.c_str(), old_->c_str(), 1);
    else ::unsetenv(name_.c_str());
  }

 private:
  std::string name_;
  std::optional<std::string> old_;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

class ReportWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerobat_report_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

/// A small report: one table and one figure with two series, one of them filtered.
void write_small_report(ReportWriter& writer) {
  writer.heading(1, "Small report");
  writer.paragraph("One table and one figure.");
  CsvTable data({"alpha_deg", "CL", "flagged"});
  for (int a = 0; a <= 90; a += 10) data.add_row({a, 0.1 * a, a >= 50 ? 1 : 0});
  writer.write_csv("curve.csv", data);
  FigureSpec figure;
  figure.stem = "curve";
  figure.title = "C_L against angle";
  figure.x_label = "angle of attack (deg)";
  figure.y_label = "C_L";
  figure.series.push_back({"curve.csv", "alpha_deg", "CL", "", "C_L", PlotStyle::kLines, "", 0.0, ""});
  figure.series.push_back({"curve.csv", "alpha_deg", "CL", "", "flagged", PlotStyle::kPoints, "flagged", 1.0, "pt 7"});
  writer.figure(figure);
  TableSpec table;
  table.stem = "summary";
  table.title = "Summary";
  table.data = CsvTable({"quantity", "value"});
  table.data.add_row({"k", 2.7446657561234});
  writer.table(table);
}

TEST_F(ReportWriterTest, BuildsAReportWithoutATerminal) {
  ScopedEnv no_display("DISPLAY", std::nullopt);
  ScopedEnv no_term("TERM", std::nullopt);
  const fs::path out = dir_ / "small";
  {
    ReportWriter writer(out.string(), find_gnuplot());
    write_small_report(writer);
    writer.commit();
  }
  for (const char* name : {"index.md", "curve.csv", "curve.gp", "curve.svg", "summary.csv"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  EXPECT_EQ(read_text(out / "curve.svg").rfind("<?xml", 0), 0u);
  EXPECT_NE(read_text(out / "curve.gp").find("set terminal svg"), std::string::npos);
  const std::string index = read_text(out / "index.md");
  EXPECT_NE(index.find("![C_L against angle](curve.svg)"), std::string::npos) << index;
  EXPECT_NE(index.find("[curve.csv](curve.csv)"), std::string::npos) << index;
  EXPECT_NE(index.find("| k | 2.74466576 |"), std::string::npos) << index;
  EXPECT_FALSE(fs::exists(dir_ / ".small.partial"));
}

TEST_F(ReportWriterTest, WritesByteIdenticalFilesForTheSameContent) {
  for (const char* name : {"first", "second"}) {
    ReportWriter writer((dir_ / name).string(), find_gnuplot());
    write_small_report(writer);
    writer.commit();
  }
  for (const char* file : {"index.md", "curve.csv", "curve.gp", "curve.svg", "summary.csv"}) {
    EXPECT_EQ(read_text(dir_ / "first" / file), read_text(dir_ / "second" / file)) << file;
  }
}

TEST_F(ReportWriterTest, ReplacesAnOldReportOnlyOnCommit) {
  const fs::path out = dir_ / "report";
  fs::create_directories(out);
  std::ofstream(out / "old.md") << "old";
  {
    ReportWriter writer(out.string(), find_gnuplot());
    write_small_report(writer);
    EXPECT_TRUE(fs::exists(out / "old.md"));  // untouched until commit
    writer.commit();
  }
  EXPECT_FALSE(fs::exists(out / "old.md"));
  EXPECT_TRUE(fs::exists(out / "index.md"));
}

TEST_F(ReportWriterTest, MissingGnuplotFromTheEnvironmentVariableGivesAClearMessage) {
  ScopedEnv env("AEROBAT_GNUPLOT", std::string("/nonexistent/gnuplot"));
  try {
    find_gnuplot();
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("gnuplot not found"), std::string::npos) << message;
    EXPECT_NE(message.find("/nonexistent/gnuplot"), std::string::npos) << message;
    EXPECT_NE(message.find("tools/install-deps.sh"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
}

TEST_F(ReportWriterTest, GnuplotMissingFromPathGivesAClearMessage) {
  ScopedEnv env("AEROBAT_GNUPLOT", std::nullopt);
  ScopedEnv path("PATH", (dir_ / "empty-bin").string());
  try {
    find_gnuplot();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "gnuplot not found (looked for 'gnuplot' on PATH): install it with tools/install-deps.sh "
                 "(Debian package gnuplot-nox)");
  }
}

TEST_F(ReportWriterTest, FailingGnuplotScriptIsReportedAndLeavesTheOldReportIntact) {
  const fs::path out = dir_ / "report";
  fs::create_directories(out);
  std::ofstream(out / "old.md") << "old";
  try {
    ReportWriter writer(out.string(), find_gnuplot());
    FigureSpec figure;
    figure.stem = "broken";
    figure.title = "broken";
    figure.raw_body = "plot 'nonexistent.csv' using 1:2";
    writer.figure(figure);
    FAIL() << "no error";
  } catch (const InternalError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("gnuplot failed on " + out.string() + "/broken.gp"), std::string::npos) << message;
    EXPECT_NE(message.find("nonexistent.csv"), std::string::npos) << message;
  }
  EXPECT_EQ(read_text(out / "old.md"), "old");
  EXPECT_FALSE(fs::exists(out / "broken.gp"));
  EXPECT_FALSE(fs::exists(dir_ / ".report.partial"));
}

TEST_F(ReportWriterTest, MisspeltSeriesColumnFailsBeforeGnuplotRuns) {
  ReportWriter writer((dir_ / "report").string(), find_gnuplot());
  CsvTable data({"x", "y"});
  data.add_row({1.0, 2.0});
  writer.write_csv("data.csv", data);
  FigureSpec figure;
  figure.stem = "plot";
  figure.series.push_back({"data.csv", "x", "why", "", "", PlotStyle::kLines, "", 0.0, ""});
  EXPECT_THROW(writer.figure(figure), InternalError);
}

TEST(ReportNumbers, AreFormattedWithNineSignificantDigits) {
  EXPECT_EQ(format_number(3.14159265358979), "3.14159265");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(1e-12), "1e-12");
  EXPECT_EQ(format_number(std::nan("")), "nan");
  CsvTable table({"a_deg", "b"});
  table.add_row({1, "x"});
  EXPECT_EQ(table.csv(), "a_deg,b\n1,x\n");
  EXPECT_THROW(table.add_row({1}), InternalError);
}

}  // namespace
}  // namespace aerobat::report
