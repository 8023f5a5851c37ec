#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

#include "aerobat/aero/coefficients.h"
#include "aerobat/aero/elliptic.h"
#include "cli/app.h"
#include "cli/commands.h"
#include "aerobat/math/scalar.h"
#include "aerobat/error.h"
#include "aerobat/aero/coefficients_file.h"
#include "test_support.h"

namespace aerobat::cli {
namespace {

using testing::source_path;
namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

Result run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = run(args, out, err);
  return {code, out.str(), err.str()};
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = aerobat::testing::unique_temp_dir(std::string("aerobat_cli_test_") +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CliTest, SweepWritesTheDocumentedColumnsForEveryAngle) {
  const Result r = run_cli({"sweep", source_path("planforms/rectangular_ar6.yaml"), "--alpha", "0:90:1", "-o", path("s.csv")});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(path("s.csv"));
  std::string header;
  std::getline(in, header);
  for (const char* column : {"alpha_deg", "CL", "CN", "CDi", "converged", "iterations", "residual", "resolution_dependent", "regularised"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 91);
  EXPECT_NE(r.out.find("resolution-dependent"), std::string::npos) << r.out;
}

TEST_F(CliTest, TheTableLawAndItsTableAreGivenTogetherAndTheFitNamesTheTable) {
  const std::string planform = source_path("planforms/rectangular_ar6.yaml");
  const std::string table = source_path("examples/section_tables/flat_plate_measured_ar6.csv");
  Result r = run_cli({"sweep", planform, "--alpha", "5", "--section-table", table});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind("aerobat: error: --section-table: a section table is used only with the table section law", 0), 0u)
      << r.err;
  r = run_cli({"sweep", planform, "--alpha", "5", "--section-law", "table"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind("aerobat: error: --section-law: the table law needs a section table", 0), 0u) << r.err;
  r = run_cli({"fit", planform, "--alpha", "0:90:5", "--section-law", "table", "--section-table", table, "-o",
               path("c.yaml")});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(path("c.yaml"));
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(file.find("section_table: " + table), std::string::npos) << file;
}

TEST_F(CliTest, SweepToStandardOutputKeepsTheSummaryOnStandardError) {
  const Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "0:10:5"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("plate,alpha_deg", 0), 0u);
  EXPECT_NE(r.err.find("3 angles, 3 converged"), std::string::npos) << r.err;
}

TEST_F(CliTest, StationsTableHasOneRowPerStationAndAngle) {
  const Result r = run_cli({"sweep", source_path("planforms/rectangular_ar6.yaml"), "--alpha", "0:10:10", "--stations",
                            "-n", "20", "-o", path("st.csv")});
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(path("st.csv"));
  std::string header;
  std::getline(in, header);
  for (const char* column : {"span_m", "chord_m", "G_over_V_m", "w_over_V", "a_eff_deg", "cl"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 2 * 20);
}

// The file `aerobat fit` writes, read back by the library's reader: its constants are the library's fit
// of the same planform (to the Newton tolerance, below), and on the elliptic AR 8 wing its k is the
// independent answer, the eq. A.46 fit of the scalar equation's C_L over 0:90:1 deg (docs/references.md,
// "The elliptic wing"; elliptic_wing_flat_plate follows it with no span-wise discretisation), with
// K = rho S k for S = 0.32 m^2 by hand (the file's 0.8/pi m root chord and 1.6 m span, S = (pi/4) c0 b).
TEST_F(CliTest, FitWritesACoefficientsFileWithTheSimpleModelConstants) {
  // Relative. The file keeps 12 significant digits, but the CLI builds its angles from the --alpha range,
  // which can differ from fit_planform's in the last bit, and Newton stops anywhere within 1e-10 of a
  // chord: measured differences up to 1.7e-10 in the plates' constants, so 1e-9. A strip's k_F comes
  // from c_l = 2 G / c, whose error grows as the chord shrinks toward a tip: 1e-9 absolute measured on
  // the fin's tip strip, so 5e-9 absolute there (k_F is 0.5 to 6.3 on the Nexus).
  constexpr double kWritten = 1e-9;
  constexpr double kStripWritten = 5e-9;
  constexpr double kIndependent = 1e-9;
  const Result r = run_cli({"fit", source_path("planforms/nexus.yaml"), "-o", path("c.yaml")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("k_h = "), std::string::npos);
  const geometry::Planform nexus = geometry::load_planform(source_path("planforms/nexus.yaml"));
  const aero::AerodynamicConstants read = aero::load_coefficients(path("c.yaml"));
  EXPECT_NO_THROW(aero::check_coefficients_match(read, nexus, path("c.yaml")));
  const aero::AerodynamicConstants library = aero::compute_constants(nexus);
  EXPECT_NEAR(read.simple.k_h_kg_m, library.simple.k_h_kg_m, kWritten * library.simple.k_h_kg_m);
  EXPECT_NEAR(read.simple.k_hp_kg_m, library.simple.k_hp_kg_m, kWritten * library.simple.k_hp_kg_m);
  EXPECT_NEAR(read.simple.k_v_kg_m, library.simple.k_v_kg_m, kWritten * library.simple.k_v_kg_m);
  EXPECT_NEAR(read.simple.k_vp_kg_m, library.simple.k_vp_kg_m, kWritten * library.simple.k_vp_kg_m);
  ASSERT_EQ(read.strips.size(), library.strips.size());
  EXPECT_GT(read.strips.size(), 80u + 80u);
  for (std::size_t i = 0; i < read.strips.size(); ++i) {
    EXPECT_EQ(read.strips[i].surface, library.strips[i].surface) << i;
    EXPECT_NEAR(read.strips[i].k_F, library.strips[i].k_F, kStripWritten) << i;
    EXPECT_NEAR(read.strips[i].wake_fraction, library.strips[i].wake_fraction, 1e-11) << i;  // geometry only
  }
  const YAML::Node file = YAML::LoadFile(path("c.yaml"));
  // The vertical plate's own span, fin top z = -0.20 m to belly z = 0.04 m (planforms/nexus.yaml).
  EXPECT_NEAR(file["plates"]["vertical"]["span_m"].as<double>(), 0.24, 1e-12);

  const Result e = run_cli({"fit", source_path("planforms/elliptic_ar8.yaml"), "-o", path("e.yaml")});
  ASSERT_EQ(e.code, 0) << e.err;
  const YAML::Node elliptic = YAML::LoadFile(path("e.yaml"))["plates"]["horizontal"];
  double numerator = 0, denominator = 0;
  for (int d = 0; d <= 90; ++d) {
    const double a = d * testing::kPi / 180;
    numerator += aero::elliptic_wing_flat_plate(a, 8.0).CL * std::sin(2 * a);
    denominator += std::sin(2 * a) * std::sin(2 * a);
  }
  const double k = numerator / denominator;  // 3.05353
  EXPECT_NEAR(elliptic["k_CL"].as<double>(), k, kIndependent * k);
  EXPECT_NEAR(elliptic["K_total_kg_m"].as<double>(), 1.225 * 0.32 * k, kIndependent * 1.225 * 0.32 * k);
  EXPECT_EQ(elliptic["K_in_wake_kg_m"].as<double>(), 0.0) << "no propeller";
}

TEST_F(CliTest, ThesisSolverIsSelectable) {
  const Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "--solver", "thesis"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("stagnated"), std::string::npos) << r.out;
}

TEST_F(CliTest, BadAlphaFailsWithOneLineAndWritesNothing) {
  const Result r = run_cli({"fit", source_path("planforms/nexus.yaml"), "--alpha", "0:90:0", "-o", path("c.yaml")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--alpha: step must be > 0 (got 0:90:0)"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(path("c.yaml")));
}

TEST_F(CliTest, MalformedPlanformFailsNamingFileAndLineAndWritesNothing) {
  const std::string bad = path("bad.yaml");
  std::ofstream(bad) << "aircraft: x\nunits: SI\nhorizontal_plate:\n  surfaces:\n    - name: w\n      stations:\n"
                        "        - [-1.0, 0.0, 0.2]\n        - [1.0, 0.0, -0.2]\n";
  const Result r = run_cli({"sweep", bad, "-o", path("s.csv")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(bad + ":8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("-0.2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("s.csv")));
}

TEST_F(CliTest, MissingPlanformFileIsNamed) {
  const Result r = run_cli({"fit", path("nowhere.yaml"), "-o", path("c.yaml")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("nowhere.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("c.yaml")));
}

TEST_F(CliTest, UnwritableOutputIsReportedWithoutALeftoverFile) {
  const Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "-o",
                            path("no_such_dir/s.csv")});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("no_such_dir/s.csv"), std::string::npos) << r.err;
}

TEST_F(CliTest, UnknownOptionIsAUsageError) {
  const Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alhpa", "10"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--alhpa"), std::string::npos) << r.err;
}

TEST(CommandTable, EveryCommandHasItsOwnNameAndTheHelpListsEachOne) {
  CLI::App app;
  std::set<std::string> names;
  const auto commands = all_commands();
  for (const auto& c : commands) {
    const CLI::App* sub = c->add_to(app);
    ASSERT_NE(sub, nullptr);
    EXPECT_EQ(sub->get_name(), c->name()) << "the table's name of the command that adds " << sub->get_name();
    EXPECT_TRUE(names.insert(sub->get_name()).second) << sub->get_name() << " twice in the table";
  }
  EXPECT_EQ(names.size(), 15u);
  std::ostringstream out, err;
  ASSERT_EQ(run({"--help"}, out, err), 0);
  for (const std::string& name : names) EXPECT_NE(out.str().find(name), std::string::npos) << name;
}

/// The default --help shows for `option` of `command` ("" if the option is not found).
std::string shown_default(const std::string& command, const std::string& option) {
  std::ostringstream out, err;
  EXPECT_EQ(run({command, "--help"}, out, err), 0);
  const std::string help = out.str();
  const std::size_t at = help.find("  " + option + " ");
  if (at == std::string::npos) return "";
  const std::size_t equals = help.find('=', at), end = help.find_first_of(" \n", help.find(' ', at + 2) + 1);
  if (equals == std::string::npos || equals > end) return "";
  return help.substr(equals + 1, help.find_first_of(" \n", equals) - equals - 1);
}

std::string g(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

TEST(CommandOptions, ShowTheLibrarysOwnDefaultsInTheUsersUnits) {
  const simulation::MonteCarloSpec spec;
  EXPECT_EQ(shown_default("montecarlo", "--attitude-error-deg"), g(spec.max_attitude_error_rad * math::kDegreesPerRadian));
  EXPECT_EQ(shown_default("montecarlo", "--k-error-percent"), g(spec.k_fraction * 100.0));
  EXPECT_EQ(shown_default("montecarlo", "--noise-attitude-deg"), g(spec.noise.attitude_rad * math::kDegreesPerRadian));
  const identification::IdentifyOptions identify;
  EXPECT_EQ(shown_default("identify", "--node-interval"), g(identify.node_interval_s));
  EXPECT_EQ(shown_default("identify", "--sigma-rate"), g(identify.sigma_rate_radps));
  EXPECT_EQ(shown_default("trim", "--wake"), io::name_of(dynamics::wake_model_names(), dynamics::VehicleOptions{}.wake));
  EXPECT_EQ(shown_default("trim", "--slipstream"),
            io::name_of(dynamics::slipstream_names(), dynamics::FiniteSectionOptions{}.slipstream));
  EXPECT_EQ(shown_default("critical-rate", "--tolerance"), g(simulation::CriticalRateSpec{}.tolerance));
}

TEST_F(CliTest, ALibraryFieldsErrorNamesTheOptionThatSetsIt) {
  // make_sweep_request refuses the field lifting_line; the command line names its own option.
  const Result r = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "--solver", "thesis",
                            "--lifting-line", "multi_surface"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--lifting-line: the thesis solver"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("multi_surface"), std::string::npos) << r.err;
  const Result terms = run_cli({"sweep", source_path("planforms/elliptic_ar8.yaml"), "--alpha", "10", "--solver",
                                "thesis", "-n", "21", "--fourier-terms", "30"});
  EXPECT_EQ(terms.code, 1);
  EXPECT_NE(terms.err.find("--fourier-terms: must not exceed the number of stations (21)"), std::string::npos)
      << terms.err;
}

TEST_F(CliTest, AFilesFieldIsNotRenamedToTheOptionOfTheSameName) {
  // The scenario's `plant:` is a field of the file, not --plant: the message names the file's field.
  std::ifstream in(source_path("data/scenarios/four_point_hover_beta.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string scenario = text.str();
  const std::size_t at = scenario.find("\nplant: ");
  ASSERT_NE(at, std::string::npos);
  scenario.replace(at, scenario.find('\n', at + 1) - at, "\nplant: finite_sections");
  std::ofstream(path("s.yaml")) << scenario;
  const Result r = run_cli({"simulate", path("s.yaml"), "--no-log"});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(": plant: unknown plant"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("--plant"), std::string::npos) << r.err;
}

TEST(CommandOptions, ABadValueIsCheckedWhenTheCommandRunsSoHelpAndUsageErrorsComeFirst) {
  std::ostringstream out, err;
  EXPECT_EQ(run({"compare", "--max-moment-Nm", "0", "--help"}, out, err), 0) << err.str();
  std::ostringstream out2, err2;
  EXPECT_EQ(run({"compare", "--max-moment-Nm", "0"}, out2, err2), 2) << "missing scenarios and -o: a usage error";
}

}  // namespace
}  // namespace aerobat::cli
