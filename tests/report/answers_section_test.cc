// The report's answers to the thesis's open questions (report/answers_section.h): what it reads, what it
// refuses, and that its sentences count what its tables hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "aerobat/error.h"
#include "aerobat/io/files.h"
#include "aerobat/report/answers_section.h"
#include "test_support.h"

namespace aerobat::report {
namespace {

namespace fs = std::filesystem;
using aerobat::testing::read_text;

class AnswersSectionTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = aerobat::testing::unique_temp_dir("aerobat_answers_section_test"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

/// A run of `scenario` on the simple plant by `controller` with `lookup`: tracked with these figures, or lost.
simulation::CompareRow run(const std::string& scenario, const std::string& controller, const std::string& lookup,
                           double rms_m, double peak_moment_Nm, double hover_radps2, bool lost = false) {
  simulation::CompareRow r;
  r.scenario = scenario;
  r.trajectory = "four_point_hover";
  r.planform = "planforms/nexus.yaml";
  r.controller = controller;
  r.lookup = lookup;
  r.plant = "simple";
  r.moment = "net";
  r.option = "nominal";
  r.lifting_line = "merged";
  r.slipstream = "thesis_cylinder";
  r.duration_s = 20.0;
  r.dt_s = 1e-3;
  r.summary.rms_position_error_m = rms_m;
  r.summary.peak_moment_Nm = peak_moment_Nm;
  r.summary.rms_moment_Nm = 0.5 * peak_moment_Nm;
  r.summary.peak_angular_acceleration_in_hover_radps2 = hover_radps2;
  if (lost) {
    r.summary.outcome = simulation::Outcome::kLost;
    r.summary.result.termination = simulation::Termination::kLost;
    r.summary.result.stopped_at_s = 3.5;
    r.summary.result.reason = "body rate 201 rad/s > 200 rad/s";
  }
  return r;
}

void write_metrics(const fs::path& dir, const std::vector<simulation::CompareRow>& rows) {
  fs::create_directories(dir);
  io::write_file_atomically((dir / "metrics.csv").string(), simulation::comparison_csv(rows));
}

TEST_F(AnswersSectionTest, ItsSentencesCountTheBestRuleAndControllerOfEachGroupWithTiesAndSkipLostRuns) {
  AEROBAT_SKIP_WITHOUT(testing::missing_gnuplot(), "Prerequisites.GnuplotIsInstalled");
  const fs::path answers = dir_ / "answers";
  // Look-up rules: in "a" closest has the least hover acceleration and beta_coordinated the least moment
  // and error; in "b" beta_coordinated has the least of all three; in "c" closest was lost, so the group
  // does not count and the run is counted; "d" ties (a part in 1e9) in every figure; "e" does not hover
  // (no hover acceleration: the group does not count for that figure) and closest has the least of the others.
  write_metrics(answers / "lookups", {run("a", "backstepping", "beta_coordinated", 0.01, 0.02, 30.0),
                                      run("a", "backstepping", "closest", 0.02, 0.03, 10.0),
                                      run("b", "backstepping", "beta_coordinated", 0.01, 0.02, 5.0),
                                      run("b", "backstepping", "closest", 0.02, 0.03, 10.0),
                                      run("c", "backstepping", "beta_coordinated", 0.01, 0.02, 5.0),
                                      run("c", "backstepping", "closest", 0, 0, 0, true),
                                      run("d", "backstepping", "beta_coordinated", 0.01, 0.02, 7.0),
                                      run("d", "backstepping", "closest", 0.01, 0.02, 7.0 * (1 + 1e-9)),
                                      run("e", "backstepping", "beta_coordinated", 0.03, 0.02, 0.0),
                                      run("e", "backstepping", "closest", 0.02, 0.01, 0.0)});
  // Controllers: the LQR has the lower error in "a", the back-stepping controller in "b".
  write_metrics(answers / "controllers" / "backstepping", {run("a", "backstepping", "beta_coordinated", 0.02, 0.02, 1.0),
                                                           run("b", "backstepping", "beta_coordinated", 0.01, 0.02, 1.0)});
  write_metrics(answers / "controllers" / "lqr", {run("a", "lqr", "beta_coordinated", 0.01, 0.03, 1.0),
                                                  run("b", "lqr", "beta_coordinated", 0.03, 0.03, 1.0)});
  const AnswersResults results = read_answers(answers.string());
  ASSERT_EQ(results.lookups.size(), 10u);
  ASSERT_EQ(results.controllers.size(), 4u);
  EXPECT_TRUE(results.campaigns.empty());
  const fs::path out = dir_ / "report";
  {
    ReportWriter writer(out.string(), find_gnuplot());
    add_answers_section(results, writer);
    writer.commit();
  }
  const std::string index = read_text(out / "index.md");
  EXPECT_NE(index.find("peak angular acceleration in hover (groups whose trajectory hovers), of 3 groups: "
                       "beta_coordinated 1, closest 1, tied 1"),
            std::string::npos)
      << index;
  EXPECT_NE(index.find("peak moment, of 4 groups: beta_coordinated 2, closest 1, tied 1"), std::string::npos) << index;
  EXPECT_NE(index.find("RMS position error, of 4 groups: beta_coordinated 2, closest 1, tied 1"), std::string::npos)
      << index;
  EXPECT_NE(index.find("Runs not tracked: beta_coordinated 0 of 5, closest 1 of 5 (1 lost)"), std::string::npos) << index;
  EXPECT_NE(index.find("Tracked: backstepping 2 of 2, lqr 2 of 2"), std::string::npos) << index;
  EXPECT_NE(index.find("RMS position error, of 2 groups: backstepping 1, lqr 1, tied 0"), std::string::npos) << index;
  EXPECT_NE(index.find("peak moment, of 2 groups: backstepping 2, lqr 0, tied 0"), std::string::npos) << index;
  // The lost run's measured cells are '-', never its numbers.
  const std::string table = read_text(out / "answers_lookups.csv");
  EXPECT_NE(table.find("c,simple,net,nominal,closest,lost,-,-,-,-"), std::string::npos) << table;
}

TEST_F(AnswersSectionTest, RefusesAFolderWhoseRowsAnotherLawFlewAndADirectoryWithNothingToAnswer) {
  EXPECT_TRUE(read_answers("").empty()) << "not given: no section";
  fs::create_directories(dir_ / "empty");
  EXPECT_THROW(read_answers((dir_ / "empty").string()), InputError);
  EXPECT_THROW(read_answers((dir_ / "missing").string()), InputError);
  write_metrics(dir_ / "mixed" / "controllers" / "lqr", {run("a", "backstepping", "beta_coordinated", 0.01, 0.02, 1.0)});
  try {
    read_answers((dir_ / "mixed").string());
    FAIL() << "accepted a backstepping row in controllers/lqr";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("controllers/lqr/metrics.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("backstepping"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace aerobat::report
