#include <gtest/gtest.h>

#include <cmath>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/backstepping.h"
#include "aerobat/control/lookup.h"
#include "aerobat/error.h"
#include "aerobat/simulation/scenario.h"
#include "lookup_requests.h"
#include "test_support.h"

namespace aerobat::control {
namespace {

const ForceModel& model() { return testing::nexus_force_model(); }

/// A smooth path of look-up inputs with analytic derivatives: a climbing turn that slows down.
LookupRequest request_at(double t) {
  const Eigen::Vector3d u(3.0 + 0.5 * std::sin(t), 1.0 + 0.3 * t, -0.2 * std::cos(t));
  const Eigen::Vector3d u1(0.5 * std::cos(t), 0.3, 0.2 * std::sin(t));
  const Eigen::Vector3d u2(-0.5 * std::sin(t), 0.0, 0.2 * std::cos(t));
  return testing::turning_climb_request(t, u, u1, u2);
}

void expect_lookup_derivatives_match_finite_differences(const std::string& rule_name) {
  constexpr double kStep = 1e-4;
  // Central differences: error ~ h^2 |R'''| plus rounding eps / h (the root is solved to 1e-13).
  constexpr double kFirst = 1e-6, kSecond = 1e-4;
  for (double t : {0.0, 0.7, 1.9}) {
    auto rule = make_lookup_rule(rule_name);
    rule->lookup(request_at(t - 2 * kStep), model());  // warm start on the same branch
    const LookupResult minus = rule->lookup(request_at(t - kStep), model());
    const LookupResult at = rule->lookup(request_at(t), model());
    const LookupResult plus = rule->lookup(request_at(t + kStep), model());
    ASSERT_TRUE(at.converged && !at.fallback);
    EXPECT_LT(((plus.R_d - minus.R_d) / (2 * kStep) - at.R_d_dot).norm(), kFirst) << rule_name << " R_d' at " << t;
    EXPECT_LT(((plus.R_d - 2 * at.R_d + minus.R_d) / (kStep * kStep) - at.R_d_ddot).norm(), kSecond) << rule_name << " R_d''";
    EXPECT_NEAR((plus.T_d - minus.T_d) / (2 * kStep), at.T_d_dot, kFirst) << rule_name << " T_d'";
    EXPECT_NEAR((plus.T_d - 2 * at.T_d + minus.T_d) / (kStep * kStep), at.T_d_ddot, kSecond) << rule_name << " T_d''";
    EXPECT_LT(((plus.w_d_B - minus.w_d_B) / (2 * kStep) - at.w_d_dot_B).norm(), kFirst) << rule_name << " w_d'";
    // The force equation itself holds at the root.
    const Eigen::Vector3d F = at.R_d * model().force<double>(Eigen::Vector3d(at.R_d.transpose() * request_at(t).velocity_I_mps.value), at.T_d);
    EXPECT_LT((F - request_at(t).force_I_N.value).norm(), 1e-12);
  }
}

TEST(Lookup, CoordinatedDerivativesMatchFiniteDifferences) { expect_lookup_derivatives_match_finite_differences("coordinated"); }

TEST(Lookup, BetaCoordinatedDerivativesMatchFiniteDifferences) {
  expect_lookup_derivatives_match_finite_differences("beta_coordinated");
}

TEST(Lookup, CoordinatedFlightHasNoSideslipAndNoSideForce) {
  CoordinatedLookup rule;
  const LookupRequest r = request_at(0.4);
  const LookupResult L = rule.lookup(r, model());
  const Eigen::Vector3d w = L.R_d.transpose() * r.velocity_I_mps.value;
  EXPECT_NEAR(w.y(), 0.0, 1e-12);
  EXPECT_NEAR(model().force<double>(w, L.T_d).y(), 0.0, 1e-12);
}

TEST(Lookup, BetaCoordinatedHoldsTheBodyYAxisHeading) {
  BetaCoordinatedLookup rule;
  LookupRequest hover;
  hover.force_I_N.value = Eigen::Vector3d(0, 0, -model().mass_kg * dynamics::kStandardGravity_mps2);
  for (double beta : {0.0, 0.7, -2.0}) {
    hover.beta_rad = {beta, 0.0, 0.0};
    const LookupResult L = rule.lookup(hover, model());
    EXPECT_NEAR(std::atan2(L.R_d(1, 1), L.R_d(0, 1)), beta, 1e-12);
    EXPECT_NEAR(L.R_d(2, 0), -1.0, 1e-12) << "nose up in hover";
    EXPECT_NEAR(L.T_d, model().mass_kg * dynamics::kStandardGravity_mps2, 1e-12);
  }
}

TEST(Lookup, CoordinatedRuleReportsNegativeThrustInsteadOfClippingIt) {
  // Fast flight with a desired force pointing back and down-wind: only negative thrust meets it.
  CoordinatedLookup rule;
  LookupRequest r;
  r.velocity_I_mps.value = Eigen::Vector3d(8.0, 0, 0);
  r.force_I_N.value = Eigen::Vector3d(-2.0, 0.0, -0.05);
  const LookupResult L = rule.lookup(r, model());
  EXPECT_FALSE(L.feasible);
  EXPECT_LT(L.T_d, 0.0);
}

TEST(Lookup, CoordinatedRuleAtRestReturnsAFlaggedFallbackNotNaN) {
  CoordinatedLookup rule;
  LookupRequest r;
  r.force_I_N.value = Eigen::Vector3d(0, 0, -1.3);
  const LookupResult L = rule.lookup(r, model());
  EXPECT_TRUE(L.fallback);
  EXPECT_TRUE(L.R_d.allFinite() && std::isfinite(L.T_d) && L.w_d_B.allFinite());
  EXPECT_NEAR((L.R_d.transpose() * L.R_d - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

// --- Closed loop ----------------------------------------------------------------------------------

simulation::Scenario shipped(const std::string& name) {
  return simulation::load_scenario(testing::source_path("data/scenarios/" + name + ".yaml"));
}

TEST(ClosedLoop, LyapunovFunctionNeverIncreasesOnTheExactModel) {
  // With the controller inside every RK4 stage the loop is the continuous one up to the integrator's
  // O(dt^4) error; V may then rise only by that error, stated here as 1e-9 relative.
  for (const char* name : {"helix_coordinated", "four_point_hover_beta"}) {
    simulation::Scenario s = shipped(name);
    s.options.control_at_stages = true;
    s.options.duration_s = std::min(s.options.duration_s, 20.0);
    const simulation::RunSummary r = simulation::run_scenario(s, nullptr);
    EXPECT_TRUE(r.result.completed()) << name << ": " << r.result.reason;
    EXPECT_EQ(r.lyapunov_increases, 0) << name;
  }
}

TEST(ClosedLoop, HelixIsTrackedToAMillimetreAfterTheTransient) {
  const simulation::RunSummary r = simulation::run_scenario(shipped("helix_coordinated"), nullptr);
  EXPECT_TRUE(r.result.completed());
  EXPECT_LT(r.rms_position_error_after_transient_m, 1e-3);
  EXPECT_EQ(r.infeasible_steps, 0);
}

// Started 5 cm off the reference with the velocity frame down to 1e-6 m/s, the coordinated rule's frame
// follows the tiny error velocity and turns by up to 180 deg at once (docs/control.md, section 10, "The
// hover finding, off the reference"): for the first 9 steps |u| < 1e-6 m/s and the rule returns its
// flagged fallback; at t = 9 ms the velocity frame appears, |psi| jumps to 179 deg, and the commanded
// moment rotates the body so far in one step that a Runge-Kutta stage leaves the valid set at 12 ms.
// The test pins that chain (the outcome class, the reason, the time window, the fallback steps and the
// attitude jump), so that a crash, a loss by another bound or a divergence at another time fails it.
// The beta rule flies the same hover.
TEST(ClosedLoop, TheCoordinatedRuleStartedOffTheReferenceInHoverIsLostAtOnceAndTheBetaRuleIsNot) {
  const simulation::RunSummary coordinated = simulation::run_scenario(shipped("hover_to_hover_coordinated"), nullptr);
  const simulation::RunSummary beta = simulation::run_scenario(shipped("hover_to_hover_beta"), nullptr);
  EXPECT_EQ(beta.outcome, simulation::Outcome::kTracked) << beta.result.reason;
  EXPECT_TRUE(beta.result.completed()) << beta.result.reason;
  EXPECT_EQ(coordinated.result.termination, simulation::Termination::kDiverged) << coordinated.result.reason;
  EXPECT_EQ(coordinated.outcome, simulation::Outcome::kDiverged);
  EXPECT_EQ(coordinated.result.reason.rfind("a Runge-Kutta stage left the valid set", 0), 0u) << coordinated.result.reason;
  // After the 9 fallback steps and within a few steps of the jump (docs: 0.012 s).
  EXPECT_GE(coordinated.result.stopped_at_s, 0.009);
  EXPECT_LE(coordinated.result.stopped_at_s, 0.015);
  EXPECT_EQ(coordinated.fallback_steps, 9);
  EXPECT_GT(coordinated.max_attitude_error_rad, testing::deg(170.0));
}

TEST(ClosedLoop, FourPointHoverFollowsPositionAndBeta) {
  simulation::Scenario s = shipped("four_point_hover_beta");
  double worst_heading_error = 0.0;
  const simulation::RunSummary r = [&] {
    std::ostringstream log;
    const simulation::RunSummary summary = simulation::run_scenario(s, &log);
    std::istringstream rows(log.str());
    std::string line;
    std::getline(rows, line);  // provenance comment
    std::getline(rows, line);  // header
    while (std::getline(rows, line)) {
      std::vector<double> v;
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
      if (v[0] < s.transient_s) continue;
      const Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
      const Eigen::Vector3d y = q * Eigen::Vector3d::UnitY();
      const double heading = std::atan2(y.y(), y.x()), beta = v[22] * 3.14159265358979323846 / 180.0;
      worst_heading_error = std::max(worst_heading_error, std::abs(std::remainder(heading - beta, 2 * 3.14159265358979323846)));
    }
    return summary;
  }();
  EXPECT_TRUE(r.result.completed());
  EXPECT_LT(r.rms_position_error_after_transient_m, 1e-3);
  EXPECT_LT(worst_heading_error, 1e-2) << "rad, body y heading against beta";
}

TEST(ClosedLoop, ARunBeyondThePositionBoundIsLostAndReportedNotCrashed) {
  simulation::Scenario s = shipped("helix_coordinated");
  s.options.initial_velocity_offset_I_mps = Eigen::Vector3d(0, 0, 4.0);  // sinking at 4 m/s off the helix
  s.outcome.lost_position_m = 1.0;
  s.options.duration_s = 5.0;
  const simulation::RunSummary r = simulation::run_scenario(s, nullptr);
  EXPECT_EQ(r.outcome, simulation::Outcome::kLost);
  EXPECT_NE(r.result.reason.find("position error"), std::string::npos) << r.result.reason;
  EXPECT_FALSE(r.result.reason.empty());
}

// --- Scenario files -------------------------------------------------------------------------------

std::string scenario_text(const std::string& replace, const std::string& with) {
  std::string text =
      "scenario: t\nplanform: " + testing::source_path("planforms/nexus.yaml") +
      "\nlookup: beta_coordinated\ntrajectory:\n  type: helix\n  centre_m: [0, 0, -10]\n  radius_m: 5\n"
      "  rate_radps: 0.8\n  duration_s: 10\nsimulation:\n  dt_s: 0.001\n";
  if (!replace.empty()) text.replace(text.find(replace), replace.size(), with);
  return text;
}

void expect_scenario_error(const std::string& text, const std::string& needle) {
  try {
    simulation::parse_scenario(text, "s.yaml");
    ADD_FAILURE() << "accepted: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml:"), std::string::npos) << e.what();
  }
}

TEST(ScenarioFile, ShippedScenariosLoad) {
  for (const char* name : {"helix_coordinated", "hover_to_hover_coordinated", "hover_to_hover_beta", "four_point_hover_beta"}) {
    EXPECT_NO_THROW(shipped(name)) << name;
  }
  EXPECT_NO_THROW(simulation::parse_scenario(scenario_text("", ""), "s.yaml"));
}

TEST(ScenarioFile, BadFilesAreRejectedNamingLineFieldAndValue) {
  expect_scenario_error(scenario_text("lookup: beta_coordinated", "lookup: beta_cordinated"), "did you mean 'beta_coordinated'");
  expect_scenario_error(scenario_text("type: helix", "type: spiral"), "unknown trajectory type");
  expect_scenario_error(scenario_text("radius_m: 5", "radius_m: -5"), "radius_m");
  expect_scenario_error(scenario_text("dt_s: 0.001", "dt_s: .nan"), "dt_s");
  expect_scenario_error(scenario_text("dt_s: 0.001", "dt_z: 0.001"), "unknown key");
  expect_scenario_error(scenario_text("  duration_s: 10\n", "  duration_s: 10\n  from_m: [0, 0, 0]\n"), "does not apply to a helix");
  EXPECT_THROW(simulation::load_scenario("/nonexistent/scenario.yaml"), InputError);
}

}  // namespace
}  // namespace aerobat::control

namespace aerobat::control {
namespace {

/// The helix on the finite-section plant without its w x p term, flown on `planform`.
std::string no_omega_helix(const std::string& planform) {
  return "scenario: fs\nplanform: " + testing::source_path("planforms/" + planform) +
         "\nplant: finite_section_no_omega\nlookup: coordinated\n"
         "trajectory: {type: helix, centre_m: [0, 0, -10], radius_m: 5.0, rate_radps: 0.8, "
         "climb_mps: 0.3, duration_s: 10}\n"
         "simulation: {dt_s: 0.005, initial_offset_m: [0.3, -0.4, 0.2]}\n";
}

// The thesis's assumption obeyed exactly (no w x p term) under its premise (the net moment is the
// commanded one): the finite-section plant's forces are the simple model's, so the run is the simple
// plant's run. The same plant with its airframe moment unmodelled is a different aircraft.
TEST(ClosedLoop, UnderTheNetPremiseTheAssumptionObeyedFliesExactlyAsTheSimplePlant) {
  // The strip sum and the lumped constants differ by rounding only (fit_plate sums the strips).
  constexpr double kRoundingTolerance_m = 1e-9;
  const std::string base = no_omega_helix("nexus.yaml");
  std::string simple_text = base;
  simple_text.replace(simple_text.find("finite_section_no_omega"), std::string("finite_section_no_omega").size(), "simple");
  const simulation::RunSummary simple = simulation::run_scenario(simulation::parse_scenario(simple_text, "fs.yaml"), nullptr);
  const simulation::RunSummary fs =
      simulation::run_scenario(simulation::parse_scenario(base + "moment: net\n", "fs.yaml"), nullptr);
  ASSERT_TRUE(fs.result.completed()) << fs.result.reason;
  EXPECT_EQ(fs.outcome, simulation::Outcome::kTracked);
  EXPECT_NEAR(fs.rms_position_error_m, simple.rms_position_error_m, kRoundingTolerance_m);
  EXPECT_NEAR(fs.max_position_error_m, simple.max_position_error_m, kRoundingTolerance_m);
  const simulation::RunSummary unmodelled =
      simulation::run_scenario(simulation::parse_scenario(base + "moment: airframe_unmodelled\n", "fs.yaml"), nullptr);
  EXPECT_GT(std::abs(unmodelled.rms_position_error_m - simple.rms_position_error_m), 1e-3)
      << "the airframe's own moment must change the run";
}

// With the thesis's printed mass properties (no airframe in the inertia) the airframe's own moment,
// unmodelled, throws the same helix out of control (docs/control.md).
TEST(ClosedLoop, WithTheThesisMassTheUnmodelledAirframeMomentLosesTheHelix) {
  const simulation::RunSummary r = simulation::run_scenario(
      simulation::parse_scenario(no_omega_helix("nexus_thesis_mass.yaml") + "moment: airframe_unmodelled\n", "fs.yaml"),
      nullptr);
  EXPECT_FALSE(r.result.completed());
}

// With the airframe's inertia (nexus.yaml, mass properties from components: J about 5-13 times the
// thesis's) the controller's moment, J times the commanded angular acceleration, is stiffer against
// the unmodelled aerodynamic moment: the same run with the moment unmodelled is flown, with a standing
// error ten times the net-premise run's, and smaller when the CG is moved to a 10 % MAC margin.
TEST(ClosedLoop, WithTheAirframeInertiaTheRunWithTheMomentUnmodelledIsFlownWithAStandingError) {
  const std::string unmodelled = "moment: airframe_unmodelled\n";
  const simulation::RunSummary with =
      simulation::run_scenario(simulation::parse_scenario(no_omega_helix("nexus.yaml") + "moment: net\n", "fs.yaml"), nullptr);
  const simulation::RunSummary without =
      simulation::run_scenario(simulation::parse_scenario(no_omega_helix("nexus.yaml") + unmodelled, "fs.yaml"), nullptr);
  const simulation::RunSummary balanced = simulation::run_scenario(
      simulation::parse_scenario(no_omega_helix("nexus_sm10.yaml") + unmodelled, "fs.yaml"), nullptr);
  ASSERT_TRUE(with.result.completed()) << with.result.reason;
  ASSERT_TRUE(without.result.completed()) << without.result.reason;
  ASSERT_TRUE(balanced.result.completed()) << balanced.result.reason;
  EXPECT_GT(without.rms_position_error_after_transient_m, 10.0 * with.rms_position_error_after_transient_m);
  EXPECT_LT(balanced.rms_position_error_after_transient_m, without.rms_position_error_after_transient_m);
}

}  // namespace
}  // namespace aerobat::control
