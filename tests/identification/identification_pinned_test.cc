// The output error's estimates and standard errors, pinned to the values today's code gave before the
// identification was made faster (issue 19, item 4): a faster Jacobian or solver set-up must not move
// them by more than kPinnedRelative. Recorded on commit 628216a (main before the speed-up), Release
// build, with
//   build/tests/aerobat_tests --gtest_filter='IdentificationPinned.*' 2>&1 | grep recorded
// which prints each case's values at 17 digits (every test prints them, pass or fail).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "aerobat/identification/identify.h"
#include "aerobat/simulation/scenario.h"
#include "identification_support.h"
#include "test_support.h"

namespace aerobat::identification {
namespace {

/// Relative agreement of every value and standard error with the recorded one: issue 19's bound.
/// The faster code gives the same residuals and Jacobians bit for bit, so the solver takes the same
/// steps and the values are equal; the standard errors come from another QR of the same Jacobian and
/// agree to about 1e-13.
constexpr double kPinnedRelative = 1e-9;
/// On the noise-free logs (clean, bench 60 s) the residuals at the optimum are rounding, and so are the
/// standard errors (1e-12 to 3e-10 of the values): a change of rounding anywhere moves them by several
/// per cent while the values stay within 1e-10 (measured twice: Eigen's sparse Cholesky in place of
/// SuiteSparse's; the one rigid-body source of issue 15, whose inertia products Eigen sums in another
/// order for Jets). There they are held below this fraction of the value, not pinned.
constexpr double kRoundingStandardErrorRelative = 1e-8;

const geometry::Planform& nexus() {
  static const geometry::Planform planform = testing::shipped_planform("nexus");
  return planform;
}

/// The closed-loop helix of tests/identification/identification_test.cc (3 s at 5 ms, offset (0.3, -0.4, 0.2)) or of
/// bench/identification_bench.cc (100 Hz, offset (0.3, -0.2, 0.1)).
FlightLog helix_log(double duration_s, double dt_s, const std::string& offset) {
  std::ostringstream scenario;
  scenario << "scenario: pinned\nplanform: " << testing::source_path("planforms/nexus.yaml")
           << "\nplant: simple\nlookup: coordinated\ntrajectory: {type: helix, centre_m: [0, 0, -10], radius_m: 5.0, "
              "rate_radps: 0.8, climb_mps: 0.3, duration_s: "
           << duration_s << "}\nsimulation: {dt_s: " << dt_s << ", initial_offset_m: " << offset << "}\n";
  std::ostringstream csv;
  simulation::run_scenario(simulation::parse_scenario(scenario.str(), "pinned.yaml"), &csv);
  return parse_flight_log(csv.str(), "pinned.csv");
}

const FlightLog& clean_log() {
  static const FlightLog log = helix_log(3.0, 0.005, "[0.3, -0.4, 0.2]");
  return log;
}

/// The clean log with the stated measurement noise added (the first trial of the coverage test).
const FlightLog& noisy_log() {
  static const FlightLog log = [] {
    const IdentifyOptions o;
    std::mt19937 rng(2024);
    std::normal_distribution<double> n01(0.0, 1.0);
    FlightLog noisy = clean_log();
    testing::add_logged_noise(noisy, o, rng, n01);
    return noisy;
  }();
  return log;
}

/// Value and standard error of each parameter, in the result's order.
struct Pinned {
  std::vector<double> value, standard_error;
  bool noise_free = false;  ///< the standard errors are rounding: bounded, not pinned
};

void expect_pinned(const std::string& name, const IdentificationResult& r, const Pinned& expected) {
  std::string line = "recorded " + name + ": {{";
  char number[32];
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    std::snprintf(number, sizeof number, "%s%.17g", i ? ", " : "", r.parameters[i].value);
    line += number;
  }
  line += "}, {";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    std::snprintf(number, sizeof number, "%s%.17g", i ? ", " : "", r.parameters[i].standard_error);
    line += number;
  }
  std::printf("%s}}  (%d iterations)\n", line.c_str(), r.iterations);
  ASSERT_TRUE(r.converged) << r.solver_report;
  ASSERT_EQ(r.parameters.size(), expected.value.size());
  for (std::size_t i = 0; i < expected.value.size(); ++i) {
    const Parameter& p = r.parameters[i];
    EXPECT_NEAR(p.value, expected.value[i], kPinnedRelative * std::abs(expected.value[i])) << p.name;
    if (expected.noise_free) {
      EXPECT_LT(p.standard_error, kRoundingStandardErrorRelative * std::abs(expected.value[i])) << p.name;
    } else {
      EXPECT_NEAR(p.standard_error, expected.standard_error[i], kPinnedRelative * std::abs(expected.standard_error[i])) << p.name;
    }
  }
}

TEST(IdentificationPinned, TheCleanLogGivesTheRecordedEstimatesAndStandardErrorsAtRoundingLevel) {
  expect_pinned("clean", identify(clean_log(), nexus(), IdentifyOptions{}),
                {{0.4863210750533305, 0.27791052104447805, 0.036924950177610792, 0.076294322565743949},
                 {1.1196601918273465e-12, 5.9138772655415753e-13, 3.2386179651249012e-12, 1.629692250888392e-12},
                 /*noise_free=*/true});
}

TEST(IdentificationPinned, TheNoisyLogGivesTheRecordedEstimatesAndStandardErrorsUnderEitherLoss) {
  expect_pinned("noisy huber", identify(noisy_log(), nexus(), IdentifyOptions{}),
                {{0.46568726923077775, 0.28894515885988475, 0.22422323132690222, -0.024748665049634272},
                 {0.048165033200895581, 0.025440198907351597, 0.13483680764691391, 0.067673386819392792}});
  IdentifyOptions plain;
  plain.loss = RobustLoss::kNone;
  expect_pinned("noisy none", identify(noisy_log(), nexus(), plain),
                {{0.46435211155031691, 0.28965794946584178, 0.22497100586367352, -0.025183288413191264},
                 {0.048286439043100787, 0.025507832016414624, 0.135050346550355, 0.067805496232897833}});
}

TEST(IdentificationPinned, AllEightParametersOfTheNoisyLogAreTheRecordedOnes) {
  IdentifyOptions o;
  o.thrust_gain = o.linear_damping = true;
  expect_pinned("noisy eight", identify(noisy_log(), nexus(), o),
                {{0.44991633300954664, 0.28292819057575885, 0.49241186536087905, 0.0057199476279812906,
                  1.0052929388309064, 0.0003696327838802926, -1.3487358284798552, 0.11441948742183661},
                 {0.069937929631361737, 0.027369325966406555, 0.46325919910272123, 0.090331896006069654,
                  0.0092610707506791071, 0.00061833833927160968, 2.2715483719092027, 0.27303102404854934}});
}

TEST(IdentificationPinned, TheTranslationalOutputErrorGivesTheRecordedEstimates) {
  IdentifyOptions o;
  o.rotation_from_log = true;
  expect_pinned("noisy translational", identify(noisy_log(), nexus(), o),
                {{0.46150378735127229, 0.29082191241196331, 0.15676436951356323, 0.0075908797280477064},
                 {0.047380589362591492, 0.025024458902694505, 0.10604389806231891, 0.054807412304233367}});
  o.thrust_gain = true;
  expect_pinned("noisy translational five", identify(noisy_log(), nexus(), o),
                {{0.45694509141794049, 0.29307783838269108, 0.12949584710045633, 0.019364294660401314, 1.0006630868878688},
                 {0.047438785941677844, 0.025047051270768436, 0.10509493579482029, 0.054123270783735029, 0.00049393532599099389}});
}

// The case: bench/identification_bench.cc's 60 s log at 100 Hz. 4.4 s in a Release build
// before the speed-up, 1.7 s after; left out under the sanitizers, where the shorter logs above cover
// the same code.
TEST(IdentificationPinned, TheBenchmarksSixtySecondLogGivesTheRecordedEstimates) {
#ifdef AEROBAT_SANITIZE_BUILD
  GTEST_SKIP() << "the 60 s log takes minutes under the sanitizers";
#endif
  expect_pinned("bench 60 s", identify(helix_log(60.0, 0.01, "[0.3, -0.2, 0.1]"), nexus(), IdentifyOptions{}),
                {{0.48632107513151673, 0.27791052100403152, 0.03692495002735191, 0.076294322638849693},
                 {7.5337894302845795e-13, 3.8986038019574396e-13, 8.8831042751778378e-12, 4.4270205588748193e-12},
                 /*noise_free=*/true});
}

}  // namespace
}  // namespace aerobat::identification
