// The controller chosen by name in a scenario (`controller.law`, docs/scenario-format.md): the file's
// keys, what each law refuses, and both laws flying the same closed loop, logs and summaries.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>

#include "aerobat/control/controller.h"
#include "aerobat/control/lqr.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/error.h"
#include "aerobat/math/scalar.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/scenario.h"
#include "closed_loop_support.h"
#include "level_flight.h"
#include "test_support.h"

namespace aerobat::simulation {
namespace {

using testing::nexus;
using testing::nexus_constants;
using testing::source_path;

/// The first 14 s of a four-point hover of the Nexus on the simple plant (the first corner's 10 s hold with
/// its 90 deg turn of beta, then a 2 m move in 4 s), with `controller` as its controller section.
std::string four_point_text(const std::string& controller) {
  return "scenario: law_test\nplanform: " + source_path("planforms/nexus.yaml") +
         "\nplant: simple\nlookup: beta_coordinated\n"
         "trajectory: {type: four_point_hover, first_m: [0, 0, -5], side_m: 2.0, transition_s: 4.0}\n" +
         controller + "simulation: {dt_s: 0.001, duration_s: 14.0, initial_offset_m: [0.1, 0.05, -0.05]}\n";
}

/// The error message of parsing `text`, or "" if it parsed.
std::string parse_error(const std::string& text) {
  try {
    parse_scenario(text, "law.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(ControllerLaw, IsBacksteppingByDefaultAndLqrWhenNamedWithItsWeights) {
  EXPECT_EQ(parse_scenario(four_point_text(""), "a.yaml").controller_law, control::ControllerLaw::kBackstepping);
  const Scenario lqr =
      parse_scenario(four_point_text("controller: {law: lqr, lqr: {position_m: 0.25, attitude_deg: 10}}\n"), "b.yaml");
  EXPECT_EQ(lqr.controller_law, control::ControllerLaw::kLqr);
  EXPECT_EQ(lqr.lqr_weights.position_m, 0.25);
  EXPECT_DOUBLE_EQ(lqr.lqr_weights.attitude_rad, 10.0 * math::kRadiansPerDegree);
  EXPECT_EQ(lqr.lqr_weights.moment_Nm, control::LqrWeights{}.moment_Nm) << "an unnamed weight keeps its default";
}

TEST(ControllerLaw, EachLawRefusesTheOtherLawsParametersNamingTheField) {
  const std::string gain_under_lqr = parse_error(four_point_text("controller: {law: lqr, k_psi: 3}\n"));
  EXPECT_TRUE(contains(gain_under_lqr, "law.yaml")) << gain_under_lqr;
  EXPECT_TRUE(contains(gain_under_lqr, "controller.k_psi")) << gain_under_lqr;
  EXPECT_TRUE(contains(gain_under_lqr, "backstepping")) << gain_under_lqr;
  const std::string feedforward_under_lqr =
      parse_error(four_point_text("controller: {law: lqr, moment_feedforward: true}\n"));
  EXPECT_TRUE(contains(feedforward_under_lqr, "controller.moment_feedforward")) << feedforward_under_lqr;
  const std::string weights_under_backstepping = parse_error(four_point_text("controller: {lqr: {position_m: 1}}\n"));
  EXPECT_TRUE(contains(weights_under_backstepping, "controller.lqr")) << weights_under_backstepping;
  const std::string unknown_law = parse_error(four_point_text("controller: {law: lqrr}\n"));
  EXPECT_TRUE(contains(unknown_law, "did you mean 'lqr'")) << unknown_law;
  const std::string unknown_weight = parse_error(four_point_text("controller: {law: lqr, lqr: {position: 1}}\n"));
  EXPECT_TRUE(contains(unknown_weight, "controller.lqr.position")) << unknown_weight;
  const std::string bad_weight = parse_error(four_point_text("controller: {law: lqr, lqr: {moment_Nm: -0.1}}\n"));
  EXPECT_TRUE(contains(bad_weight, "controller.lqr.moment_Nm")) << bad_weight;
  EXPECT_TRUE(contains(bad_weight, "-0.1")) << bad_weight;
}

TEST(ControllerLaw, BothLawsFlyTheSameScenarioAndTheLogSaysWhichFlew) {
  // The same hover, turn and move on the simple plant from a 12 cm offset: both laws track it,
  // the log's provenance names the law, the effort summaries are those of the run, and the LQR, which
  // states no Lyapunov function, counts no increase of one.
  constexpr double kTrackedRms_m = 0.1;
  for (const std::string law : {"backstepping", "lqr"}) {
    SCOPED_TRACE(law);
    const Scenario sc = parse_scenario(four_point_text("controller: {law: " + law + "}\n"), "c.yaml");
    std::ostringstream log;
    const RunSummary run = run_scenario(sc, &log);
    const std::string first = log.str().substr(0, log.str().find('\n'));
    EXPECT_TRUE(contains(first, "controller=" + law)) << first;
    EXPECT_TRUE(run.result.completed()) << run.result.reason;
    EXPECT_EQ(run.outcome, Outcome::kTracked);
    EXPECT_LT(run.rms_position_error_m, kTrackedRms_m);
    EXPECT_GT(run.rms_moment_Nm, 0.0);
    EXPECT_LE(run.rms_moment_Nm, run.peak_moment_Nm);
    EXPECT_GT(run.rms_thrust_ddot_Nps2, 0.0);
    if (law == "lqr") {
      EXPECT_EQ(run.lyapunov_increases, 0) << "no Lyapunov function, no increase counted";
    }
    std::cout << "[ " << law << " ] rms " << run.rms_position_error_m << " m, peak moment " << run.peak_moment_Nm
              << " N m, rms moment " << run.rms_moment_Nm << " N m, rms T'' " << run.rms_thrust_ddot_Nps2 << " N/s^2\n";
  }
}

// --- The LQR in the closed loop --------------------------------------------------------------------

using testing::LevelFlight;

TEST(LqrClosedLoop, TracksASteadyLevelFlightOnTheSimplePlantFromAHalfMetreOffset) {
  // 8 m/s north, starting 0.5 m off the path (0.3 m east, 0.4 m low) in the trim's attitude and thrust,
  // in run_closed_loop's sampled mode. Requirements: the error never grows beyond the offset by more
  // than kOvershoot_m, is below kSettled_m after kSettleTime_s, and the thrust stays within the
  // propeller's range throughout.
  constexpr double kSpeed_mps = 8.0, kAltitude_m = 20.0, kOffset_m = 0.5, kOvershoot_m = 0.1;
  constexpr double kSettleTime_s = 10.0, kSettled_m = 0.02;
  const dynamics::Vehicle plant(nexus(), std::make_shared<dynamics::SimpleModel>(nexus_constants().simple));
  const control::LqrPlant design{control::ForceModel{nexus_constants().simple, nexus().air_density_kg_m3,
                                                      plant.propeller().disc_area_m2(), plant.mass_kg()},
                                 plant.inertia_B_kg_m2(), plant.propeller()};
  control::LqrController controller(design, control::LqrScheduleGrid{}, control::LqrWeights{},
                                    control::make_lookup_rule("beta_coordinated"));
  const LevelFlight path(kSpeed_mps, kAltitude_m);
  Estimator estimator(EstimatorNoise{});
  ClosedLoopOptions options;
  options.dt_s = 2e-3;
  options.duration_s = 15.0;
  options.initial_position_offset_m = Eigen::Vector3d(0.0, 0.3, 0.4);
  ASSERT_NEAR(options.initial_position_offset_m.norm(), kOffset_m, 1e-12);
  double peak_m = 0.0, settled_peak_m = 0.0, thrust_min_N = 1e300, thrust_max_N = -1e300;
  const ClosedLoopResult result = run_closed_loop(plant, controller, path, estimator, options, [&](const StepRecord& r) {
    const double error_m = (r.state.p_I_m - r.reference.p_I[0]).norm();
    peak_m = std::max(peak_m, error_m);
    if (r.t_s >= kSettleTime_s) settled_peak_m = std::max(settled_peak_m, error_m);
    thrust_min_N = std::min(thrust_min_N, r.thrust_N);
    thrust_max_N = std::max(thrust_max_N, r.thrust_N);
  });
  ASSERT_TRUE(result.completed()) << result.reason;
  EXPECT_LT(peak_m, kOffset_m + kOvershoot_m);
  EXPECT_LT(settled_peak_m, kSettled_m);
  EXPECT_GT(thrust_min_N, 0.0);
  EXPECT_LT(thrust_max_N, plant.propeller().max_thrust_N());
  std::cout << "[ level flight ] peak " << peak_m << " m, after " << kSettleTime_s << " s " << settled_peak_m
            << " m, thrust " << thrust_min_N << " .. " << thrust_max_N << " N\n";
}

}  // namespace
}  // namespace aerobat::simulation
