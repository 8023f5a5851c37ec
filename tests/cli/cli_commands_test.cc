// `aerobat simulate`, `aerobat trim` and `aerobat identify` run as commands: the built CLI
// (AEROBAT_CLI_PATH) as a child process on the shipped files, each test in its own temporary
// directory (/tmp/aerobat-cli-commands-<pid>-XXXXXX), checking the exit status, the printed values
// against the library's and against hand-derived answers, the files written, and one bad input each.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/trim.h"
#include "aerobat/identification/identify.h"
#include "aerobat/aero/coefficients_file.h"
#include "aerobat/simulation/scenario.h"
#include "cli_run.h"
#include "test_support.h"

namespace aerobat {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::lines_of;
using testing::read_text;
using testing::source_path;

std::vector<std::string> split(const std::string& line, char separator = ',') {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, separator)) out.push_back(cell);
  return out;
}

/// A CSV's rows as maps from column name to cell (comment lines skipped).
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  for (const std::string& line : lines_of(read_text(path))) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

/// A fresh directory per test and process: two runs of the suite on one machine never share one.
class CliCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = "/tmp/aerobat-cli-commands-" + std::to_string(::getpid()) + "-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Runs the built CLI with `args`; standard output and error are captured in files of the directory.
  CliRun run(const std::vector<std::string>& args) const { return testing::run_cli(dir_, args); }

  /// The bad-input contract (style.md): a non-zero exit, one line on standard error naming the field
  /// and the value, and no output file.
  void expect_one_line_error(const CliRun& r, int code, const std::vector<std::string>& needles, const std::string& output) const {
    EXPECT_EQ(r.code, code) << r.out << r.err;
    const std::vector<std::string> lines = lines_of(r.err);
    ASSERT_FALSE(lines.empty()) << "no message";
    EXPECT_EQ(lines[0].rfind("aerobat", 0), 0u) << r.err;
    for (const std::string& n : needles) EXPECT_NE(lines[0].find(n), std::string::npos) << "'" << n << "' in: " << r.err;
    // A usage error adds the documented "run 'aerobat <command> --help' for usage" hint, nothing else.
    for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_NE(lines[i].find("--help"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(output)) << output;
  }

  fs::path dir_;
};

using testing::nexus;

// --- aerobat simulate ------------------------------------------------------------------------------

TEST_F(CliCommand, SimulateWritesTheSameLogAndSummaryAsTheLibraryForTheShippedHelix) {
  const std::string scenario = source_path("data/scenarios/helix_coordinated.yaml");
  const CliRun r = run({"simulate", scenario, "-o", path("helix.csv")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::vector<std::string> out = lines_of(r.out);
  ASSERT_GE(out.size(), 3u) << r.out;
  EXPECT_EQ(out[0], "helix_coordinated: simple plant, coordinated look-up, helix trajectory, 30000 steps of 1 ms");
  EXPECT_EQ(out[1], "outcome: tracked (moment premise net)");
  EXPECT_EQ(out.back(), "wrote " + path("helix.csv"));

  // The library's run of the same file: the same log, byte for byte (the simulation is deterministic),
  // and the same position-error statistics as printed (3 significant digits).
  std::ostringstream log;
  const simulation::RunSummary s = simulation::run_scenario(simulation::load_scenario(scenario), &log);
  EXPECT_EQ(read_text(path("helix.csv")), log.str()) << "the CLI's log differs from the library's";
  char expected[160];
  std::snprintf(expected, sizeof expected, "position error (true state): RMS %.3g m, max %.3g m; after 10 s: RMS %.3g m, max %.3g m",
                s.rms_position_error_m, s.max_position_error_m, s.rms_position_error_after_transient_m,
                s.max_position_error_after_transient_m);
  EXPECT_EQ(out[2], expected);

  // The log itself: a row per step, the state at the start of the step (docs/identification.md,
  // section 4), so 30000 rows 1 ms apart from 0 to 29.999 s.
  const auto rows = read_csv(path("helix.csv"));
  ASSERT_EQ(rows.size(), 30000u);
  EXPECT_EQ(std::stod(rows.front().at("t_s")), 0.0);
  EXPECT_NEAR(std::stod(rows.back().at("t_s")), 29.999, 1e-9);
  EXPECT_NEAR(std::stod(rows[1].at("t_s")) - std::stod(rows[0].at("t_s")), 0.001, 1e-12);
}

TEST_F(CliCommand, SimulateRefusesAnUnknownPlantNamingTheOptionAndWritesNoLog) {
  const CliRun r = run({"simulate", source_path("data/scenarios/helix_coordinated.yaml"), "--plant", "exact", "-o", path("h.csv")});
  expect_one_line_error(r, 2, {"--plant", "exact"}, path("h.csv"));
}

TEST_F(CliCommand, SimulateRefusesANegativeStepNamingTheFieldAndWritesNoLog) {
  std::string text = read_text(source_path("data/scenarios/helix_coordinated.yaml"));
  text.replace(text.find("dt_s: 0.001"), 11, "dt_s: -0.001");
  text.replace(text.find("../../planforms/nexus.yaml"), 26, source_path("planforms/nexus.yaml"));
  std::ofstream(path("bad.yaml")) << text;
  const CliRun r = run({"simulate", path("bad.yaml"), "-o", path("h.csv")});
  expect_one_line_error(r, 1, {"dt_s", "-0.001"}, path("h.csv"));
}

// --- aerobat trim ----------------------------------------------------------------------------------

TEST_F(CliCommand, TrimPrintsTheLibrarysTrimsAndTheHoverWeight) {
  const CliRun r = run({"trim", source_path("planforms/nexus.yaml"), "--speed", "0:12:4", "-o", path("trim.csv")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("wrote " + path("trim.csv")), std::string::npos) << r.out;
  const auto rows = read_csv(path("trim.csv"));
  ASSERT_EQ(rows.size(), 8u) << "two models x four speeds";

  // The library's trims with the constants fitted in memory, as the command does by default.
  const aero::AerodynamicConstants c = aero::compute_constants(nexus());
  const dynamics::Vehicle simple(nexus(), std::make_shared<dynamics::SimpleModel>(c.simple));
  const std::vector<dynamics::TrimPoint> expected = dynamics::trim_sweep(simple, {0.0, 4.0, 8.0, 12.0});
  // The CSV has 10 significant digits: 1e-9 relative plus a floor for the zeros.
  auto near = [](const std::string& cell, double value) { return std::abs(std::stod(cell) - value) <= 1e-9 * std::abs(value) + 1e-15; };
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row.at("model"), "simple");
    EXPECT_EQ(row.at("found"), "1");
    EXPECT_EQ(row.at("feasible"), "1");
    EXPECT_TRUE(near(row.at("speed_mps"), expected[i].speed_mps)) << row.at("speed_mps");
    EXPECT_TRUE(near(row.at("alpha_deg"), expected[i].alpha_rad * 180.0 / testing::kPi)) << row.at("alpha_deg");
    EXPECT_TRUE(near(row.at("thrust_N"), expected[i].thrust_N)) << row.at("thrust_N");
    EXPECT_TRUE(near(rows[i + 4].at("alpha_deg"), expected[i].alpha_rad * 180.0 / testing::kPi)) << "finite_section: same force";
    EXPECT_EQ(rows[i + 4].at("model"), "finite_section");
  }
  // Hover: pitch 90 deg and T = m g, with g = 9.80665 m/s^2 written out.
  EXPECT_EQ(rows[0].at("alpha_deg"), "90");
  EXPECT_TRUE(near(rows[0].at("thrust_N"), nexus().mass->mass_kg * 9.80665)) << rows[0].at("thrust_N");
  char hover[128];
  std::snprintf(hover, sizeof hover, "simple: hover thrust %.10g N (max 3 N), 4 speeds, 4 feasible", nexus().mass->mass_kg * 9.80665);
  EXPECT_NE(r.out.find(hover), std::string::npos) << hover << " in: " << r.out;
}

TEST_F(CliCommand, TrimRefusesANegativeSpeedNamingTheOptionAndWritesNoFile) {
  const CliRun r = run({"trim", source_path("planforms/nexus.yaml"), "--speed", "-1", "-o", path("trim.csv")});
  expect_one_line_error(r, 1, {"--speed", "-1"}, path("trim.csv"));  // a range error is bad input (1), not usage (2)
}

// --- aerobat identify ------------------------------------------------------------------------------

/// A 3 s helix entered from an offset on the exact simple plant at a 5 ms step (excites both plates;
/// the log of tests/identification/identification_test.cc), written to `file` by the library.
void write_identification_log(const std::string& file) {
  std::ostringstream scenario;
  scenario << "scenario: identification\nplanform: " << source_path("planforms/nexus.yaml")
           << "\nplant: simple\nlookup: coordinated\ntrajectory: {type: helix, centre_m: [0, 0, -10], radius_m: 5.0, "
              "rate_radps: 0.8, climb_mps: 0.3, duration_s: 3}\nsimulation: {dt_s: 0.005, initial_offset_m: [0.3, -0.4, 0.2]}\n";
  std::ofstream log(file);
  simulation::run_scenario(simulation::parse_scenario(scenario.str(), "identification.yaml"), &log);
}

/// The final value of parameter `name` in the printed table ("k_h    [kg/m ]  eq +- se  final +- se  [lo, hi]").
double printed_final(const std::string& out, const std::string& name) {
  for (const std::string& line : lines_of(out)) {
    if (line.rfind(name + " ", 0) != 0) continue;
    std::istringstream in(line.substr(line.find(']') + 1));
    double eq, eq_se, final_value;
    std::string pm;
    in >> eq >> pm >> eq_se >> final_value;
    return final_value;
  }
  ADD_FAILURE() << name << " not printed in: " << out;
  return NAN;
}

TEST_F(CliCommand, IdentifyPrintsAndWritesTheTrueConstantsOfASimulatedLog) {
  write_identification_log(path("log.csv"));
  const CliRun r = run({"identify", path("log.csv"), "--planform", source_path("planforms/nexus.yaml"), "-o", path("id.yaml"),
                     "--summary", path("summary.txt")});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const aero::SimpleModelConstants truth = aero::compute_constants(nexus()).simple;
  const std::pair<const char*, double> constants[] = {
      {"k_h", truth.k_h_kg_m}, {"k_hp", truth.k_hp_kg_m}, {"k_v", truth.k_v_kg_m}, {"k_vp", truth.k_vp_kg_m}};
  // Printed with 8 significant digits: 1e-7 relative. The output error itself is exact to 1e-9
  // (identification_test.cc), so the print is the only error.
  for (const auto& [name, value] : constants) EXPECT_NEAR(printed_final(r.out, name), value, 1e-7 * value) << name;
  // The file holds the same constants at full precision: the truth to the method's 1e-9.
  const aero::AerodynamicConstants file = aero::load_coefficients(path("id.yaml"));
  EXPECT_NEAR(file.simple.k_h_kg_m, truth.k_h_kg_m, 1e-9 * truth.k_h_kg_m);
  EXPECT_NEAR(file.simple.k_hp_kg_m, truth.k_hp_kg_m, 1e-9 * truth.k_hp_kg_m);
  EXPECT_NEAR(file.simple.k_v_kg_m, truth.k_v_kg_m, 1e-9 * truth.k_v_kg_m);
  EXPECT_NEAR(file.simple.k_vp_kg_m, truth.k_vp_kg_m, 1e-9 * truth.k_vp_kg_m);
  EXPECT_NE(read_text(path("id.yaml")).find("identified from log.csv (output error, huber loss)"), std::string::npos);
  // What was identified, and nothing more: no lifting line was run, so the file has no strips.
  EXPECT_TRUE(file.strips.empty());
  EXPECT_EQ(read_text(path("id.yaml")).find("strips"), std::string::npos);
  // The simple plant trims on it; the finite-section model, which needs strips, is left out and says so.
  const CliRun trim = run({"trim", source_path("planforms/nexus.yaml"), "--coefficients", path("id.yaml"), "--speed",
                           "0:8:4", "-o", path("trim.csv")});
  ASSERT_EQ(trim.code, 0) << trim.err;
  EXPECT_NE(trim.out.find("finite_section: left out"), std::string::npos) << trim.out;
  EXPECT_EQ(read_text(path("trim.csv")).find("finite_section,"), std::string::npos);
  const CliRun forces = run({"forces", source_path("planforms/nexus.yaml"), "--coefficients", path("id.yaml")});
  EXPECT_EQ(forces.code, 1);
  EXPECT_NE(forces.err.find("plates: "), std::string::npos) << forces.err;
  // The summary file is what was printed, without the final "wrote" line.
  EXPECT_EQ(read_text(path("summary.txt")) + "wrote " + path("id.yaml") + "\n", r.out);
}

TEST_F(CliCommand, IdentifyWithEquationErrorOnlyPrintsConstantsWithinTheCentralDifferenceBias) {
  // docs/identification.md section 3: on exact logs the central difference biases the equation error
  // by about 9e-4 relative at a 5 ms step; 1e-2 bounds that, and a sign or factor error in a column
  // is 50 % or more (and a negative k is refused with exit 1).
  write_identification_log(path("log.csv"));
  const CliRun r = run({"identify", path("log.csv"), "--planform", source_path("planforms/nexus.yaml"), "-o", path("id.yaml"),
                     "--equation-error-only"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("solver: linear least squares (equation error)"), std::string::npos) << r.out;
  const aero::SimpleModelConstants truth = aero::compute_constants(nexus()).simple;
  EXPECT_NEAR(printed_final(r.out, "k_h"), truth.k_h_kg_m, 1e-2 * truth.k_h_kg_m);
  EXPECT_NEAR(printed_final(r.out, "k_hp"), truth.k_hp_kg_m, 1e-2 * truth.k_hp_kg_m);
  EXPECT_TRUE(fs::exists(path("id.yaml")));
}

TEST_F(CliCommand, IdentifyRefusesALogWithoutTheThrustColumnNamingItAndWritesNoFile) {
  write_identification_log(path("log.csv"));
  std::string text = read_text(path("log.csv"));
  text.replace(text.find("thrust_N"), 8, "thrust_X");
  std::ofstream(path("bad.csv")) << text;
  const CliRun r = run({"identify", path("bad.csv"), "--planform", source_path("planforms/nexus.yaml"), "-o", path("id.yaml")});
  expect_one_line_error(r, 1, {path("bad.csv") + ":2", "thrust_N: missing column"}, path("id.yaml"));
}

}  // namespace
}  // namespace aerobat
