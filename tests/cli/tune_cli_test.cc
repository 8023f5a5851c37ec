// `aerobat tune` end to end (docs/tuning.md), and --gains on simulate, compare and montecarlo.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aerobat/simulation/tune.h"
#include "cli_run.h"
#include "test_support.h"

namespace aerobat {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::lines_of;
using testing::read_text;
using testing::source_path;

/// A tiny hover step: 1 s at 2 ms steps.
std::string tiny_hover(const std::string& name) {
  return "scenario: " + name + "\n"
         "planform: " + source_path("planforms/nexus.yaml") + "\n"
         "lookup: beta_coordinated\n"
         "trajectory:\n"
         "  type: waypoints\n"
         "  waypoints:\n"
         "    - p_m: [0, 0, -5]\n"
         "      hold_s: 0.2\n"
         "      transition_s: 0.6\n"
         "    - p_m: [0.3, 0, -5]\n"
         "      hold_s: 0.2\n"
         "simulation:\n"
         "  dt_s: 0.002\n"
         "  initial_offset_m: [0.1, 0.0, 0.0]\n"
         "  transient_s: 0.5\n";
}

/// The cells of the table row of `scenario` in the held-out table of tune's output (after its title),
/// trimmed: scenario, outcome before, outcome after, then each figure before and after.
std::vector<std::string> held_out_row(const std::string& out, const std::string& scenario) {
  const std::size_t table = out.find("held-out set:");
  if (table == std::string::npos) return {};
  const std::size_t at = out.find("| " + scenario + " |", table);
  if (at == std::string::npos) return {};
  std::istringstream row(out.substr(at + 1, out.find('\n', at) - at - 1));
  std::vector<std::string> cells;
  std::string cell;
  while (std::getline(row, cell, '|')) {
    const std::size_t first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
    if (first != std::string::npos) cells.push_back(cell.substr(first, last - first + 1));
  }
  return cells;
}

/// A cost as the error message writes it: 17 significant digits.
std::string g17(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

class TuneCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::unique_temp_dir("aerobat-tune-cli");
    std::ofstream(path("train.yaml")) << tiny_hover("train");
    std::ofstream(path("held.yaml")) << tiny_hover("held");
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  CliRun run(const std::vector<std::string>& args) const { return testing::run_cli(dir_, args); }
  /// A non-zero exit, one line naming `needle` (plus the usage hint of a usage error), no output.
  void expect_one_line_error(const CliRun& r, const std::string& needle, const std::string& output) const {
    EXPECT_NE(r.code, 0) << r.out << r.err;
    const std::vector<std::string> lines = lines_of(r.err);
    ASSERT_FALSE(lines.empty());
    EXPECT_NE(lines[0].find(needle), std::string::npos) << r.err;
    for (std::size_t i = 1; i < lines.size(); ++i) EXPECT_NE(lines[i].find("--help"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(output)) << output;
  }
  fs::path dir_;
};

TEST_F(TuneCli, TuneWritesAGainsFileThatSimulateAppliesAndRerunningReplaysTheJournal) {
  const std::vector<std::string> args = {"tune", path("train.yaml"), "--controller", "backstepping", "-o",
                                         path("gains.yaml"), "--held-out", path("held.yaml"), "--budget", "6",
                                         "--threads", "1"};
  const CliRun first = run(args);
  ASSERT_EQ(first.code, 0) << first.out << first.err;
  EXPECT_NE(first.out.find("training cost: before"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("| held |"), std::string::npos) << first.out;
  EXPECT_NE(first.out.find("(0 from the journal)"), std::string::npos) << first.out;
  const simulation::TunedGains gains = simulation::read_tuned_gains(path("gains.yaml"));
  EXPECT_EQ(gains.law, control::ControllerLaw::kBackstepping);
  // Six evaluations are fewer than BOBYQA's 17 interpolation points: the budget, not convergence, ends it.
  EXPECT_EQ(gains.stop_reason, "evaluation budget used");
  // The first trust-region points improve on the thesis's gains on this hover (a search that moved nothing
  // would report its start: cost_after == cost_before).
  EXPECT_LT(gains.cost_after, gains.cost_before);
  ASSERT_EQ(gains.training.size(), 1u);
  EXPECT_EQ(gains.training[0].file, path("train.yaml"));
  EXPECT_TRUE(fs::exists(path("gains.yaml.journal")));
  // The file's gains, flown again in this process, cost exactly the file's cost_after.
  const simulation::TuneProblem problem({simulation::tune_scenario(simulation::load_scenario(path("train.yaml")))},
                                        gains.law);
  const double flown = problem.cost(gains.values, 1);
  EXPECT_EQ(std::memcmp(&flown, &gains.cost_after, sizeof(double)), 0) << flown << " against " << gains.cost_after;

  // The same command again: every evaluation from the journal, the same file.
  const std::string written = read_text(path("gains.yaml"));
  fs::remove(path("gains.yaml"));
  const CliRun again = run(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("(" + std::to_string(gains.evaluations) + " from the journal)"), std::string::npos) << again.out;
  EXPECT_EQ(read_text(path("gains.yaml")), written);

  // simulate --gains flies the tuned gains: its RMS error and peak moment are the held-out "after" of
  // tune's table, and simulate without them flies the "before" (the scenario's own gains, the start).
  ASSERT_NE(gains.values, simulation::parameter_values(simulation::load_scenario(path("held.yaml")), gains.law));
  const std::vector<std::string> row = held_out_row(first.out, "held");
  ASSERT_EQ(row.size(), 13u) << first.out;  // scenario, two outcomes, five figures before and after
  const std::string rms_before = row[3], rms_after = row[4], peak_before = row[5], peak_after = row[6];
  const CliRun sim = run({"simulate", path("held.yaml"), "--gains", path("gains.yaml"), "--no-log"});
  ASSERT_EQ(sim.code, 0) << sim.err;
  EXPECT_NE(sim.out.find("position error (true state): RMS " + rms_after + " m,"), std::string::npos)
      << "after " << rms_after << ":\n" << sim.out;
  EXPECT_NE(sim.out.find("peak moment " + peak_after + " N m"), std::string::npos) << "after " << peak_after << ":\n" << sim.out;
  const CliRun plain = run({"simulate", path("held.yaml"), "--no-log"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_NE(plain.out.find("position error (true state): RMS " + rms_before + " m,"), std::string::npos)
      << "before " << rms_before << ":\n" << plain.out;
  EXPECT_NE(plain.out.find("peak moment " + peak_before + " N m"), std::string::npos)
      << "before " << peak_before << ":\n" << plain.out;
}

TEST_F(TuneCli, AJournalWhoseCostsThisBuildDoesNotComputeIsRefusedWithoutAGainsFile) {
  const std::vector<std::string> args = {"tune", path("train.yaml"), "--controller", "backstepping", "-o",
                                         path("g.yaml"), "--budget", "2", "--threads", "1", "--journal", path("j.txt")};
  ASSERT_EQ(run(args).code, 0);
  fs::remove(path("g.yaml"));
  // The start's cost one bit up: what a journal of a build with other physics would replay.
  std::vector<std::string> lines = lines_of(read_text(path("j.txt")));
  ASSERT_GE(lines.size(), 2u);
  const std::size_t cost_at = lines[1].rfind(' ') + 1;
  const double cost = std::strtod(lines[1].c_str() + cost_at, nullptr);
  char edited[40];
  std::snprintf(edited, sizeof edited, "%a", std::nextafter(cost, 2.0 * cost));
  lines[1] = lines[1].substr(0, cost_at) + edited;
  {
    std::ofstream journal(path("j.txt"));
    for (const std::string& line : lines) journal << line << "\n";
  }
  const CliRun r = run(args);
  EXPECT_EQ(r.code, 1);
  EXPECT_FALSE(fs::exists(path("g.yaml")));
  // The search ran (its progress lines, "tune: ..."), then one error line.
  std::vector<std::string> errors;
  for (const std::string& line : lines_of(r.err)) {
    if (line.rfind("tune: ", 0) != 0) errors.push_back(line);
  }
  ASSERT_EQ(errors.size(), 1u) << r.err;
  EXPECT_NE(errors[0].find("the journal's costs are not what this build computes"), std::string::npos) << r.err;
  EXPECT_NE(errors[0].find(path("j.txt") + ": cost_before"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(g17(std::nextafter(cost, 2.0 * cost))), std::string::npos) << "the journal's value: " << r.err;
  EXPECT_NE(r.err.find(g17(cost)), std::string::npos) << "this build's value: " << r.err;
}

TEST_F(TuneCli, HeldOutScenarioWithTheOtherLawsGainsIsRefusedBeforeTheSearch) {
  std::ofstream(path("held_k_eta.yaml")) << tiny_hover("held_k_eta") << "controller:\n  k_eta: 30\n";
  const CliRun r = run({"tune", path("train.yaml"), "--controller", "lqr", "-o", path("g.yaml"), "--held-out",
                        path("held_k_eta.yaml"), "--budget", "2", "--journal", path("j.txt")});
  EXPECT_EQ(r.code, 1);
  expect_one_line_error(r, "controller.k_eta", path("g.yaml"));
  EXPECT_NE(r.err.find(path("held_k_eta.yaml")), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("j.txt"))) << "the search ran";
}

TEST_F(TuneCli, UnknownControllerIsAUsageError) {
  const CliRun r = run({"tune", path("train.yaml"), "--controller", "pid", "-o", path("g.yaml")});
  EXPECT_EQ(r.code, 2);
  expect_one_line_error(r, "--controller", path("g.yaml"));
}

TEST_F(TuneCli, AJournalOfAnotherBudgetIsRefusedInOneLine) {
  const CliRun first = run({"tune", path("train.yaml"), "--controller", "backstepping", "-o", path("g.yaml"),
                            "--budget", "2", "--journal", path("j.txt")});
  ASSERT_EQ(first.code, 0) << first.err;
  const CliRun r = run({"tune", path("train.yaml"), "--controller", "backstepping", "-o", path("h.yaml"),
                        "--budget", "3", "--journal", path("j.txt")});
  EXPECT_EQ(r.code, 1);
  expect_one_line_error(r, "another search", path("h.yaml"));
}

TEST_F(TuneCli, GainsFileWithAnUnknownKeyIsRefusedBySimulate) {
  std::ofstream(path("bad.yaml")) << "tuned_gains: 2\ncontroller: backstepping\ngains:\n  k_pzi: 1\n";
  const CliRun r = run({"simulate", path("held.yaml"), "--gains", path("bad.yaml"), "-o", path("log.csv")});
  EXPECT_EQ(r.code, 1);
  expect_one_line_error(r, "gains.k_pzi", path("log.csv"));
}

TEST_F(TuneCli, OutputOverAnInputIsRefused) {
  const std::string before = read_text(path("train.yaml"));
  const CliRun r = run({"tune", path("train.yaml"), "--controller", "backstepping", "-o", path("train.yaml")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("is also an input"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(path("train.yaml")), before);
}

}  // namespace
}  // namespace aerobat
