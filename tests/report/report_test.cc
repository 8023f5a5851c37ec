// `aerobat report`: the report writer (all-or-nothing directories, gnuplot without a terminal, clear
// errors) and the aerodynamic sections' numbers against the known answers of docs/references.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "cli/app.h"
#include "aerobat/error.h"
#include "aerobat/report/aero_sections.h"
#include "aerobat/report/report_writer.h"
#include "test_support.h"

namespace aerobat::report {
namespace {

namespace fs = std::filesystem;
using aerobat::testing::read_text;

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

class ReportWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = aerobat::testing::unique_temp_dir(std::string("aerobat_report_test_") +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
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

// The report's figures need gnuplot (tools/install-deps.sh): without it this test fails saying what to
// install, and the tests that draw are skipped pointing here.
TEST(Prerequisites, GnuplotIsInstalled) { EXPECT_EQ(testing::missing_gnuplot(), ""); }

TEST_F(ReportWriterTest, BuildsAReportWithoutATerminal) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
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
  EXPECT_TRUE(testing::no_partial_report(dir_, "small"));
}

TEST_F(ReportWriterTest, WritesByteIdenticalFilesForTheSameContent) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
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
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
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
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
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
  EXPECT_TRUE(testing::no_partial_report(dir_, "report"));
}

TEST_F(ReportWriterTest, MisspeltSeriesColumnFailsBeforeGnuplotRuns) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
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


// ---------------------------------------------------------------------------------------------------
// The aerodynamic sections and the command

/// docs/references.md gives Glauert's lift slopes to 6 significant digits (half a unit of the last digit is
/// at most 1.2e-6 relative for 4.02839) and the span efficiencies to 4 decimals.
constexpr double kLiftSlopeRelativeTolerance = 2e-6;
constexpr double kSpanEfficiencyTolerance = 1e-4;
/// The elliptic wing's lifting line equals the scalar equation to rounding (docs/lifting-line.md sec. 7);
/// the lift slope at 0.01 deg differs from the small-angle closed form by O(a^2) ~ 1e-8.
constexpr double kEllipticTolerance = 1e-8;
constexpr double kEllipticSlopeRelativeTolerance = 1e-6;

AeroReportOptions coarse_options() {
  AeroReportOptions options;
  options.stations = 40;
  options.alpha_step_deg = 5.0;
  return options;
}

TEST(ReportKnownAnswers, RectangularLiftSlopesAndSpanEfficienciesAreGlauertsSeries) {
  const std::vector<LiftSlopeCheck> checks = compute_lift_slope_checks(testing::source_path("planforms"), coarse_options());
  ASSERT_EQ(checks.size(), 5u);
  const double expected_ar[] = {4, 6, 8, 10};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(checks[i].wing, "rectangular");
    EXPECT_NEAR(checks[i].aspect_ratio, expected_ar[i], 1e-12);
    EXPECT_NEAR(checks[i].CL_alpha_per_rad / checks[i].CL_alpha_expected_per_rad, 1.0, kLiftSlopeRelativeTolerance)
        << "AR " << expected_ar[i];
    EXPECT_NEAR(checks[i].span_efficiency, checks[i].span_efficiency_expected, kSpanEfficiencyTolerance);
  }
  EXPECT_EQ(checks[4].wing, "elliptic");
  EXPECT_NEAR(checks[4].CL_alpha_expected_per_rad, 5.02655, 1e-5);  // docs/references.md, AR 8
  EXPECT_NEAR(checks[4].CL_alpha_per_rad / checks[4].CL_alpha_expected_per_rad, 1.0, kEllipticSlopeRelativeTolerance);
  EXPECT_NEAR(checks[4].span_efficiency, 1.0, kEllipticSlopeRelativeTolerance);
}

TEST(ReportKnownAnswers, EllipticWingFollowsTheScalarEquationTo90Degrees) {
  const EllipticCheck check = compute_elliptic_check(testing::source_path("planforms"), coarse_options());
  ASSERT_EQ(check.alpha_deg.size(), 19u);
  EXPECT_LT(check.max_abs_difference, kEllipticTolerance) << "at " << check.alpha_of_max_deg << " deg";
}

TEST(ReportFlatPlateData, HoernerAndCoryModelsGiveTheValuesOfTheAnchors) {
  const double deg90 = testing::deg(90.0), deg45 = testing::deg(45.0);
  constexpr double kTwoDigits = 0.005;  // docs/references.md prints these to 2 decimals
  EXPECT_NEAR(hoerner_lindenberg_CN(deg90, 4.0), 1.18, kTwoDigits);
  EXPECT_NEAR(hoerner_lindenberg_CN(deg90, 6.0), 1.22, kTwoDigits);
  EXPECT_NEAR(hoerner_lindenberg_CN(deg90, 2.0), 1.17, 0.01);  // "1.17 (AR <= 2)"
  EXPECT_GE(hoerner_lindenberg_CN(deg45, 4.0), 1.03 - kTwoDigits);
  EXPECT_LE(hoerner_lindenberg_CN(deg45, 4.0), 1.07 + kTwoDigits);
  EXPECT_DOUBLE_EQ(cory_tedrake_CN(deg90), 2.0);
  EXPECT_NEAR(cory_tedrake_CN(deg45), 1.41, kTwoDigits);
}

TEST(ReportAeroOptions, RejectsAStepThatDoesNotDivideNinetyDegrees) {
  AeroReportOptions options;
  options.alpha_step_deg = 7.0;
  EXPECT_THROW(options.validate(), InputError);
  options.alpha_step_deg = 20.0;  // 10, 30, 50, 70 are not on the grid
  EXPECT_THROW(options.validate(), InputError);
}

struct CliResult {
  int code;
  std::string out, err;
};

CliResult run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = cli::run(args, out, err);
  return {code, out.str(), err.str()};
}

/// Changes the working directory for the lifetime of the object.
class ScopedCwd {
 public:
  explicit ScopedCwd(const fs::path& dir) : old_(fs::current_path()) { fs::current_path(dir); }
  ~ScopedCwd() { fs::current_path(old_); }

 private:
  fs::path old_;
};

class ReportCommandTest : public ReportWriterTest {
 protected:
  /// A small `aerobat forces` map of the Nexus (coefficients fitted in memory).
  std::string write_forces_map() {
    const std::string path = (dir_ / "forces.csv").string();
    const CliResult r = run_cli({"forces", testing::source_path("planforms/nexus.yaml"), "--alpha", "-90:90:30", "--beta",
                                 "0:15:15", "--rate", "0:2:2", "--thrust", "0:2:2", "-o", path});
    EXPECT_EQ(r.code, 0) << r.err;
    return path;
  }
  std::vector<std::string> report_args(const std::string& output) const {
    return {"report", "--planform", testing::source_path("planforms/nexus.yaml"), "--alpha-step-deg", "5", "-n", "40",
            "-o", output};
  }
};

/// The files the index links: ![..](x.svg) and [..](x.csv) / (x.gp).
std::vector<std::string> linked_files(const std::string& index) {
  std::vector<std::string> files;
  const std::regex link(R"(\]\(([a-z0-9_\-]+\.(svg|csv|gp))\))");
  for (auto it = std::sregex_iterator(index.begin(), index.end(), link); it != std::sregex_iterator(); ++it) {
    files.push_back((*it)[1].str());
  }
  return files;
}

TEST_F(ReportCommandTest, BuildsEveryFigureWithItsCsvAndSvgWithoutATerminal) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  ScopedEnv no_display("DISPLAY", std::nullopt);
  ScopedEnv no_term("TERM", std::nullopt);
  const std::string forces = write_forces_map();
  ScopedCwd cwd(dir_);
  std::vector<std::string> args = report_args("nexus");
  args.insert(args.end(), {"--forces", "forces.csv"});
  const CliResult r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote nexus/index.md"), std::string::npos) << r.out;
  const std::string index = read_text(dir_ / "nexus" / "index.md");
  const std::vector<std::string> links = linked_files(index);
  std::set<std::string> svgs;
  for (const std::string& f : links) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "nexus" / f)) << f;
    if (f.size() > 4 && f.substr(f.size() - 4) == ".svg") svgs.insert(f);
  }
  EXPECT_GE(svgs.size(), 10u);  // 2 lift curves, 2 circulations, 2 known answers, 2 flat plates, 2 fidelity
  for (const std::string& svg : svgs) {
    const std::string stem = svg.substr(0, svg.size() - 4);
    EXPECT_TRUE(fs::is_regular_file(dir_ / "nexus" / (stem + ".gp"))) << stem;
    EXPECT_EQ(read_text(dir_ / "nexus" / svg).rfind("<?xml", 0), 0u) << svg;
  }
  for (const char* stem : {"lift_curve_horizontal", "circulation_vertical", "lift_slope_checks", "elliptic_check",
                           "flat_plate_horizontal", "fidelity_map_force", "fidelity_map_moment"}) {
    EXPECT_EQ(svgs.count(std::string(stem) + ".svg"), 1u) << stem;
  }
  for (const auto& entry : fs::directory_iterator(dir_ / "nexus")) {
    const std::string text = read_text(entry.path());
    EXPECT_EQ(text.find(dir_.string()), std::string::npos) << entry.path() << " names the working directory";
  }
  EXPECT_EQ(index.find(dir_.string()), std::string::npos);
  EXPECT_NE(index.find("aerobat report --planform"), std::string::npos);
  EXPECT_NE(index.find("fingerprint"), std::string::npos);
}

TEST_F(ReportCommandTest, KnownAnswerTableHoldsTheAnchorsWithinTolerance) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  const CliResult r = run_cli(report_args((dir_ / "nexus").string()));
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(dir_ / "nexus" / "lift_slope_checks.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "wing,aspect_ratio,CL_alpha_per_rad,CL_alpha_expected_per_rad,CL_alpha_relative_error,span_efficiency,"
            "span_efficiency_expected,span_efficiency_error");
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 8u) << line;
    const double tolerance = cells[0] == "elliptic" ? kEllipticSlopeRelativeTolerance : kLiftSlopeRelativeTolerance;
    EXPECT_LT(std::abs(std::stod(cells[4])), tolerance) << line;
    EXPECT_LT(std::abs(std::stod(cells[7])), kSpanEfficiencyTolerance) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 5);
}

TEST_F(ReportCommandTest, WritesByteIdenticalReportsForTheSameInputs) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  ScopedCwd cwd(dir_);
  ASSERT_EQ(run_cli(report_args("first")).code, 0);
  ASSERT_EQ(run_cli(report_args("second")).code, 0);
  for (const auto& entry : fs::directory_iterator(dir_ / "first")) {
    const std::string name = entry.path().filename().string();
    std::string expected = read_text(entry.path());
    if (name == "index.md") {  // the regeneration command names its own output directory
      const std::size_t at = expected.find("-o first");
      ASSERT_NE(at, std::string::npos);
      expected.replace(at, 8, "-o second");
    }
    EXPECT_EQ(read_text(dir_ / "second" / name), expected) << name;
  }
}

TEST_F(ReportCommandTest, MissingGnuplotGivesAClearMessageAndWritesNothing) {
  ScopedEnv env("AEROBAT_GNUPLOT", std::string("/nonexistent"));
  const CliResult r = run_cli(report_args((dir_ / "nexus").string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "aerobat: error: gnuplot not found (AEROBAT_GNUPLOT=/nonexistent is not an executable file): install it "
            "with tools/install-deps.sh (Debian package gnuplot-nox)\n");
  EXPECT_FALSE(fs::exists(dir_ / "nexus"));
  EXPECT_TRUE(testing::no_partial_report(dir_, "nexus"));
}

TEST_F(ReportCommandTest, MissingGnuplotLeavesAnExistingReportUntouched) {
  fs::create_directories(dir_ / "nexus");
  std::ofstream(dir_ / "nexus" / "index.md") << "old report";
  ScopedEnv env("AEROBAT_GNUPLOT", std::nullopt);
  ScopedEnv path("PATH", (dir_ / "no-gnuplot-here").string());
  const CliResult r = run_cli(report_args((dir_ / "nexus").string()));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("gnuplot not found (looked for 'gnuplot' on PATH)"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(dir_ / "nexus" / "index.md"), "old report");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "nexus"), fs::directory_iterator()), 1);
}

TEST_F(ReportCommandTest, BalanceSectionHasAColumnPerPlanformAndTheComponentsOfEach) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  std::vector<std::string> args = report_args((dir_ / "nexus").string());
  args.insert(args.end(), {"--balance", testing::source_path("planforms/nexus.yaml"), "--balance",
                           testing::source_path("planforms/nexus_thesis_mass.yaml")});
  const CliResult r = run_cli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string index = read_text(dir_ / "nexus" / "index.md");
  EXPECT_NE(index.find("## Balance"), std::string::npos);
  EXPECT_NE(index.find("mass properties from 18 components"), std::string::npos);
  EXPECT_NE(index.find("mass properties given as totals"), std::string::npos);
  std::ifstream in(dir_ / "nexus" / "balance.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "quantity,planform_1,planform_2");
  EXPECT_EQ(first.rfind("mass_kg,", 0), 0u) << first;
  EXPECT_NE(first.find(",0.136"), std::string::npos) << first;  // the thesis's printed total, second column
  EXPECT_TRUE(fs::is_regular_file(dir_ / "nexus" / "balance_components_1.csv"));
  EXPECT_FALSE(fs::exists(dir_ / "nexus" / "balance_components_2.csv"));  // totals: no parts
}

TEST_F(ReportCommandTest, ABadBalancePlanformWritesNothing) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  std::ofstream(dir_ / "bad.yaml") << "aircraft: x\nunits: SI\n";
  std::vector<std::string> args = report_args((dir_ / "nexus").string());
  args.insert(args.end(), {"--balance", (dir_ / "bad.yaml").string()});
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("horizontal_plate"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "nexus"));
}

TEST_F(ReportCommandTest, FidelityMapWithoutTheForcesColumnsNamesFileAndColumn) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  std::ofstream(dir_ / "forces.csv") << "alpha_deg,beta_deg\n0,0\n";
  std::vector<std::string> args = report_args((dir_ / "nexus").string());
  args.insert(args.end(), {"--forces", (dir_ / "forces.csv").string()});
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("forces.csv:1: p_radps: missing column"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "nexus"));
  EXPECT_TRUE(testing::no_partial_report(dir_, "nexus"));
}


TEST_F(ReportCommandTest, GnuplotFailureIsExitStatusThreeNamingTheScriptAndLeavesNothing) {
  const fs::path fake = dir_ / "fake-gnuplot";
  std::ofstream(fake) << "#!/bin/sh\necho 'fake gnuplot: cannot draw' >&2\nexit 1\n";
  fs::permissions(fake, fs::perms::owner_all);
  ScopedEnv env("AEROBAT_GNUPLOT", fake.string());
  const CliResult r = run_cli(report_args((dir_ / "nexus").string()));
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("gnuplot failed on " + (dir_ / "nexus").string() + "/lift_curve_horizontal.gp (exit status 1): "
                       "fake gnuplot: cannot draw"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "nexus"));
  EXPECT_TRUE(testing::no_partial_report(dir_, "nexus"));
}

TEST_F(ReportWriterTest, DrawsThreeDimensionalAndLogScaleFiguresAndRawBodies) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  const fs::path out = dir_ / "report";
  {
    ReportWriter writer(out.string(), find_gnuplot());
    CsvTable path({"t_s", "x_m", "y_m", "z_m", "error_m"});
    for (int i = 0; i <= 20; ++i) {
      const double t = 0.1 * i;
      path.add_row({t, std::cos(t), std::sin(t), -t, 1e-3 * std::exp(t)});
    }
    writer.write_csv("path.csv", path);
    FigureSpec trajectory;
    trajectory.stem = "trajectory";
    trajectory.title = "helix";
    trajectory.three_d = true;
    trajectory.x_label = "x (m)";
    trajectory.y_label = "y (m)";
    trajectory.z_label = "z (m)";
    trajectory.extra_settings = {"set view equal xyz"};
    trajectory.series.push_back({"path.csv", "x_m", "y_m", "z_m", "flown", PlotStyle::kLines, "", 0.0, "lw 2"});
    writer.figure(trajectory);
    FigureSpec errors;
    errors.stem = "errors";
    errors.title = "error";
    errors.log_y = true;
    errors.series.push_back({"path.csv", "t_s", "error_m", "", "error", PlotStyle::kLinesPoints, "", 0.0, ""});
    writer.figure(errors);
    FigureSpec raw;
    raw.stem = "raw";
    raw.title = "raw";
    raw.raw_body = "plot 'path.csv' using 1:2 skip 1 with lines notitle";
    raw.data_files = {"path.csv"};
    writer.figure(raw);
    writer.commit();
  }
  EXPECT_NE(read_text(out / "trajectory.gp").find("splot 'path.csv' using (column(2)):(column(3)):(column(4))"),
            std::string::npos)
      << read_text(out / "trajectory.gp");
  EXPECT_NE(read_text(out / "errors.gp").find("set logscale y"), std::string::npos);
  EXPECT_NE(read_text(out / "index.md").find("Data: [path.csv](path.csv); script: [raw.gp](raw.gp)"), std::string::npos);
  for (const char* svg : {"trajectory.svg", "errors.svg", "raw.svg"}) EXPECT_GT(fs::file_size(out / svg), 1000u) << svg;
}

}  // namespace
}  // namespace aerobat::report
