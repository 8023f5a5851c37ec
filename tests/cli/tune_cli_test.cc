// `aerobat tune` end to end (docs/tuning.md), and --gains on simulate, compare and montecarlo.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "aerobat/simulation/tune.h"
#include "test_support.h"

namespace aerobat {
namespace {

namespace fs = std::filesystem;
using testing::lines_of;
using testing::read_text;
using testing::source_path;

struct CliRun {
  int code = -1;
  std::string out, err;
};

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
  CliRun run(const std::vector<std::string>& args) const {
    auto quoted = [](const std::string& s) {
      std::string q = "'";
      for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    };
    std::string command = quoted(AEROBAT_CLI_PATH);
    for (const std::string& a : args) command += " " + quoted(a);
    command += " > " + quoted(path("stdout.txt")) + " 2> " + quoted(path("stderr.txt"));
    const int status = std::system(command.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(path("stdout.txt"));
    r.err = read_text(path("stderr.txt"));
    return r;
  }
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
  EXPECT_LE(gains.cost_after, gains.cost_before);
  ASSERT_EQ(gains.training.size(), 1u);
  EXPECT_EQ(gains.training[0].file, path("train.yaml"));
  EXPECT_TRUE(fs::exists(path("gains.yaml.journal")));

  // The same command again: every evaluation from the journal, the same file.
  const std::string written = read_text(path("gains.yaml"));
  fs::remove(path("gains.yaml"));
  const CliRun again = run(args);
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("(" + std::to_string(gains.evaluations) + " from the journal)"), std::string::npos) << again.out;
  EXPECT_EQ(read_text(path("gains.yaml")), written);

  // simulate --gains flies the tuned gains: its summary is the held-out "after".
  const CliRun sim = run({"simulate", path("held.yaml"), "--gains", path("gains.yaml"), "--no-log"});
  ASSERT_EQ(sim.code, 0) << sim.err;
  const CliRun plain = run({"simulate", path("held.yaml"), "--no-log"});
  ASSERT_EQ(plain.code, 0) << plain.err;
  auto error_line = [](const std::string& out) { return out.substr(out.find("position error"), 60); };
  if (gains.values != simulation::parameter_values(simulation::load_scenario(path("held.yaml")), gains.law)) {
    EXPECT_NE(error_line(sim.out), error_line(plain.out));
  }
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
  std::ofstream(path("bad.yaml")) << "tuned_gains: 1\ncontroller: backstepping\ngains:\n  k_pzi: 1\n";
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
