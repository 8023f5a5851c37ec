// The closed-loop campaigns of issue 5: the fidelity comparison and the Monte Carlo, with its shards.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/app.h"
#include "aerobat/error.h"
#include "aerobat/io/csv.h"
#include "aerobat/io/files.h"
#include "aerobat/simulation/compare.h"
#include "aerobat/simulation/monte_carlo.h"
#include "cli/progress.h"
#include "test_support.h"

namespace aerobat::simulation {
namespace {

namespace fs = std::filesystem;
using testing::source_path;

/// A short four-point hover (3 s, the first hold only): cheap enough for the sanitizer build.
Scenario short_hover(const std::string& extra_controller = "") {
  const std::string text = "scenario: short_hover\nplanform: " + source_path("planforms/nexus.yaml") +
                           "\nlookup: beta_coordinated\n"
                           "trajectory: {type: four_point_hover, first_m: [0, 0, -5], side_m: 4.0}\n" +
                           (extra_controller.empty() ? "" : "controller: {" + extra_controller + "}\n") +
                           "simulation: {dt_s: 0.002, duration_s: 3, initial_offset_m: [0.2, 0.1, -0.1], "
                           "transient_s: 1}\n";
  return parse_scenario(text, "short_hover.yaml");
}

using io::split_csv_line;

class CampaignFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = aerobat::testing::unique_temp_dir(std::string("aerobat_campaign_test_") +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST(Compare, ASmallComparisonFillsEveryColumnOfEveryRow) {
  CompareSettings settings;
  settings.max_moment_B_Nm = Eigen::Vector3d::Constant(1e-4);  // tight enough to bind in the first hold
  const auto cases = expand_comparison({short_hover()}, {"beta_coordinated"},
                                       {PlantKind::kSimple, PlantKind::kFiniteSection}, {},
                                       {CompareOption::kNominal, CompareOption::kSaturation, CompareOption::kNoise},
                                       settings);
  ASSERT_EQ(cases.size(), 6u);
  const auto rows = run_comparison(cases, 2);
  const std::string csv = comparison_csv(rows);
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line);
  for (const char* column : {"rms_position_error_m", "max_position_error_m", "max_attitude_error_deg",
                             "peak_angular_rate_radps", "peak_angular_acceleration_radps2", "peak_moment_Nm",
                             "peak_thrust_N", "thrust_saturated_s", "moment_saturated_s", "infeasible_lookup_s",
                             "rms_moment_Nm", "rms_thrust_ddot_Nps2", "controller", "moment", "outcome",
                             "stopped_at_s", "stop_reason"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  }
  int data_rows = 0;
  while (std::getline(in, line)) {
    ++data_rows;
    EXPECT_EQ(split_csv_line(line).size(), header.size()) << line;
  }
  EXPECT_EQ(data_rows, 6);
  EXPECT_TRUE(rows[0].summary.result.completed()) << "the simple plant, nominal, must be flown";
  EXPECT_GT(rows[0].summary.peak_thrust_N, 1.0);
  EXPECT_GT(rows[1].summary.moment_saturated_s, 0.0) << "a 1e-4 N m limit must bind";
  EXPECT_EQ(rows[0].summary.moment_saturated_s, 0.0) << "no limit, no saturation time";
  EXPECT_NE(rows[2].summary.rms_position_error_m, rows[0].summary.rms_position_error_m) << "noise must change the run";
  const std::string md = comparison_markdown(rows);
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 2 + 6);
}

TEST_F(CampaignFiles, MetricsReadBackWriteTheSameTable) {
  const auto cases = expand_comparison({short_hover(), short_hover("k_psi: 0.001"), short_hover("law: lqr")}, {},
                                       {PlantKind::kSimple}, {}, {CompareOption::kNominal, CompareOption::kSaturation}, {});
  const std::string csv = comparison_csv(run_comparison(cases, 2));
  io::write_file_atomically(path("metrics.csv"), csv);
  const std::vector<CompareRow> back = read_comparison_csv(path("metrics.csv"));
  ASSERT_EQ(back.size(), 6u);
  EXPECT_FALSE(back[2].summary.result.completed()) << "the unstable gain set's row";
  EXPECT_EQ(back[0].controller, "backstepping");
  EXPECT_EQ(back[4].controller, "lqr");
  EXPECT_TRUE(back[4].summary.result.completed()) << back[4].summary.result.reason;
  EXPECT_GT(back[4].summary.rms_moment_Nm, 0.0);
  EXPECT_EQ(comparison_csv(back), csv);
}

TEST(Compare, AGainScanOfTheBacksteppingControllerRefusesAnLqrScenarioNamingTheList) {
  const auto cases = expand_comparison({short_hover("law: lqr")}, {}, {PlantKind::kSimple}, {}, {CompareOption::kNominal}, {});
  VariantGrid grid;
  grid.k_psi_scale = {0.5, 2.0};
  try {
    expand_variants(cases, grid);
    FAIL() << "scanned k_psi of an LQR";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("k_psi_scale"), std::string::npos) << what;
    EXPECT_NE(what.find("lqr"), std::string::npos) << what;
  }
  VariantGrid inertia;
  inertia.inertia_scale = {1.0, 2.0};
  EXPECT_EQ(expand_variants(cases, inertia).size(), 2u) << "the aircraft's variants apply to either law";
}

TEST(Compare, ResultsDoNotDependOnTheThreadCount) {
  const auto cases = expand_comparison({short_hover()}, {}, {PlantKind::kSimple, PlantKind::kFiniteSection},
                                       {dynamics::MomentPremise::kNet, dynamics::MomentPremise::kAirframeUnmodelled},
                                       {CompareOption::kNominal, CompareOption::kNoise}, {});
  EXPECT_EQ(comparison_csv(run_comparison(cases, 1)), comparison_csv(run_comparison(cases, 2)));
}

TEST(Compare, DivergenceOnADeliberatelyUnstableGainSetIsReportedNotThrown) {
  // k_psi 1e-3: the attitude loop's share of V is negligible and the sampled loop blows up at once.
  const auto cases = expand_comparison({short_hover("k_psi: 0.001")}, {}, {PlantKind::kSimple}, {},
                                       {CompareOption::kNominal}, {});
  const auto rows = run_comparison(cases, 1);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_FALSE(rows[0].summary.result.completed());
  EXPECT_TRUE(rows[0].summary.outcome == Outcome::kLost || rows[0].summary.outcome == Outcome::kDiverged);
  EXPECT_GE(rows[0].summary.result.stopped_at_s, 0.0);
  EXPECT_LT(rows[0].summary.result.stopped_at_s, 1.0);
  EXPECT_NE(outcome_text(rows[0].summary).find(" at "), std::string::npos);
  const std::string csv = comparison_csv(rows);
  EXPECT_TRUE(csv.find(",lost,") != std::string::npos || csv.find(",diverged,") != std::string::npos) << csv;
}

TEST(Compare, UnknownOptionAndPlantNamesAreRejectedByName) {
  EXPECT_THROW(parse_compare_option("turbulence", "--option"), InputError);
  try {
    parse_plant("vortex_lattice", "--plant");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vortex_lattice"), std::string::npos);
  }
}

/// The first data row of a run's log: the state at t = 0.
std::vector<double> first_logged_state(const Scenario& sc) {
  std::ostringstream log;
  Scenario one_step = sc;
  one_step.options.duration_s = sc.options.dt_s;
  run_scenario(one_step, &log);
  std::istringstream in(log.str());
  std::string line;
  std::getline(in, line);  // provenance
  std::getline(in, line);  // header
  std::getline(in, line);
  std::vector<double> v;
  for (const std::string& cell : split_csv_line(line)) v.push_back(std::stod(cell));
  return v;
}

TEST(ClosedLoop, InitialVelocityAndAttitudeErrorsAreAppliedAtTheFirstStep) {
  constexpr double kTolerance = 1e-9;
  const std::string base = "scenario: offsets\nplanform: " + source_path("planforms/nexus.yaml") +
                           "\ntrajectory: {type: four_point_hover, first_m: [0, 0, -5], side_m: 4.0}\n";
  const Scenario nominal = parse_scenario(base, "a.yaml");
  const Scenario offset = parse_scenario(
      base + "simulation: {initial_velocity_mps: [0.3, -0.2, 0.1], initial_attitude_deg: [0, 10, 0]}\n", "b.yaml");
  const std::vector<double> a = first_logged_state(nominal), b = first_logged_state(offset);
  const Eigen::Quaterniond qa(a[4], a[5], a[6], a[7]), qb(b[4], b[5], b[6], b[7]);
  EXPECT_NEAR(qa.angularDistance(qb), testing::deg(10.0), kTolerance);
  const Eigen::Vector3d va_I = qa * Eigen::Vector3d(a[8], a[9], a[10]), vb_I = qb * Eigen::Vector3d(b[8], b[9], b[10]);
  EXPECT_NEAR((vb_I - va_I - Eigen::Vector3d(0.3, -0.2, 0.1)).norm(), 0.0, kTolerance);
}

TEST(ClosedLoop, ARateBeyondTheLossBoundStopsTheRunAsLost) {
  Scenario sc = short_hover();
  sc.outcome.lost_rate_radps = 1e-6;  // the hover's own rates exceed this at once
  const RunSummary s = run_scenario(sc, nullptr);
  ASSERT_TRUE(s.result.lost());
  EXPECT_EQ(s.outcome, Outcome::kLost);
  EXPECT_NE(s.result.reason.find("body rate"), std::string::npos) << s.result.reason;
}

MonteCarloSpec small_spec() {
  MonteCarloSpec spec;
  spec.runs = 7;
  spec.seed = 42;
  return spec;
}

TEST(MonteCarlo, ARunsDrawsArePureFunctionsOfSeedAndIndexWithinTheStatedBounds) {
  const MonteCarloSpec spec = small_spec();
  for (std::size_t i = 0; i < 50; ++i) {
    const MonteCarloRun a = draw_run(spec, i), b = draw_run(spec, i);
    EXPECT_EQ(a.position_error_m, b.position_error_m);
    EXPECT_EQ(a.noise_seed, b.noise_seed);
    EXPECT_LE(a.position_error_m.norm(), spec.max_position_error_m);
    EXPECT_LE(a.velocity_error_mps.norm(), spec.max_velocity_error_mps);
    EXPECT_LE(a.attitude_error_rad.norm(), spec.max_attitude_error_rad);
    EXPECT_LE(std::abs(a.plant.mass_scale - 1.0), spec.mass_fraction);
    EXPECT_LE(std::abs(a.plant.k_hp_scale - 1.0), spec.k_fraction);
  }
  EXPECT_NE(draw_run(spec, 0).position_error_m, draw_run(spec, 1).position_error_m);
  MonteCarloSpec other = spec;
  other.seed = 43;
  EXPECT_NE(draw_run(spec, 0).position_error_m, draw_run(other, 0).position_error_m);
}

TEST(MonteCarlo, OutputIsIdenticalForAFixedSeedWhateverTheThreadCount) {
  const Scenario sc = short_hover();
  const MonteCarloSpec spec = small_spec();
  const std::string one = runs_csv(sc, spec, {}, run_monte_carlo(sc, spec, {}, 1));
  EXPECT_EQ(one, runs_csv(sc, spec, {}, run_monte_carlo(sc, spec, {}, 2)));
  EXPECT_EQ(one, runs_csv(sc, spec, {}, run_monte_carlo(sc, spec, {}, 3)));
}

TEST_F(CampaignFiles, ShardsMergedEqualTheUnshardedRunByteForByte) {
  const Scenario sc = short_hover();
  const MonteCarloSpec spec = small_spec();
  const std::string whole = runs_csv(sc, spec, {}, run_monte_carlo(sc, spec, {}, 2));
  std::vector<RunsFile> shards;
  for (std::size_t i = 1; i <= 3; ++i) {  // 7 runs over 3 shards: 2, 2 and 3 runs
    const Shard shard{i, 3};
    const std::string file = path("shard" + std::to_string(i) + ".csv");
    io::write_file_atomically(file, runs_csv(sc, spec, shard, run_monte_carlo(sc, spec, shard, 1)));
    shards.push_back(read_runs_file(file));
  }
  EXPECT_EQ(shards[0].runs.size() + shards[1].runs.size() + shards[2].runs.size(), 7u);
  std::swap(shards[0], shards[2]);  // the order the files are given in does not matter
  EXPECT_EQ(merge_runs_files(shards), whole);

  // A missing shard, a shard given twice and another campaign's shard are refused.
  EXPECT_THROW(merge_runs_files({shards[0], shards[1]}), InputError);
  EXPECT_THROW(merge_runs_files({shards[0], shards[1], shards[2], shards[2]}), InputError);
  MonteCarloSpec other = spec;
  other.seed = 7;
  io::write_file_atomically(path("other.csv"), runs_csv(sc, other, {1, 3}, run_monte_carlo(sc, other, {1, 3}, 1)));
  try {
    merge_runs_files({read_runs_file(path("other.csv")), shards[0], shards[1]});
    ADD_FAILURE() << "mixed campaigns accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another campaign"), std::string::npos) << e.what();
  }
}

TEST_F(CampaignFiles, AMalformedRunsFileIsRejectedWithLineAndColumn) {
  const Scenario sc = short_hover();
  MonteCarloSpec spec = small_spec();
  spec.runs = 2;
  std::string text = runs_csv(sc, spec, {}, run_monte_carlo(sc, spec, {}, 1));
  const std::size_t row2 = text.rfind("\n1,");
  text.replace(text.find(',', row2 + 3), 1, ",nan");  // position_error_y_m of run 1 becomes "nan..."
  io::write_file_atomically(path("bad.csv"), text);
  try {
    read_runs_file(path("bad.csv"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.field(), "position_error_y_m");
  }
}

TEST(MonteCarlo, ShardSpecificationsOutsideOneToNAreRejected) {
  EXPECT_EQ(parse_shard("2/8", "--shard").index, 2u);
  for (const char* bad : {"0/2", "3/2", "1/0", "a/b", "1/2x", "-1/2", "2"}) {
    EXPECT_THROW(parse_shard(bad, "--shard"), InputError) << bad;
  }
}

TEST(MonteCarlo, WilsonIntervalMatchesTheTextbookValue) {
  constexpr double kTolerance = 1e-4;
  double lower = 0, upper = 0;
  wilson_interval(5, 10, lower, upper);  // Wilson (1927): 5 of 10 at 95 %: 0.2366-0.7634
  EXPECT_NEAR(lower, 0.2366, kTolerance);
  EXPECT_NEAR(upper, 0.7634, kTolerance);
  wilson_interval(0, 20, lower, upper);
  EXPECT_EQ(lower, 0.0);
  EXPECT_NEAR(upper, 0.1611, kTolerance);
}

TEST(MonteCarlo, SummaryBinsEveryRunOnceAndSpecRoundTripsThroughTheCampaignLine) {
  const Scenario sc = short_hover();
  const MonteCarloSpec spec = small_spec();
  const auto runs = run_monte_carlo(sc, spec, {}, 2);
  const MonteCarloSummary s = summarise(runs, spec);
  std::size_t binned = 0;
  for (const SuccessBin& b : s.by_position) binned += b.runs;
  EXPECT_EQ(binned, runs.size());
  EXPECT_EQ(s.runs, runs.size());
  const std::string text = runs_csv(sc, spec, {}, runs);
  const MonteCarloSpec back = spec_from_campaign_line(text.substr(0, text.find('\n')), "runs.csv");
  EXPECT_EQ(back.seed, spec.seed);
  EXPECT_EQ(back.max_attitude_error_rad, spec.max_attitude_error_rad);
  EXPECT_EQ(back.success_position_error_m, spec.success_position_error_m);
}

TEST(Progress, DrawsABarInPlaceOnATerminalAndPlainLinesEveryTenPercentOtherwise) {
  std::ostringstream bar, lines;
  cli::Progress interactive(bar, "montecarlo", true), plain(lines, "montecarlo", false);
  for (std::size_t done = 1; done <= 40; ++done) {
    interactive.update(done, 40);
    plain.update(done, 40);
  }
  interactive.finish();
  plain.finish();
  const std::string drawn = bar.str(), logged = lines.str();
  EXPECT_EQ(drawn.front(), '\r');
  EXPECT_NE(drawn.find("[##############################] 40/40 100%"), std::string::npos) << drawn;
  EXPECT_EQ(drawn.back(), '\n');
  EXPECT_EQ(logged.find('\r'), std::string::npos);
  EXPECT_EQ(std::count(logged.begin(), logged.end(), '\n'), 11) << logged;  // the first run, then 10 %, ... 100 %
  EXPECT_NE(logged.find("montecarlo: 40/40 runs (100%)"), std::string::npos);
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

TEST_F(CampaignFiles, MonteCarloCommandRejectsNaNNamingTheFlagAndWritesNothing) {
  const CliResult r = run_cli({"montecarlo", source_path("data/scenarios/four_point_hover_beta.yaml"),
                               "--position-error-m", "nan", "-o", path("runs.csv")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--position-error-m"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(path("runs.csv")));
}

TEST_F(CampaignFiles, MonteCarloCommandShardsAndMergeReproduceTheWholeCampaignWithPlainProgressLines) {
  const std::string scenario = source_path("data/scenarios/four_point_hover_beta.yaml");
  const std::vector<std::string> common = {"-n", "4", "--duration-s", "2", "--seed", "3"};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), common.begin(), common.end());
    return run_cli(args);
  };
  // The scenario's transient is 5 s: a 2 s run cannot be judged, and says so.
  const CliResult too_short = with({"montecarlo", scenario, "-o", path("x.csv")});
  EXPECT_EQ(too_short.code, 1);
  EXPECT_NE(too_short.err.find("transient_s"), std::string::npos) << too_short.err;

  const std::string sc = path("short.yaml");
  std::ifstream in(scenario);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("../../planforms/nexus.yaml"), 26, source_path("planforms/nexus.yaml"));
  yaml.replace(yaml.find("transient_s: 5"), 14, "transient_s: 1");
  io::write_file_atomically(sc, yaml);
  const CliResult whole = with({"montecarlo", sc, "-o", path("whole.csv")});
  ASSERT_EQ(whole.code, 0) << whole.err;
  EXPECT_NE(whole.err.find("montecarlo: 4/4 runs (100%)"), std::string::npos) << "plain lines without a terminal";
  EXPECT_EQ(with({"montecarlo", sc, "--shard", "1/2", "-o", path("a.csv")}).code, 0);
  EXPECT_EQ(with({"montecarlo", sc, "--shard", "2/2", "-o", path("b.csv")}).code, 0);
  const CliResult merged = run_cli({"montecarlo-merge", path("b.csv"), path("a.csv"), "-o", path("merged.csv")});
  ASSERT_EQ(merged.code, 0) << merged.err;
  std::ifstream w(path("whole.csv")), m(path("merged.csv"));
  std::stringstream ws, ms;
  ws << w.rdbuf();
  ms << m.rdbuf();
  EXPECT_EQ(ws.str(), ms.str());
  const CliResult incomplete = run_cli({"montecarlo-merge", path("a.csv"), "-o", path("bad.csv")});
  EXPECT_EQ(incomplete.code, 1);
  EXPECT_FALSE(fs::exists(path("bad.csv")));
}

TEST_F(CampaignFiles, CompareCommandWritesMetricsAndOneLogPerRun) {
  const std::string sc = path("short.yaml");
  std::ifstream in(source_path("data/scenarios/hover_to_hover_beta.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("../../planforms/nexus.yaml"), 26, source_path("planforms/nexus.yaml"));
  io::write_file_atomically(sc, yaml);
  const CliResult r = run_cli({"compare", sc, "--plant", "simple,finite_section_no_wake", "--option", "nominal",
                               "--duration-s", "1", "-o", path("cmp")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("cmp/metrics.csv")));
  EXPECT_TRUE(fs::exists(path("cmp/metrics.md")));
  EXPECT_TRUE(fs::exists(path("cmp/logs/hover_to_hover_beta.beta_coordinated.simple.net.nominal.csv")));
  EXPECT_TRUE(fs::exists(path("cmp/logs/hover_to_hover_beta.beta_coordinated.finite_section_no_wake.net.nominal.csv")));
  const CliResult bad = run_cli({"compare", sc, "--max-moment-Nm", "-1", "-o", path("cmp2")});
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("--max-moment-Nm"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("cmp2")));
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A campaign killed halfway resumes from its shards: the shards that finished are kept, the missing one is
// run again, and the merge gives the unsharded run's bytes; a missing, repeated or foreign shard is refused.
TEST_F(CampaignFiles, CompareAndCriticalRateShardsMergeToTheUnshardedBytes) {
  const std::string sc = path("short.yaml");
  std::string yaml = read_file(source_path("data/scenarios/four_point_hover_beta.yaml"));
  yaml.replace(yaml.find("../../planforms/nexus.yaml"), 26, source_path("planforms/nexus_thesis_mass.yaml"));
  io::write_file_atomically(sc, yaml);
  const std::vector<std::string> compare = {"compare", sc, "--plant", "simple,finite_section", "--moment",
                                            "net,airframe_unmodelled", "--option", "nominal", "--duration-s", "2"};
  auto with = [](std::vector<std::string> v, const std::vector<std::string>& more) {
    v.insert(v.end(), more.begin(), more.end());
    return v;
  };
  ASSERT_EQ(run_cli(with(compare, {"-o", path("whole")})).code, 0);
  for (const char* k : {"1", "2", "3"}) {
    ASSERT_EQ(run_cli(with(compare, {"--shard", std::string(k) + "/3", "-o", path(std::string("s") + k)})).code, 0);
  }
  EXPECT_EQ(run_cli({"campaign-merge", path("s1"), path("s3"), "-o", path("m")}).code, 1) << "shard 2 missing";
  EXPECT_EQ(run_cli({"campaign-merge", path("s1"), path("s1"), path("s3"), "-o", path("m")}).code, 1) << "twice";
  ASSERT_EQ(run_cli({"campaign-merge", path("s1"), path("s2"), path("s3"), "-o", path("m")}).code, 0);
  EXPECT_EQ(read_file(path("m/metrics.csv")), read_file(path("whole/metrics.csv")));
  EXPECT_EQ(read_file(path("m/metrics.md")), read_file(path("whole/metrics.md")));

  const std::vector<std::string> critical = {"critical-rate", sc, "--plant", "finite_section", "--mask", "in_wash,both",
                                             "--grid", "0,1", "--tolerance", "0.25", "--duration-s", "2"};
  ASSERT_EQ(run_cli(with(critical, {"-o", path("cwhole")})).code, 0);
  ASSERT_EQ(run_cli(with(critical, {"--shard", "1/2", "-o", path("c1")})).code, 0);
  ASSERT_EQ(run_cli(with(critical, {"--shard", "2/2", "-o", path("c2")})).code, 0);
  EXPECT_EQ(run_cli({"campaign-merge", path("c1"), path("s2"), "-o", path("cm")}).code, 1) << "another campaign";
  ASSERT_EQ(run_cli({"campaign-merge", path("c2"), path("c1"), "-o", path("cm")}).code, 0);
  for (const char* table : {"critical.csv", "points.csv", "critical.md"}) {
    EXPECT_EQ(read_file(path(std::string("cm/") + table)), read_file(path(std::string("cwhole/") + table))) << table;
  }
}

}  // namespace
}  // namespace aerobat::simulation
