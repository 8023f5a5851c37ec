// The simulation's options and specs validate themselves (docs/conventions.md, "Options"), and the
// library's entry points call it: a library caller gets the InputError, not only the command line.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/backstepping.h"
#include "aerobat/control/lookup.h"
#include "aerobat/control/trajectory.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/compare.h"
#include "aerobat/simulation/log_reader.h"
#include "aerobat/simulation/monte_carlo.h"
#include "closed_loop_support.h"
#include "test_support.h"
#include "validation_support.h"

namespace aerobat::simulation {
namespace {

using testing::accepts;
using testing::nexus;
using testing::nexus_constants;
using testing::rejects;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(LogReadOptions, TheDefaultsValidateAndAGapRatioMustExceedOne) {
  EXPECT_TRUE(accepts(LogReadOptions{}));
  LogReadOptions o;
  o.max_gap_ratio = 1.0;
  EXPECT_TRUE(rejects(o, "max_gap_ratio", "1")) << "every step longer than the median would be a gap";
  o.max_gap_ratio = kNaN;
  EXPECT_TRUE(rejects(o, "max_gap_ratio", "nan"));
  o.max_gap_ratio = kInf;
  EXPECT_TRUE(accepts(o)) << "infinity: no gap check";
}

TEST(LogReadOptions, TheLogReaderRefusesABadGapRatioBeforeItReadsTheText) {
  LogReadOptions o;
  o.max_gap_ratio = 0.5;
  try {
    parse_log("", "empty.csv", o);
    ADD_FAILURE() << "parse_log accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "max_gap_ratio");
    EXPECT_EQ(e.value(), "0.5");
  }
}

TEST(EstimatorNoise, NoNoiseValidatesAndANegativeOrNonFiniteDeviationIsNamed) {
  EXPECT_TRUE(accepts(EstimatorNoise{}));
  EXPECT_TRUE(accepts(EstimatorNoise{0.01, 0.05, 0.01, 0.02, 7}));
  const std::pair<const char*, double EstimatorNoise::*> sigmas[] = {{"position_m", &EstimatorNoise::position_m},
                                                                     {"velocity_mps", &EstimatorNoise::velocity_mps},
                                                                     {"attitude_rad", &EstimatorNoise::attitude_rad},
                                                                     {"rate_radps", &EstimatorNoise::rate_radps}};
  for (const auto& [name, sigma] : sigmas) {
    EstimatorNoise n;
    n.*sigma = -0.01;
    EXPECT_TRUE(rejects(n, name, "-0.01"));
    n.*sigma = kInf;
    EXPECT_TRUE(rejects(n, name, "inf"));
  }
}

TEST(EstimatorNoise, TheEstimatorRefusesANaNDeviation) {
  EstimatorNoise n;
  n.rate_radps = kNaN;
  try {
    Estimator estimator(n);
    ADD_FAILURE() << "the estimator accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "rate_radps");
    EXPECT_EQ(e.value(), "nan");
  }
}

TEST(ClosedLoopOptions, TheDefaultsValidateAndEachRuleNamesItsField) {
  EXPECT_TRUE(accepts(ClosedLoopOptions{}));
  ClosedLoopOptions o;
  o.dt_s = 0.0;
  EXPECT_TRUE(rejects(o, "dt_s", "0"));
  o = {};
  o.duration_s = -1.0;
  EXPECT_TRUE(rejects(o, "duration_s", "-1"));
  o = {};
  o.duration_s = 1e-4;
  EXPECT_TRUE(rejects(o, "duration_s", "duration_s 0.0001 / dt_s 0.001 = 0.1")) << "no step";
  o = {};
  o.dt_s = 0.5;
  o.duration_s = 1e9;
  EXPECT_TRUE(rejects(o, "duration_s", "duration_s 1e+09 / dt_s 0.5 = 2e+09")) << "more than kMaxSteps";
  o.duration_s = 0.5 * kMaxSteps;
  EXPECT_TRUE(accepts(o)) << "kMaxSteps itself";
  o = {};
  o.lost_position_m = 0.0;
  EXPECT_TRUE(rejects(o, "lost_position_m", "0"));
  o = {};
  o.lost_rate_radps = kNaN;
  EXPECT_TRUE(rejects(o, "lost_rate_radps", "nan"));
  o = {};
  o.lost_attitude_s = -1.0;
  EXPECT_TRUE(rejects(o, "lost_attitude_s", "-1"));
  o = {};
  o.lost_limit_s = 0.0;
  EXPECT_TRUE(rejects(o, "lost_limit_s", "0"));
  o = {};
  o.lost_thrust_N = -kInf;
  EXPECT_TRUE(rejects(o, "lost_thrust_N", "-inf"));
  o = {};
  o.lost_moment_Nm = 0.0;
  EXPECT_TRUE(rejects(o, "lost_moment_Nm", "0"));
  o = {};
  o.initial_position_offset_m.y() = kNaN;
  EXPECT_TRUE(rejects(o, "initial_position_offset_m", "nan"));
  o = {};
  o.initial_velocity_offset_I_mps.z() = kInf;
  EXPECT_TRUE(rejects(o, "initial_velocity_offset_I_mps", "inf"));
  o = {};
  o.initial_attitude_offset_B_rad.x() = -kInf;
  EXPECT_TRUE(rejects(o, "initial_attitude_offset_B_rad", "-inf"));
}

TEST(ClosedLoopOptions, TheClosedLoopRefusesARunWithoutASingleStepNamingTheDuration) {
  const dynamics::Vehicle plant(nexus(), std::make_shared<dynamics::SimpleModel>(nexus_constants().simple));
  control::BacksteppingController controller = testing::nexus_controller(plant);
  const auto trajectory = control::four_point_hover_trajectory(Eigen::Vector3d(0, 0, -5), 4.0, 5.0);
  Estimator estimator(EstimatorNoise{});
  ClosedLoopOptions o;
  o.duration_s = 1e-12;
  try {
    run_closed_loop(plant, controller, *trajectory, estimator, o, {});
    ADD_FAILURE() << "run_closed_loop accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "duration_s");
    EXPECT_NE(e.value().find("duration_s 1e-12"), std::string::npos) << e.value();
  }
}

TEST(CompareSettings, TheDefaultsValidateAndTheNoiseIsNamedUnderNoise) {
  EXPECT_TRUE(accepts(CompareSettings{}));
  CompareSettings s;
  s.max_moment_B_Nm.y() = 0.0;
  EXPECT_TRUE(rejects(s, "max_moment_B_Nm", "0"));
  s = {};
  s.noise.velocity_mps = -0.05;
  EXPECT_TRUE(rejects(s, "noise.velocity_mps", "-0.05"));
}

TEST(CompareSettings, TheComparisonRefusesBadSettingsBeforeItExpandsAnyCase) {
  CompareSettings s;
  s.noise.attitude_rad = kNaN;
  try {
    expand_comparison({}, {}, {}, {}, {CompareOption::kNoise}, s);
    ADD_FAILURE() << "expand_comparison accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "noise.attitude_rad");
    EXPECT_EQ(e.value(), "nan");
  }
}

TEST(MonteCarloSpec, TheDefaultsValidateAndEachRuleNamesItsField) {
  EXPECT_TRUE(accepts(MonteCarloSpec{}));
  MonteCarloSpec s;
  s.runs = 0;
  EXPECT_TRUE(rejects(s, "runs", "0"));
  s.runs = kMaxMonteCarloRuns + 1;
  EXPECT_TRUE(rejects(s, "runs", "10000001"));
  const std::pair<const char*, double MonteCarloSpec::*> errors[] = {
      {"max_position_error_m", &MonteCarloSpec::max_position_error_m},
      {"max_velocity_error_mps", &MonteCarloSpec::max_velocity_error_mps},
      {"max_attitude_error_rad", &MonteCarloSpec::max_attitude_error_rad}};
  for (const auto& [name, error] : errors) {
    s = {};
    s.*error = -0.5;
    EXPECT_TRUE(rejects(s, name, "-0.5"));
    s.*error = 0.0;
    EXPECT_TRUE(accepts(s)) << name << " = 0: no initial error of that kind";
  }
  const std::pair<const char*, double MonteCarloSpec::*> fractions[] = {
      {"k_fraction", &MonteCarloSpec::k_fraction},
      {"mass_fraction", &MonteCarloSpec::mass_fraction},
      {"inertia_fraction", &MonteCarloSpec::inertia_fraction}};
  for (const auto& [name, fraction] : fractions) {
    s = {};
    s.*fraction = 1.0;
    EXPECT_TRUE(rejects(s, name, "1")) << "a scale 1 - p of zero";
    s.*fraction = -0.1;
    EXPECT_TRUE(rejects(s, name, "-0.1"));
  }
  s = {};
  s.noise.position_m = -1.0;
  EXPECT_TRUE(rejects(s, "noise.position_m", "-1"));
  s = {};
  s.success_position_error_m = 0.0;
  EXPECT_TRUE(rejects(s, "success_position_error_m", "0"));
}

TEST(MonteCarloSpec, TheCampaignRefusesAnEmptySpecBeforeItLoadsTheScenario) {
  MonteCarloSpec s;
  s.runs = 0;
  try {
    run_monte_carlo(Scenario{}, s, {}, 1);
    ADD_FAILURE() << "run_monte_carlo accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "runs");
    EXPECT_EQ(e.value(), "0");
  }
}

}  // namespace
}  // namespace aerobat::simulation
