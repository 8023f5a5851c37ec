// The flight replay (aerobat view): the page's data, bad input, and the page itself in headless Chromium.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/app.h"
#include "aerobat/error.h"
#include "aerobat/identification/flight_log.h"
#include "aerobat/io/yaml_reader.h"
#include "aerobat/simulation/scenario.h"
#include "aerobat/viz/replay.h"
#include "test_support.h"

namespace aerobat::viz {
namespace {

namespace fs = std::filesystem;
using testing::shipped_planform;
using testing::source_path;

// The page carries quaternions with 7 decimals and reports them with 7: a few 1e-7 of rounding.
constexpr double kQuaternionTolerance = 1e-6;

class ViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = aerobat::testing::unique_temp_dir(std::string("aerobat_view_test_") +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// The shipped four-point hover at 1 kHz, logged every step, cut to `duration_s`.
  std::string simulate_four_point_hover(double duration_s) const {
    simulation::Scenario scenario = simulation::load_scenario(source_path("data/scenarios/four_point_hover_beta.yaml"));
    scenario.options.duration_s = duration_s;
    scenario.log_every = 1;
    std::ostringstream log;
    simulation::run_scenario(scenario, &log);
    const std::string log_path = path("four_point_hover.csv");
    std::ofstream(log_path) << log.str();
    return log_path;
  }

  static std::string read(const std::string& file) { return io::yaml::read_text_file(file); }
  void write(const std::string& file, const std::string& text) const { std::ofstream(path(file)) << text; }

  fs::path dir_;
};

// Replaces column `name` of every row by a function of the row's old cell (header kept unless dropped).
std::string edit_column(const std::string& text, const std::string& name, bool drop, const std::string& new_cell = "",
                        int only_data_row = -1) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  int column = -1, data_row = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') {
      out << line << "\n";
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream cs(line);
    for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
    if (column < 0) {
      column = static_cast<int>(std::find(cells.begin(), cells.end(), name) - cells.begin());
    } else {
      ++data_row;
      if (!drop && (only_data_row < 0 || data_row == only_data_row)) cells[static_cast<std::size_t>(column)] = new_cell;
    }
    if (drop) cells.erase(cells.begin() + column);
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << "\n";
  }
  return out.str();
}

// What the page and its browser test need (tools/install-deps.sh): when one is missing, its test here
// fails saying what to install, and the tests that need it are skipped pointing here.
TEST(Prerequisites, ViewerNodeModulesAreInstalled) { EXPECT_EQ(testing::missing_viewer_node_modules(), ""); }

TEST(Prerequisites, ChromiumAndNodeAreInstalled) { EXPECT_EQ(testing::missing_chromium_or_node(), ""); }

TEST_F(ViewTest, PageIsOneFileWithThreeJsTheAppAndTheDataInlined) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  const ReplayFrames frames = write_replay(log, shipped_planform("nexus"), path("flight.html"));
  const std::string page = read(path("flight.html"));
  EXPECT_EQ(page.find("<script src"), std::string::npos) << "no external script";
  EXPECT_EQ(page.find("<link"), std::string::npos) << "no external stylesheet";
  EXPECT_EQ(page.find("@AEROBAT_"), std::string::npos) << "every template marker is filled";
  EXPECT_NE(page.find("<script type=\"importmap\">{\"imports\":{\"three\":\"data:text/javascript;base64,"), std::string::npos);
  EXPECT_NE(page.find("three/addons/controls/OrbitControls.js"), std::string::npos);
  EXPECT_NE(page.find("nedToThree"), std::string::npos) << "the app script is inlined";
  EXPECT_NE(page.find("\"log_rows\":2000,"), std::string::npos);
  EXPECT_EQ(frames.log_rows, 2000u);
}

TEST_F(ViewTest, A1kHzLogIsThinnedTo100HzAndKeepsItsLastRow) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  ReplayFrames frames;
  replay_html(log, shipped_planform("nexus"), {}, &frames);
  EXPECT_EQ(frames.stride, 10u);
  ASSERT_EQ(frames.row.size(), 201u);  // rows 0, 10, ..., 1990 and the last, 1999
  EXPECT_EQ(frames.row[1], 10u);
  EXPECT_EQ(frames.row.back(), 1999u);
}

TEST_F(ViewTest, AVeryLongLogIsCappedAtMaxFrames) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  ReplayOptions options;
  options.max_frames = 50;
  ReplayFrames frames;
  replay_html(log, shipped_planform("nexus"), options, &frames);
  EXPECT_LE(frames.row.size(), 51u);  // at most max_frames thinned rows, plus the last row
  EXPECT_EQ(frames.stride, 41u);      // ceil(1999 / 49)
}

TEST_F(ViewTest, AirplaneIsDrawnFromEveryPlateSurfaceAndThePropellerRelativeToTheCg) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  // The thesis's printed CG (same airframe and fingerprint as nexus.yaml, whose CG is computed).
  const geometry::Planform nexus = shipped_planform("nexus_thesis_mass");
  const std::string page = replay_html(simulate_four_point_hover(2.0), nexus);
  for (const geometry::Plate* plate : nexus.plates()) {
    for (const geometry::Surface& surface : plate->surfaces) {
      EXPECT_NE(page.find("{\"name\":\"" + surface.name + "\",\"plate\":\"" + geometry::to_string(plate->kind) + "\""),
                std::string::npos)
          << surface.name;
    }
  }
  // The hub is at the nose (0, 0, 0) of B, the CG at (-0.112, 0.0012, 0.0038): hub - cg.
  EXPECT_NE(page.find("\"propeller\":{\"hub_B_m\":[0.11200,-0.00120,-0.00380],\"radius_m\":0.10160}"), std::string::npos);
}

TEST_F(ViewTest, LogWithoutTheDesiredAttitudeNamesFileLineAndColumnAndWritesNothing) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  write("no_qd.csv", edit_column(read(log), "qd_w", /*drop=*/true));
  try {
    write_replay(path("no_qd.csv"), shipped_planform("nexus"), path("flight.html"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path("no_qd.csv"));
    EXPECT_EQ(e.line(), 2);  // the header, after the provenance comment
    EXPECT_EQ(e.field(), "qd_w");
    EXPECT_NE(std::string(e.what()).find("missing column"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path("flight.html")));
}

TEST_F(ViewTest, LogWithoutAStateColumnIsRejectedByTheFlightLogReader) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  write("no_qx.csv", edit_column(read(log), "qx", /*drop=*/true));
  try {
    write_replay(path("no_qx.csv"), shipped_planform("nexus"), path("flight.html"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "qx");
  }
  EXPECT_FALSE(fs::exists(path("flight.html")));
}

TEST_F(ViewTest, BadNumberInAReplayColumnNamesItsLineAndValue) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  write("bad_beta.csv", edit_column(read(log), "ref_beta_deg", false, "north", /*only_data_row=*/4));
  try {
    write_replay(path("bad_beta.csv"), shipped_planform("nexus"), path("flight.html"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);  // comment, header, then data rows 0..4 on lines 3..7
    EXPECT_EQ(e.field(), "ref_beta_deg");
    EXPECT_EQ(e.value(), "north");
  }
  EXPECT_FALSE(fs::exists(path("flight.html")));
}

TEST_F(ViewTest, LogOfAnotherPlanformIsRejectedWithBothFingerprintsAndWritesNothing) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  geometry::Planform moved_hub = shipped_planform("nexus");
  moved_hub.propeller->hub_B_m.x() -= 0.01;  // the hub is part of the fingerprint (the CG is not)
  try {
    write_replay(log, moved_hub, path("flight.html"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    char expected[24];
    std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(shipped_planform("nexus").fingerprint()));
    EXPECT_EQ(e.file(), log);
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.field(), "planform_fingerprint");
    EXPECT_EQ(e.value(), expected);
  }
  EXPECT_FALSE(fs::exists(path("flight.html")));
}

TEST_F(ViewTest, MissingThreeJsSaysToRunInstallDeps) {
  const std::string log = simulate_four_point_hover(2.0);
  ReplayOptions options;
  options.viewer_dir = path("empty_viewer");
  try {
    replay_html(log, shipped_planform("nexus"), options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path("empty_viewer") + "/node_modules/three/build/three.module.min.js");
    EXPECT_NE(std::string(e.what()).find("three.js not found"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run tools/install-deps.sh"), std::string::npos) << e.what();
  }
}

TEST_F(ViewTest, CliWritesThePageOrPrintsOneLineAndExits1) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  const std::string log = simulate_four_point_hover(2.0);
  std::ostringstream out, err;
  EXPECT_EQ(cli::run({"view", log, "--planform", source_path("planforms/nexus.yaml"), "-o", path("flight.html")}, out, err), 0)
      << err.str();
  EXPECT_NE(out.str().find("201 display frames of 2000 log rows"), std::string::npos) << out.str();
  EXPECT_TRUE(fs::exists(path("flight.html")));

  write("no_err.csv", edit_column(read(log), "err_m", /*drop=*/true));
  std::ostringstream out2, err2;
  EXPECT_EQ(cli::run({"view", path("no_err.csv"), "--planform", source_path("planforms/nexus.yaml"), "-o", path("bad.html")},
                     out2, err2),
            1);
  const std::string message = err2.str();
  EXPECT_EQ(message.rfind("aerobat: error: " + path("no_err.csv") + ":2: err_m: missing column", 0), 0u) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << "one line";
  EXPECT_FALSE(fs::exists(path("bad.html")));
}

// ---- the page in headless Chromium ------------------------------------------------------------------------

std::string run_command(const std::string& command, int& exit_code) {
  std::string output;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    exit_code = -1;
    return "";
  }
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = ::pclose(pipe);
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

// The number after "key": in the script's one-line JSON (keys are unique in it).
double json_number(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return 0.0;
  }
  return std::strtod(json.c_str() + at + key.size() + 3, nullptr);
}

// The array of numbers after "key":[ ... ].
std::vector<double> json_numbers(const std::string& json, const std::string& key) {
  std::vector<double> values;
  std::size_t at = json.find("\"" + key + "\":[");
  if (at == std::string::npos) {
    ADD_FAILURE() << "no " << key << " in " << json;
    return values;
  }
  const char* p = json.c_str() + at + key.size() + 4;
  while (*p && *p != ']') {
    char* end = nullptr;
    values.push_back(std::strtod(p, &end));
    if (end == p) break;
    p = end;
    if (*p == ',') ++p;
  }
  return values;
}

TEST_F(ViewTest, BrowserShowsTheLogsAttitudeAtTheRequestedTimeOnANonBlankCanvas) {
  AEROBAT_SKIP_WITHOUT(testing::missing_viewer_node_modules(), "Prerequisites.ViewerNodeModulesAreInstalled");
  AEROBAT_SKIP_WITHOUT(testing::missing_chromium_or_node(), "Prerequisites.ChromiumAndNodeAreInstalled");
  const std::string chromium = testing::chromium_path();
  int code = 0;

  const double t_s = 12.5;
  const std::string log = simulate_four_point_hover(13.0);
  write_replay(log, shipped_planform("nexus"), path("flight.html"));
  const std::string command = "node '" + source_path("tools/viewer/screenshot.mjs") + "' '" + path("flight.html") +
                              "' --t 12.5 --out '" + path("shot.png") + "' --chromium '" + chromium + "' 2>&1";
  const std::string report = run_command(command, code);
  ASSERT_EQ(code, 0) << command << "\n" << report;

  EXPECT_EQ(json_number(report, "frames"), 1301) << "13 s at 1 kHz, every 10th row, and the last";
  EXPECT_EQ(json_number(report, "t"), t_s);
  EXPECT_NE(report.find("\"messages\":[]"), std::string::npos) << "no page errors, no network requests: " << report;

  // The canvas is not blank: a good part of it differs from the background, in many colours.
  const double pixels = json_number(report, "pixels"), non_background = json_number(report, "non_background");
  EXPECT_GT(non_background, 0.01 * pixels) << report;
  EXPECT_GT(json_number(report, "colours"), 20) << report;
  EXPECT_TRUE(fs::exists(path("shot.png")));

  // The drawn airplane's attitude, converted back to q_IB by the page, is the log's at 12.5 s.
  const identification::FlightLog flight = identification::load_flight_log(log);
  const std::size_t row = static_cast<std::size_t>(std::lround(t_s / 1e-3));
  ASSERT_NEAR(flight.t_s[row], t_s, 1e-9);
  const Eigen::Quaterniond q_log = flight.state[row].q_IB;
  const std::vector<double> q = json_numbers(report, "q_IB");
  ASSERT_EQ(q.size(), 4u) << report;
  const Eigen::Vector4d q_page(q[0], q[1], q[2], q[3]);
  const Eigen::Vector4d q_expected(q_log.w(), q_log.x(), q_log.y(), q_log.z());
  const double sign = q_page.dot(q_expected) < 0 ? -1.0 : 1.0;  // q and -q are one attitude
  EXPECT_LT((sign * q_page - q_expected).cwiseAbs().maxCoeff(), kQuaternionTolerance)
      << "page " << q_page.transpose() << ", log " << q_expected.transpose();
}

}  // namespace
}  // namespace aerobat::viz
