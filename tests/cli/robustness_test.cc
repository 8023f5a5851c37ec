// Issue 13: nothing silently wrong, nothing overwritten. One test per defect the fuzzing campaign and
// the edge-case runs found (each failed before its fix), and the fault tests: a full disk, SIGTERM or
// SIGINT during `report` and `montecarlo`, a killed Monte Carlo campaign resumed from its shards.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "aerobat/aero/fit.h"
#include "cli/app.h"
#include "aerobat/error.h"
#include "aerobat/aero/coefficients_file.h"
#include "aerobat/io/files.h"
#include "aerobat/report/report_writer.h"
#include "aerobat/simulation/scenario.h"
#include "test_support.h"

namespace aerobat {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::source_path;

struct Result {
  int code;
  std::string out, err;
};

Result run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = cli::run(args, out, err);
  return {code, out.str(), err.str()};
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// The scenario file `name` of data/scenarios with its planform path made absolute, `from` replaced by
/// `to` (one occurrence; "" = unchanged).
std::string scenario_text(const std::string& name, const std::string& from = "", const std::string& to = "") {
  std::string text = read_text(source_path("data/scenarios/" + name));
  const std::string relative = "../../planforms/";
  text.replace(text.find(relative), relative.size(), source_path("planforms/"));
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

/// Files in `dir` whose name starts with `prefix`.
int count_with_prefix(const fs::path& dir, const std::string& prefix) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string().rfind(prefix, 0) == 0;
  return n;
}

class Robustness : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerobat_robustness_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// --- 2, 3: -o onto a symbolic link, a FIFO, a device or an input ------------------------------------

TEST_F(Robustness, OutputThroughASymbolicLinkIsRefusedAndTheLinkAndItsTargetStay) {
  write(path("target.csv"), "previous");
  fs::create_symlink(path("target.csv"), path("link.csv"));
  const Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "-o", path("link.csv")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("symbolic link"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(fs::is_symlink(path("link.csv")));
  EXPECT_EQ(read_text(path("target.csv")), "previous");
}

TEST_F(Robustness, OutputOntoAFifoOrADeviceIsRefusedAndTheNodeStays) {
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "-o", path("fifo")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("not a regular file (a FIFO)"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_fifo(path("fifo")));
  // /dev/null: as root the old code renamed a CSV file over the device node.
  r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "-o", "/dev/null"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("a device"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(Robustness, OutputEqualToAnInputIsRefusedWhateverItsSpelling) {
  fs::copy_file(source_path("planforms/elliptic_ar8.yaml"), path("p.yaml"));
  const std::string original = read_text(path("p.yaml"));
  Result r = run_cli({"sweep", path("p.yaml"), "--alpha", "10", "-o", path("p.yaml")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("is also an input"), std::string::npos) << r.err;
  // Another spelling and a hard link are the same file.
  fs::create_hard_link(path("p.yaml"), path("hard.yaml"));
  r = run_cli({"fit", path("p.yaml"), "-n", "8", "--alpha", "0:90:30", "-o", (dir_ / "." / "hard.yaml").string()});
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_EQ(read_text(path("p.yaml")), original);
  // view LOG -o LOG: refused before the log is read.
  write(path("l.csv"), "not read");
  r = run_cli({"view", path("l.csv"), "--planform", path("p.yaml"), "-o", path("l.csv")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("is also an input"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(path("l.csv")), "not read");
}

TEST_F(Robustness, MonteCarloChecksItsOutputLocationBeforeAnyRun) {
  write(path("s.yaml"), scenario_text("four_point_hover_beta.yaml"));
  const auto start = std::chrono::steady_clock::now();
  const Result r = run_cli({"montecarlo", path("s.yaml"), "-n", "100000", "-o", path("missing/mc.csv")});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 30.0) << "100000 runs flown before the output was checked";
  EXPECT_EQ(r.out.find("runs"), std::string::npos) << r.out;
}

// --- 6: zero-step simulations -------------------------------------------------------------------

TEST_F(Robustness, SimulationsWithoutASingleStepAreRefusedAtParseTime) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"dt_s: 0.001", "dt_s: 1e-300"}, {"dt_s: 0.001", "dt_s: 0.001\n  duration_s: 1e-12"},
           {"dt_s: 0.001", "dt_s: 0.001\n  duration_s: 0.0004"}}) {
    try {
      simulation::parse_scenario(scenario_text("hover_to_hover_beta.yaml", from, to), "s.yaml");
      ADD_FAILURE() << to << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("between 1 and 10^8 steps"), std::string::npos) << e.what();
    }
  }
  write(path("s.yaml"), scenario_text("hover_to_hover_beta.yaml"));
  for (const char* duration : {"0", "1e-12"}) {
    const Result r = run_cli({"montecarlo", path("s.yaml"), "-n", "2", "--duration-s", duration, "-o", path("mc.csv")});
    EXPECT_EQ(r.code, 1) << duration << ": " << r.out;
    EXPECT_NE(r.err.find("--duration-s"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("mc.csv")));
  }
}

// --- 7: finite but absurd coefficients ------------------------------------------------------------

std::string small_coefficients() {
  const geometry::Planform p = testing::shipped_planform("rectangular_ar4");
  aero::FitProvenance provenance;
  provenance.solver = "newton";
  return aero::write_coefficients(aero::fitted_coefficients(p, aero::fit_planform(p), provenance));
}

TEST(Plausibility, CoefficientsFarOutsideAnyAircraftAreRefusedNamingTheField) {
  const std::string good = small_coefficients();
  EXPECT_NO_THROW(aero::parse_coefficients(good, "c.yaml"));
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"k_F: ", "k_F: 1e308"}, {"k_h_kg_m: ", "k_h_kg_m: 1e300"}, {"chord_m: ", "chord_m: 1e6"},
           {"air_density_kg_m3: ", "air_density_kg_m3: 1e5"}}) {
    // The first k_F in the file is the plate's (not read); the strips' come after "strips:".
    std::string text = good;
    const std::size_t from = key == "k_F: " ? text.find("strips:") : 0;
    const std::size_t at = text.find(key, from);
    ASSERT_NE(at, std::string::npos) << key;
    text.replace(at, text.find_first_of(",}\n", at) - at, value);
    try {
      aero::parse_coefficients(text, "c.yaml");
      ADD_FAILURE() << value << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("implausible"), std::string::npos) << e.what();
    }
  }
}

TEST(Plausibility, ADuplicatedStripLineIsRefused) {
  std::string text = small_coefficients();
  const std::size_t begin = text.find("      - {surface:");
  const std::size_t end = text.find('\n', begin) + 1;
  text.insert(end, text.substr(begin, end - begin));
  try {
    aero::parse_coefficients(text, "c.yaml");
    FAIL() << "duplicated strip accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate strip"), std::string::npos) << e.what();
  }
}

// --- 8: misleading messages -------------------------------------------------------------------------

TEST_F(Robustness, CrOnlyLineEndsAreReadAsLineEnds) {
  std::string text = read_text(source_path("planforms/rectangular_ar6.yaml"));
  for (char& ch : text) ch = ch == '\n' ? '\r' : ch;
  write(path("cr.yaml"), text);
  const Result r = run_cli({"sweep", path("cr.yaml"), "--alpha", "10", "-o", path("s.csv")});
  EXPECT_EQ(r.code, 0) << r.err;  // was "file is empty"
}

TEST(Messages, AnEchoedLineIsBoundedAndOneLine) {
  const std::string nested = "aircraft: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  try {
    geometry::parse_planform(nested, "nested.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_LE(message.size(), InputError::kMaxMessageBytes);
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_NE(message.find("nested.yaml"), std::string::npos) << message;
  }
  const InputError long_value("f.csv", 3, "x", "bad", std::string(5000000, 'x'));
  EXPECT_LE(std::string(long_value.what()).size(), InputError::kMaxMessageBytes);
  EXPECT_NE(std::string(long_value.what()).find("more bytes"), std::string::npos);
}

// Found by planform_fuzz: yaml-cpp 0.7's LoadAll adds empty documents forever at a ',' that starts a
// line (yaml-cpp issue 1040); every YAML reader hung on it.
TEST(Messages, AStrayCommaIsASyntaxErrorNotAHang) {
  for (const char* text : {",", "# comment\n, x\n", "aircraft: x\n---\n,\n"}) {
    try {
      geometry::parse_planform(text, "comma.yaml");
      ADD_FAILURE() << text << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("comma.yaml"), std::string::npos) << e.what();
    }
  }
}

TEST(Messages, AMistypedSubcommandGetsADidYouMean) {
  const Result r = run_cli({"swep", source_path("planforms/elliptic_ar8.yaml")});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown command 'swep'; did you mean 'sweep'?"), std::string::npos) << r.err;
}

TEST(Messages, AnAbsurdInitialOffsetIsRefusedAsInputNotReportedAsABlowUp) {
  try {
    simulation::parse_scenario(scenario_text("hover_to_hover_beta.yaml", "initial_offset_m: [0.05", "initial_offset_m: [-1e308"),
                               "s.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("simulation.initial_offset_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lost_position_m"), std::string::npos) << e.what();
  }
}

// --- 9: lax option parsing ------------------------------------------------------------------------

TEST_F(Robustness, NumbersOnTheCommandLineAreParsedStrictly) {
  write(path("s.yaml"), scenario_text("four_point_hover_beta.yaml"));
  const std::string planform = source_path("planforms/elliptic_ar8.yaml");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"montecarlo", path("s.yaml"), "--shard", "1/99999999999999999999", "-o", path("mc.csv")}, "--shard"},
      {{"montecarlo", path("s.yaml"), "--seed", "-1", "-o", path("mc.csv")}, "seed"},
      {{"montecarlo", path("s.yaml"), "--threads", "100000", "-o", path("mc.csv")}, "threads"},
      {{"montecarlo", path("s.yaml"), "--duration-s", "0", "-o", path("mc.csv")}, "--duration-s"},
      {{"montecarlo", path("s.yaml"), "-n", "4", "--shard", "1/5", "-o", path("mc.csv")}, "more shards than runs"},
      {{"sweep", planform, "--alpha", "0x10", "-o", path("s.csv")}, "--alpha"},
      {{"forces", planform, "--speed", "0x10", "-o", path("f.csv")}, "--speed"},
      {{"report", "--planform", planform, "-n", "0x10", "-o", path("r")}, "n-stations"},
  };
  for (const auto& [args, needle] : cases) {
    const Result r = run_cli(args);
    EXPECT_NE(r.code, 0) << args[0] << " " << args[args.size() - 3] << ": " << r.out;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("mc.csv")) || fs::exists(path("s.csv")) || fs::exists(path("f.csv")));
  }
}

// --- 5: an unconverged identify, and the fingerprint refusal (8) ----------------------------------

/// A 3 s helix log of the simple model (600 rows), written by `aerobat simulate`.
std::string simulated_log(const fs::path& dir) {
  const std::string scenario = (dir / "helix.yaml").string(), log = (dir / "helix.csv").string();
  write(scenario, "scenario: helix\nplanform: " + source_path("planforms/nexus.yaml") +
                      "\nplant: simple\nlookup: coordinated\ntrajectory: {type: helix, centre_m: [0, 0, -10], "
                      "radius_m: 5.0, rate_radps: 0.8, climb_mps: 0.3, duration_s: 3}\nsimulation: {dt_s: 0.005, "
                      "initial_offset_m: [0.3, -0.4, 0.2]}\n");
  const Result r = run_cli({"simulate", scenario, "-o", log});
  EXPECT_EQ(r.code, 0) << r.err;
  return log;
}

TEST_F(Robustness, AnUnconvergedIdentificationWritesNoCoefficientsFile) {
  const std::string log = simulated_log(dir_);
  const Result r = run_cli({"identify", log, "--planform", source_path("planforms/nexus.yaml"), "--max-iterations", "1",
                            "-o", path("id.yaml"), "--summary", path("id.txt")});
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("id.yaml"))) << read_text(path("id.yaml"));
  EXPECT_NE(read_text(path("id.txt")).find("solver:"), std::string::npos);  // the summary says what happened
  // Converged: the file carries its solver status.
  const Result ok = run_cli({"identify", log, "--planform", source_path("planforms/nexus.yaml"), "-o", path("id.yaml")});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(read_text(path("id.yaml")).find("status: \"converged: Ceres"), std::string::npos) << read_text(path("id.yaml"));
}

TEST_F(Robustness, TheFingerprintRefusalShowsBothFingerprintsAndFiles) {
  const std::string log = simulated_log(dir_);
  // Same aircraft name, different geometry: the message must tell them apart.
  std::string planform = read_text(source_path("planforms/nexus.yaml"));
  const std::size_t at = planform.find("air_density_kg_m3: 1.225");
  ASSERT_NE(at, std::string::npos);
  planform.replace(at, 24, "air_density_kg_m3: 1.2");  // the fingerprint holds the density
  write(path("other.yaml"), planform);
  const Result r = run_cli({"identify", log, "--planform", path("other.yaml"), "-o", path("id.yaml")});
  EXPECT_EQ(r.code, 1);
  char own[40];
  std::snprintf(own, sizeof own, "(fingerprint %016llx)",
                static_cast<unsigned long long>(geometry::load_planform(source_path("planforms/nexus.yaml")).fingerprint()));
  EXPECT_NE(r.err.find(own), std::string::npos) << "the log's planform: " << r.err;
  const std::size_t first = r.err.find("(fingerprint ");
  EXPECT_NE(r.err.find("(fingerprint ", first + 1), std::string::npos) << "the planform's own: " << r.err;
  EXPECT_NE(r.err.find(path("other.yaml")), std::string::npos) << r.err;
}

// --- 10 and the fault tests: signals, a full disk, resuming ----------------------------------------

/// Starts the CLI as a child process (standard output and error to `log`). Everything is allocated
/// before fork(): the test process may have threads, and the child only calls open, dup2 and execv.
pid_t spawn_cli(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> copy = args;
  std::string cli = AEROBAT_CLI_PATH;
  std::vector<char*> argv;
  argv.push_back(cli.data());
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Waits until `done()` holds (polling) or `timeout_s` passes; true if it held.
template <typename Done>
bool wait_for(Done done, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

TEST_F(Robustness, ASignalDuringReportLeavesThePreviousReportAndNoPartialDirectory) {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    fs::create_directories(path("rep"));
    write(path("rep/index.md"), "previous report");
    const pid_t pid = spawn_cli({"report", "--planform", source_path("planforms/nexus.yaml"), "--planforms-dir",
                                 source_path("planforms"), "-o", path("rep")},
                                path("report.log"));
    ASSERT_GT(pid, 0);
    // The temporary directory appears when the writer starts; the sweeps that follow take seconds.
    const bool started = wait_for([&] { return count_with_prefix(dir_, ".rep.partial") > 0; }, 120.0);
    ::kill(pid, signal_number);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(started) << read_text(path("report.log"));
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << read_text(path("report.log"));
    EXPECT_EQ(read_text(path("rep/index.md")), "previous report");
    EXPECT_TRUE(testing::no_partial_report(dir_, "rep"));
  }
}

TEST_F(Robustness, AStalePartialDirectoryOfAKilledRunIsRemovedByTheNextOne) {
  // A pid that does not run: our own child, already reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  fs::create_directories(dir_ / (".rep.partial-" + std::to_string(child)));
  fs::create_directories(dir_ / ".rep.partial");  // the name before the pid was added
  fs::create_directories(dir_ / (".rep.partial-" + std::to_string(::getpid())));  // a live run: left alone
  { const report::ReportWriter writer(path("rep"), "gnuplot"); }
  EXPECT_FALSE(fs::exists(dir_ / (".rep.partial-" + std::to_string(child))));
  EXPECT_FALSE(fs::exists(dir_ / ".rep.partial"));
}

TEST_F(Robustness, ASignalDuringMonteCarloLeavesThePreviousRunsFileAndNoTemporaryFile) {
  write(path("s.yaml"), scenario_text("four_point_hover_beta.yaml"));
  write(path("mc.csv"), "previous runs");
  const pid_t pid = spawn_cli({"montecarlo", path("s.yaml"), "-n", "100000", "--threads", "1", "-o", path("mc.csv")},
                              path("mc.log"));
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << read_text(path("mc.log"));
  EXPECT_EQ(read_text(path("mc.csv")), "previous runs");
  EXPECT_EQ(count_with_prefix(dir_, ".mc.csv.tmp"), 0);
}

TEST_F(Robustness, ASignalDuringCompareLeavesThePreviousMetricsAndNoStagingFolder) {
  write(path("s.yaml"), scenario_text("four_point_hover_beta.yaml"));
  fs::create_directories(path("cmp"));
  write(path("cmp/metrics.csv"), "previous metrics");
  const pid_t pid = spawn_cli({"compare", path("s.yaml"), "--threads", "1", "-o", path("cmp")}, path("cmp.log"));
  ASSERT_GT(pid, 0);
  // The staging folder appears before the first run; the 24 runs of 55 s each take far longer than this.
  const bool started = wait_for([&] { return count_with_prefix(dir_ / "cmp", ".logs.tmp") > 0; }, 60.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(started) << read_text(path("cmp.log"));
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << read_text(path("cmp.log"));
  EXPECT_EQ(read_text(path("cmp/metrics.csv")), "previous metrics");
  EXPECT_EQ(count_with_prefix(dir_ / "cmp", ".logs.tmp"), 0);
}

TEST_F(Robustness, AKilledShardedMonteCarloCampaignResumesFromItsCompleteShards) {
  write(path("s.yaml"), scenario_text("four_point_hover_beta.yaml"));
  const std::vector<std::string> common = {"montecarlo", path("s.yaml"), "-n", "4", "--duration-s", "6", "--resume"};
  auto shard = [&](int i) {
    std::vector<std::string> args = common;
    args.insert(args.end(), {"--shard", std::to_string(i) + "/2", "-o", path("mc." + std::to_string(i) + ".csv")});
    return args;
  };
  ASSERT_EQ(run_cli(shard(1)).code, 0);
  const std::string first = read_text(path("mc.1.csv"));
  // Shard 2 is killed halfway: nothing of it stays.
  const pid_t pid = spawn_cli(shard(2), path("mc2.log"));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ::kill(pid, SIGTERM);
  ::waitpid(pid, nullptr, 0);
  write(path("mc.2.csv"), read_text(path("mc.1.csv")).substr(0, 300));  // or a truncated file from a power cut
  // The same job list again: shard 1 is complete and skipped, shard 2 is run.
  const Result again = run_cli(shard(1));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("skipped (--resume)"), std::string::npos) << again.out;
  EXPECT_EQ(read_text(path("mc.1.csv")), first);
  const Result second = run_cli(shard(2));
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_NE(second.out.find("running it"), std::string::npos) << second.out;
  const Result merged = run_cli({"montecarlo-merge", path("mc.1.csv"), path("mc.2.csv"), "-o", path("mc.csv")});
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_NE(merged.out.find("4 runs"), std::string::npos) << merged.out;
  // The independent answer: the unsharded campaign gives the same bytes (runs are seeded by index).
  ASSERT_EQ(run_cli({"montecarlo", path("s.yaml"), "-n", "4", "--duration-s", "6", "-o", path("whole.csv")}).code, 0);
  EXPECT_EQ(read_text(path("mc.csv")), read_text(path("whole.csv")));
}

TEST_F(Robustness, AFullDiskDuringAWriteLeavesThePreviousFileAndNoTemporaryFile) {
  write(path("s.csv"), "previous");
  io::testing::fail_next_writes(1);
  const Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "-o", path("s.csv")});
  io::testing::fail_next_writes(0);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(path("s.csv")), "previous");
  EXPECT_EQ(count_with_prefix(dir_, ".s.csv.tmp"), 0);
}

TEST_F(Robustness, ARealFullFilesystemLeavesThePreviousFileAndNoTemporaryFile) {
  fs::create_directories(path("small"));
  if (::geteuid() != 0 || ::mount("tmpfs", path("small").c_str(), "tmpfs", 0, "size=16k") != 0) {
    GTEST_SKIP() << "needs root and permission to mount a 16 kB tmpfs";
  }
  write(path("small/st.csv"), "previous");
  // The per-station table of 91 angles x 80 stations is about 1 MB.
  const Result r = run_cli({"sweep", source_path("planforms/rectangular_ar6.yaml"), "--stations", "-o", path("small/st.csv")});
  const std::string previous = read_text(path("small/st.csv"));
  const int leftovers = count_with_prefix(path("small"), ".st.csv.tmp");
  ::umount(path("small").c_str());
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(previous, "previous");
  EXPECT_EQ(leftovers, 0);
}

// --- Also seen ---------------------------------------------------------------------------------

TEST_F(Robustness, TheSweepSummaryNamesOnlyTheAnglesWhoseRowsHoldARegularisedAnswer) {
  // With the linear law the 90 deg solve is skipped (regularised=0 in its row); the summary said a
  // regularised answer was returned there.
  const Result r = run_cli({"sweep", source_path("planforms/rectangular_ar6.yaml"), "--alpha", "85:90:1", "--section-law",
                            "linear", "-o", path("s.csv")});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = read_text(path("s.csv"));
  const std::size_t row = csv.find("\nhorizontal,90,");
  ASSERT_NE(row, std::string::npos) << csv;
  const std::string line = csv.substr(row + 1, csv.find('\n', row + 1) - row - 1);
  ASSERT_EQ(line.back(), '0') << line;  // regularised = 0
  EXPECT_EQ(r.out.find("regularised answer returned at alpha = 90"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace aerobat
