// The committed report (reports/nexus/) is what the current code produces: tools/pipeline.sh is rerun
// into a scratch folder and every CSV beside the report's figures and tables is compared cell by cell,
// except the measured values of runs that were lost or diverged (compare_csv).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "aerobat/io/csv.h"
#include "test_support.h"

namespace aerobat {
namespace {

namespace fs = std::filesystem;
using testing::lines_of;
using testing::read_text;
using testing::source_path;

/// Numbers are printed with 9 significant digits; the tolerances allow for the last digit and for
/// libm differences between machines of the same kind, nothing more.
constexpr double kRelativeTolerance = 1e-6;
constexpr double kAbsoluteTolerance = 1e-9;
/// A lost or diverged run is compared by its outcome class and the time it stopped, within this (plus
/// one unit of the last printed digit of each value, for the rounding of the printed times). The stop is
/// where a threshold is crossed on a trajectory that is blowing up: there a libm difference of one ulp is
/// amplified at the divergence rate and can move the crossing by a step or two. 5 ms is 5 steps of the
/// shipped scenarios (all dt_s = 0.001); a changed model or controller moves a stop by tens of
/// milliseconds to seconds, or changes the class.
constexpr double kStopTimeTolerance_s = 5e-3;

bool parse(const std::string& cell, double& value) {
  char* end = nullptr;
  value = std::strtod(cell.c_str(), &end);
  return !cell.empty() && *end == '\0';
}

std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

bool stopped_class(const std::string& outcome) { return outcome == "lost" || outcome == "diverged"; }

/// One unit of the last printed digit of a number's text ("7.577" -> 1e-3, "12" -> 1, "1.5e+01" -> 1).
double printed_resolution(const std::string& number) {
  const std::size_t e = number.find_first_of("eE");
  const std::string mantissa = number.substr(0, e);
  const std::size_t dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::atoi(number.c_str() + e + 1);
  return std::pow(10.0, exponent - decimals);
}

/// A stop written into a text cell: "lost at 1.24 s", "diverged at 7.577 s (Runge-Kutta stage invalid)".
struct StopCell {
  std::string outcome, time_text, rest;
};
bool parse_stop_cell(const std::string& cell, StopCell& out) {
  const std::size_t at = cell.find(" at ");
  if (at == std::string::npos || !stopped_class(cell.substr(0, at))) return false;
  const std::size_t seconds = cell.find(" s", at + 4);
  if (seconds == std::string::npos) return false;
  out.outcome = cell.substr(0, at);
  out.time_text = cell.substr(at + 4, seconds - at - 4);
  out.rest = cell.substr(seconds);
  double t = 0;
  return parse(out.time_text, t);
}

/// "" if two stop times agree within kStopTimeTolerance_s and the rounding of their printed texts.
std::string compare_stop_times(const std::string& committed, const std::string& produced) {
  double a = 0, b = 0;
  if (!parse(committed, a) || !parse(produced, b)) {
    return committed == produced ? "" : "stop time committed '" + committed + "', produced '" + produced + "'";
  }
  const double allowed = kStopTimeTolerance_s + printed_resolution(committed) + printed_resolution(produced);
  if (std::abs(a - b) <= allowed) return "";
  return "stop time committed " + committed + " s, produced " + produced + " s (allowed difference " +
         std::to_string(allowed) + " s)";
}

/// "" if two cells agree: numbers within the tight tolerances, a stop cell by class, time and reason,
/// any other text exactly.
std::string compare_cells(const std::string& committed, const std::string& produced) {
  double x = 0, y = 0;
  if (parse(committed, x) && parse(produced, y)) {
    if (x == y || (std::isnan(x) && std::isnan(y))) return "";  // equal infinities too
    if (std::abs(x - y) <= kAbsoluteTolerance + kRelativeTolerance * std::max(std::abs(x), std::abs(y))) return "";
    return "committed " + committed + ", produced " + produced;
  }
  StopCell a, b;
  if (parse_stop_cell(committed, a) && parse_stop_cell(produced, b) && a.outcome == b.outcome && a.rest == b.rest) {
    return compare_stop_times(a.time_text, b.time_text);
  }
  return committed == produced ? "" : "committed '" + committed + "', produced '" + produced + "'";
}

/// Compares two CSV texts; returns "" or the first difference, naming file, line, column and both values.
/// In a table of runs (a column `outcome`), a row whose run was lost or diverged (in either text) is
/// compared by its outcome class, its stop time (`stopped_at_s`, within kStopTimeTolerance_s) and its
/// text cells (the run's names, the stop reason); its other numbers are what a blown-up state left
/// behind (peaks, RMS errors; the writer blanks them, but a report must not hinge on that) and are
/// skipped. Every other row is compared cell by cell at the tight tolerances.
std::string compare_csv(const std::string& name, const std::string& committed, const std::string& fresh) {
  const auto a = lines_of(committed), b = lines_of(fresh);
  if (a.size() != b.size()) {
    return name + ": " + std::to_string(a.size()) + " lines committed, " + std::to_string(b.size()) + " produced";
  }
  if (a.empty()) return "";
  const std::vector<std::string> header = io::split_csv_line(a[0]);
  auto column_of = [&](const char* column) {
    const auto it = std::find(header.begin(), header.end(), column);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int outcome_column = column_of("outcome"), stop_column = column_of("stopped_at_s");
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ca = io::split_csv_line(a[i]), cb = io::split_csv_line(b[i]);
    if (ca.size() != cb.size()) return name + ":" + std::to_string(i + 1) + ": different column counts";
    auto where = [&](std::size_t j) {
      return name + ":" + std::to_string(i + 1) + ": column " + std::to_string(j + 1) +
             (j < header.size() ? " (" + header[j] + ")" : "") + ": ";
    };
    const std::size_t outcome_j = static_cast<std::size_t>(outcome_column);
    const bool stopped = i > 0 && outcome_column >= 0 && outcome_j < ca.size() &&
                         (stopped_class(ca[outcome_j]) || stopped_class(cb[outcome_j]));
    if (stopped && ca[outcome_j] != cb[outcome_j]) {
      return where(outcome_j) + "outcome committed '" + ca[outcome_j] + "', produced '" + cb[outcome_j] + "'";
    }
    for (std::size_t j = 0; j < ca.size(); ++j) {
      std::string difference;
      double x = 0, y = 0;
      if (stopped && static_cast<int>(j) == stop_column) {
        difference = compare_stop_times(ca[j], cb[j]);
      } else if (stopped && (parse(ca[j], x) || ca[j].empty() || ca[j] == "-") &&
                 (parse(cb[j], y) || cb[j].empty() || cb[j] == "-")) {
        continue;  // a measured value of a run that blew up
      } else {
        difference = compare_cells(ca[j], cb[j]);
      }
      if (!difference.empty()) return where(j) + difference;
    }
  }
  return "";
}

// The comparison itself, on small tables of runs: what it lets through and what it must not.
const char* const kRunsHeader = "scenario,plant,outcome,peak_thrust_N,stopped_at_s,stop_reason\n";

TEST(ReportComparison, ALostRunIsComparedByClassAndStopTimeNotByItsBlownUpPeaks) {
  const std::string committed = std::string(kRunsHeader) + "helix,simple,diverged,3.5e125,7.577,Runge-Kutta stage invalid\n";
  const std::string two_steps_later = std::string(kRunsHeader) + "helix,simple,diverged,8.1e131,7.579,Runge-Kutta stage invalid\n";
  EXPECT_EQ(compare_csv("runs.csv", committed, two_steps_later), "");
}

TEST(ReportComparison, ALostRunThatStopsMuchLaterOrInAnotherClassIsADifference) {
  const std::string committed = std::string(kRunsHeader) + "helix,simple,lost,-,1.235,body rate\n";
  EXPECT_EQ(compare_csv("runs.csv", committed, std::string(kRunsHeader) + "helix,simple,lost,-,1.335,body rate\n"),
            "runs.csv:2: column 5 (stopped_at_s): stop time committed 1.235 s, produced 1.335 s (allowed difference "
            "0.007000 s)");
  EXPECT_EQ(compare_csv("runs.csv", committed, std::string(kRunsHeader) + "helix,simple,tracked,2.5,0,\n"),
            "runs.csv:2: column 3 (outcome): outcome committed 'lost', produced 'tracked'");
  EXPECT_NE(compare_csv("runs.csv", committed, std::string(kRunsHeader) + "helix,simple,lost,-,1.235,commanded moment\n"),
            "") << "the stop reason is compared as text";
}

TEST(ReportComparison, AFlownRunKeepsTheCellByCellComparison) {
  const std::string committed = std::string(kRunsHeader) + "helix,simple,tracked,2.5,0,\n";
  EXPECT_EQ(compare_csv("runs.csv", committed, std::string(kRunsHeader) + "helix,simple,tracked,2.5000001,0,\n"), "")
      << "within 1e-6 relative";
  EXPECT_EQ(compare_csv("runs.csv", committed, std::string(kRunsHeader) + "helix,simple,tracked,2.5001,0,\n"),
            "runs.csv:2: column 4 (peak_thrust_N): committed 2.5, produced 2.5001");
}

TEST(ReportComparison, AStopWrittenIntoATextCellIsComparedByClassAndTimeAtItsPrintedDigits) {
  const std::string header = "scenario,simple_rms_position_error_m,finite_section_rms_position_error_m\n";
  const std::string committed = header + "helix,0.0624888,lost at 1.24 s\n";
  EXPECT_EQ(compare_csv("headline.csv", committed, header + "helix,0.0624888,lost at 1.25 s\n"), "")
      << "1.24 and 1.25 s: 3 significant digits of two times 3 ms apart";
  EXPECT_NE(compare_csv("headline.csv", committed, header + "helix,0.0624888,lost at 1.34 s\n"), "");
  EXPECT_NE(compare_csv("headline.csv", committed, header + "helix,0.0624888,diverged at 1.24 s\n"), "");
  EXPECT_EQ(compare_csv("headline.csv", committed, header + "helix,0.0624897,lost at 1.24 s\n"),
            "headline.csv:2: column 2 (simple_rms_position_error_m): committed 0.0624888, produced 0.0624897")
      << "the flown run in the same row keeps the tight comparison";
}

TEST(CommittedReport, IsWhatTheCurrentCodeProducesWithinTheStatedTolerances) {
#ifdef AEROBAT_SANITIZE_BUILD
  GTEST_SKIP() << "the committed report is regression-tested in the Release build";
#endif
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const fs::path committed = source_path("reports/nexus");
  ASSERT_TRUE(fs::exists(committed / "index.md")) << "no committed report at " << committed;
  // One scratch folder per process: two test runs on one machine must not share it.
  const fs::path scratch = testing::unique_temp_dir("aerobat_report_regression");
  const fs::path fresh = scratch / "report", log = scratch / "pipeline.log";
  const std::string command = "bash '" + source_path("tools/pipeline.sh") + "' '" + AEROBAT_CLI_PATH + "' '" +
                              (scratch / "out").string() + "' '" + fresh.string() + "' > '" + log.string() +
                              "' 2>&1 < /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << "the pipeline failed:\n" << read_text(log);

  // The same files, figures and tables: a figure added or lost shows here.
  EXPECT_EQ(files_under(committed), files_under(fresh));
  // The same index structure (headings and figures; the numbers in the text come from the CSVs below).
  auto structure = [](const std::string& text) {
    std::vector<std::string> out;
    for (const std::string& line : lines_of(text)) {
      if (line.rfind("#", 0) == 0 || line.rfind("![", 0) == 0) out.push_back(line);
    }
    return out;
  };
  EXPECT_EQ(structure(read_text(committed / "index.md")), structure(read_text(fresh / "index.md")));
  int compared = 0;
  for (const std::string& name : files_under(committed)) {
    if (fs::path(name).extension() != ".csv" || !fs::exists(fresh / name)) continue;
    ++compared;
    const std::string difference = compare_csv(name, read_text(committed / name), read_text(fresh / name));
    EXPECT_EQ(difference, "") << "regenerate the report with 'bash tools/main.sh' if the change is intended";
  }
  EXPECT_GT(compared, 20) << "the report's data files";
  fs::remove_all(scratch);
}

}  // namespace
}  // namespace aerobat
