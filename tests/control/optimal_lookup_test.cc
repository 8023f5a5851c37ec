// The optimisation-based look-up rules closest and blended (docs/control.md, section 14).
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <utility>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/lookup.h"
#include "aerobat/control/optimal_lookup.h"
#include "aerobat/math/so3.h"
#include "aerobat/simulation/scenario.h"
#include "lookup_requests.h"
#include "test_support.h"

namespace aerobat::control {
namespace {

const ForceModel& model() { return testing::nexus_force_model(); }

double weight_N() { return model().mass_kg * dynamics::kStandardGravity_mps2; }

/// A smooth path of requests with analytic derivatives: the velocity u(t) = u0 + u1 sin(t) + (0, 0.3 t, 0)
/// scaled by `speed`, a desired acceleration that turns and climbs, and a heading that turns.
LookupRequest path_at(double t, double speed) {
  const Eigen::Vector3d u = speed * Eigen::Vector3d(1.0 + 0.15 * std::sin(t), 0.3 + 0.1 * t, -0.1 * std::cos(t));
  const Eigen::Vector3d u1 = speed * Eigen::Vector3d(0.15 * std::cos(t), 0.1, 0.1 * std::sin(t));
  const Eigen::Vector3d u2 = speed * Eigen::Vector3d(-0.15 * std::sin(t), 0.0, 0.1 * std::cos(t));
  return testing::turning_climb_request(t, u, u1, u2);
}

/// The force balance's residual of a result [N].
double force_residual(const LookupResult& L, const LookupRequest& r) {
  const Eigen::Vector3d w = L.R_d.transpose() * r.velocity_I_mps.value;
  return (L.R_d * model().force<double>(w, L.T_d) - r.force_I_N.value).norm();
}

/// The look-up's tolerance on the force balance, with room for the chord steps' rounding [N].
constexpr double kForceBalance_N = 1e-11;

void expect_derivatives_match_central_differences(const std::string& rule_name, double speed) {
  constexpr double kStep = 1e-4;
  // Central differences: truncation ~ h^2 |R'''| ~ 1e-8, rounding eps / h ~ 1e-12 for the first and
  // eps / h^2 ~ 1e-8 for the second derivative (the root is solved to 1e-12): the controller's
  // look-up tests' tolerances.
  constexpr double kFirst = 1e-6, kSecond = 1e-4;
  for (double t : {0.0, 0.7, 1.9}) {
    auto rule = make_lookup_rule(rule_name);
    auto at_t = [&](double s) { return path_at(s, speed); };
    rule->lookup(at_t(t - 2 * kStep), model());
    const LookupResult minus = rule->lookup(at_t(t - kStep), model());
    const LookupResult at = rule->lookup(at_t(t), model());
    const LookupResult plus = rule->lookup(at_t(t + kStep), model());
    ASSERT_TRUE(at.converged && at.feasible && !at.fallback) << rule_name << " at " << t;
    const std::string where = rule_name + " at V = " + std::to_string(speed) + ", t = " + std::to_string(t);
    EXPECT_LT(((plus.R_d - minus.R_d) / (2 * kStep) - at.R_d_dot).norm(), kFirst) << where << " R_d'";
    EXPECT_LT(((plus.R_d - 2 * at.R_d + minus.R_d) / (kStep * kStep) - at.R_d_ddot).norm(), kSecond) << where << " R_d''";
    EXPECT_NEAR((plus.T_d - minus.T_d) / (2 * kStep), at.T_d_dot, kFirst) << where << " T_d'";
    EXPECT_NEAR((plus.T_d - 2 * at.T_d + minus.T_d) / (kStep * kStep), at.T_d_ddot, kSecond) << where << " T_d''";
    EXPECT_LT(((plus.w_d_B - minus.w_d_B) / (2 * kStep) - at.w_d_dot_B).norm(), kFirst) << where << " w_d'";
    EXPECT_LT(force_residual(at, at_t(t)), kForceBalance_N) << where;
    // The derivatives are not trivially zero on this path.
    EXPECT_GT(at.R_d_dot.norm(), 1e-3) << where;
  }
}

TEST(ClosestLookup, DerivativesMatchCentralDifferencesInSlowAndFastFlight) {
  expect_derivatives_match_central_differences("closest", 0.3);
  expect_derivatives_match_central_differences("closest", 3.0);
}

TEST(BlendedLookup, DerivativesMatchCentralDifferencesWhereTheWeightIsBetweenZeroAndOne) {
  // |u| runs through 2.1-2.6 m/s on this path: 0 < w < 1, and w', w'' enter.
  const double speed = 2.0;
  for (double t : {0.0, 0.7, 1.9}) {
    const double w = BlendedLookup::weight(path_at(t, speed).velocity_I_mps.value.norm())[0];
    ASSERT_GT(w, 0.05);
    ASSERT_LT(w, 0.95);
  }
  expect_derivatives_match_central_differences("blended", speed);
}

TEST(BlendedLookup, WeightIsATwiceDifferentiableStepFromHoverToCruise) {
  EXPECT_EQ(BlendedLookup::weight(0.0)[0], 0.0);
  EXPECT_EQ(BlendedLookup::weight(BlendedLookup::kBlendZeroBelow_mps)[0], 0.0);
  EXPECT_EQ(BlendedLookup::weight(BlendedLookup::kBlendOneAbove_mps)[0], 1.0);
  EXPECT_EQ(BlendedLookup::weight(10.0)[0], 1.0);
  constexpr double h = 1e-5;
  // Grid points 1/32 m/s away from the ends, where w''' jumps and the differences lose their order.
  for (double V = 0.53125; V < 4.5; V += 0.0625) {
    const auto w = BlendedLookup::weight(V), wp = BlendedLookup::weight(V + h), wm = BlendedLookup::weight(V - h);
    EXPECT_NEAR((wp[0] - wm[0]) / (2 * h), w[1], 1e-8) << V;
    EXPECT_NEAR((wp[1] - wm[1]) / (2 * h), w[2], 1e-7) << V;
    EXPECT_GE(w[1], 0.0) << "monotone";
  }
  // C^2 at the ends: the derivatives vanish there from inside.
  for (double V : {BlendedLookup::kBlendZeroBelow_mps + 1e-6, BlendedLookup::kBlendOneAbove_mps - 1e-6}) {
    EXPECT_NEAR(BlendedLookup::weight(V)[1], 0.0, 1e-10);
    EXPECT_NEAR(BlendedLookup::weight(V)[2], 0.0, 1e-4);
  }
}

TEST(ClosestLookup, InHoverIsTheNoseUpAttitudeAtTheHeadingWithTheWeightAsThrust) {
  LookupRequest hover;
  hover.force_I_N.value = Eigen::Vector3d(0, 0, -weight_N());
  for (double beta : {0.0, 0.7, -2.0}) {
    hover.beta_rad = {beta, 0.0, 0.0};
    ClosestLookup closest;
    BetaCoordinatedLookup beta_rule;
    const LookupResult L = closest.lookup(hover, model());
    EXPECT_TRUE(L.converged && L.feasible);
    EXPECT_NEAR((L.R_d - beta_rule.lookup(hover, model()).R_d).norm(), 0.0, 1e-12) << beta;
    EXPECT_NEAR(L.T_d, weight_N(), 1e-12);
  }
}

TEST(ClosestLookup, NoAttitudeOfTheFeasibleCurveIsNearerTheReference) {
  // The beta-coordinated rule, run over headings, walks along the same feasible curve: none of its
  // points may be nearer R_ref (the hover attitude at the request's heading) than closest's answer.
  for (double speed : {0.3, 3.0}) {
    const LookupRequest r = path_at(0.7, speed);
    ClosestLookup closest;
    const LookupResult L = closest.lookup(r, model());
    ASSERT_TRUE(L.converged);
    const Eigen::Matrix3d R_ref = BetaCoordinatedLookup().lookup([&] {
      LookupRequest hover;
      hover.force_I_N.value = Eigen::Vector3d(0, 0, -weight_N());
      hover.beta_rad = r.beta_rad;
      return hover;
    }(), model()).R_d;
    const double best = math::log_so3<double>(Eigen::Matrix3d(R_ref.transpose() * L.R_d)).norm();
    BetaCoordinatedLookup walker;
    int points = 0;
    for (double dbeta = -0.6; dbeta <= 0.6; dbeta += 0.01) {
      LookupRequest other = r;
      other.beta_rad = {r.beta_rad[0] + dbeta, 0.0, 0.0};
      const LookupResult B = walker.lookup(other, model());
      if (!B.converged || force_residual(B, r) > kForceBalance_N) continue;
      ++points;
      EXPECT_GE(math::log_so3<double>(Eigen::Matrix3d(R_ref.transpose() * B.R_d)).norm(), best - 1e-9)
          << "speed " << speed << " dbeta " << dbeta;
    }
    EXPECT_GT(points, 100) << speed;
  }
}

TEST(ClosestLookup, ColdStartByNloptAndWarmNewtonStepAgree) {
  const LookupRequest r0 = path_at(0.7, 3.0), r1 = path_at(0.701, 3.0);
  ClosestLookup warm;
  warm.lookup(r0, model());
  EXPECT_EQ(warm.last_path(), OptimalLookupPath::kNlopt);
  const LookupResult by_newton = warm.lookup(r1, model());
  EXPECT_EQ(warm.last_path(), OptimalLookupPath::kNewton);
  ClosestLookup cold;
  const LookupResult by_nlopt = cold.lookup(r1, model());
  EXPECT_EQ(cold.last_path(), OptimalLookupPath::kNlopt);
  ASSERT_TRUE(by_newton.converged && by_nlopt.converged);
  constexpr double kSameRoot = 1e-10;  // both polished to the 1e-12 tolerances
  EXPECT_LT((by_newton.R_d - by_nlopt.R_d).norm(), kSameRoot);
  EXPECT_NEAR(by_newton.T_d, by_nlopt.T_d, kSameRoot);
  EXPECT_LT((by_newton.R_d_ddot - by_nlopt.R_d_ddot).norm(), 1e-6);
}

TEST(BlendedLookup, AtCruiseIsTheCoordinatedRuleAndBetweenIsNeitherRule) {
  const LookupRequest cruise = path_at(0.7, 5.0);
  ASSERT_GE(cruise.velocity_I_mps.value.norm(), BlendedLookup::kBlendOneAbove_mps);
  BlendedLookup blended;
  CoordinatedLookup coordinated;
  const LookupResult B = blended.lookup(cruise, model()), C = coordinated.lookup(cruise, model());
  EXPECT_EQ((B.R_d - C.R_d).norm(), 0.0);
  EXPECT_EQ((B.R_d_ddot - C.R_d_ddot).norm(), 0.0);
  EXPECT_EQ(B.T_d_ddot, C.T_d_ddot);
  // Between hover and cruise the blend is a third attitude on the curve.
  const LookupRequest between = path_at(0.7, 2.0);
  const LookupResult Bb = BlendedLookup().lookup(between, model());
  const LookupResult Cb = CoordinatedLookup().lookup(between, model());
  const LookupResult Kb = ClosestLookup().lookup(between, model());
  ASSERT_TRUE(Bb.converged);
  EXPECT_LT(force_residual(Bb, between), kForceBalance_N);
  EXPECT_GT((Bb.R_d - Cb.R_d).norm(), 1e-3);
  EXPECT_GT((Bb.R_d - Kb.R_d).norm(), 1e-3);
}

TEST(BlendedLookup, SlowingDownOutOfCruiseTheBlendLeavesTheCoordinatedAttitudeContinuously) {
  // Requests whose speed falls from 4.5 to 3.5 m/s in steps of about 1 mm/s: above V_1 the coordinated
  // answer, below it the
  // optimiser, warm-started from that answer. Each step moves R_d by the step's share of a smooth path.
  BlendedLookup blended;
  Eigen::Matrix3d previous = Eigen::Matrix3d::Zero();
  int coordinated = 0, warm = 0;
  double largest_jump = 0.0;
  for (int k = 0; k <= 900; ++k) {
    const double scale = 3.9 - 0.001 * k;  // |u| = 1.16 scale on this path
    const LookupRequest r = path_at(0.7, scale);
    const LookupResult L = blended.lookup(r, model());
    ASSERT_TRUE(L.converged && L.feasible) << scale;
    EXPECT_LT(force_residual(L, r), kForceBalance_N) << scale;
    coordinated += blended.last_path() == OptimalLookupPath::kCoordinated;
    warm += blended.last_path() == OptimalLookupPath::kNewton;
    if (k > 0) largest_jump = std::max(largest_jump, (L.R_d - previous).norm());
    previous = L.R_d;
  }
  EXPECT_GT(coordinated, 100);
  EXPECT_GT(warm, 100);
  // One step turns R_d by its share of a smooth path: under 1e-2 (a jump to another attitude would not be).
  EXPECT_LT(largest_jump, 1e-2);
}

TEST(BlendedLookup, InHoverIsTheClosestRule) {
  // Below kBlendZeroBelow_mps the weight is 0: the stated bound is the rounding of the same solve,
  // 1e-12, at rest (where the coordinated rule falls back) and in slow flight.
  constexpr double kHoverBound = 1e-12;
  for (double speed : {0.0, 0.3, 0.8}) {
    BlendedLookup blended;
    ClosestLookup closest;
    for (double t : {0.0, 0.001, 0.002}) {
      const LookupRequest r = path_at(t, speed);
      ASSERT_LE(r.velocity_I_mps.value.norm(), BlendedLookup::kBlendZeroBelow_mps);
      const LookupResult B = blended.lookup(r, model()), K = closest.lookup(r, model());
      EXPECT_FALSE(B.fallback) << speed;
      EXPECT_LT((B.R_d - K.R_d).norm(), kHoverBound) << speed;
      EXPECT_LT((B.R_d_ddot - K.R_d_ddot).norm(), kHoverBound) << speed;
      EXPECT_NEAR(B.T_d, K.T_d, kHoverBound) << speed;
    }
  }
}

TEST(ClosestLookup, AThrustBeyondItsBoundIsFlaggedNotSilent) {
  // Hover needs T = m g; with the upper bound below it the force balance cannot be met.
  LookupRequest hover;
  hover.force_I_N.value = Eigen::Vector3d(0, 0, -weight_N());
  ClosestLookup bounded(0.5 * weight_N());
  const LookupResult L = bounded.lookup(hover, model());
  EXPECT_FALSE(L.feasible);
  EXPECT_FALSE(L.converged) << "the force balance is not met, so no root was found";
  EXPECT_LE(L.T_d, 0.5 * weight_N() + 1e-12);
  EXPECT_TRUE(L.R_d.allFinite());
  // In slow flight the optimum's thrust (about 1.1 N on this request) above a bound of 0.95 N: the
  // rule moves along the curve to the bound's end of the allowed arc, meets the force balance there and
  // says so.
  const LookupRequest slow = path_at(0.7, 2.0);
  const LookupResult free = ClosestLookup().lookup(slow, model());
  ASSERT_TRUE(free.converged && free.feasible);
  ASSERT_GT(free.T_d, 1.0);
  ClosestLookup capped(0.95);
  const LookupResult C = capped.lookup(slow, model());
  EXPECT_TRUE(C.converged);
  EXPECT_FALSE(C.feasible);
  EXPECT_EQ(C.T_d, 0.95);
  EXPECT_EQ(C.T_d_dot, 0.0);
  EXPECT_LT(force_residual(C, slow), kForceBalance_N);
  // The warm (tracking) path keeps the bound and the flag.
  const LookupResult C2 = capped.lookup(path_at(0.701, 2.0), model());
  EXPECT_EQ(capped.last_path(), OptimalLookupPath::kNewton);
  EXPECT_FALSE(C2.feasible);
  EXPECT_EQ(C2.T_d, 0.95);
}

TEST(OptimalLookup, RulesAreRegisteredByName) {
  for (const char* name : {"closest", "blended"}) {
    EXPECT_EQ(make_lookup_rule(name)->name(), name);
    EXPECT_NE(std::find(lookup_rule_names().begin(), lookup_rule_names().end(), name), lookup_rule_names().end());
  }
}

// --- Closed loop ----------------------------------------------------------------------------------

/// The hover-to-hover of thesis sec. 5.3: 4 s hover, a move of `distance_m` north (1 s ramp, 2 s at
/// distance / 3, 1 s ramp), hover, with the body y axis north (beta = 0, the shipped
/// hover_to_hover_beta.yaml's heading).
std::string hover_move_hover(const std::string& rule, double distance_m) {
  return "scenario: hmh\nplanform: " + testing::source_path("planforms/nexus.yaml") + "\nplant: simple\nlookup: " + rule +
         "\ntrajectory:\n  type: hover_to_hover\n  from_m: [0, 0, -5]\n  to_m: [" + std::to_string(distance_m) +
         ", 0, -5]\n  beta_deg: 0\n  end_s: 12\nsimulation:\n  dt_s: 0.001\n  initial_offset_m: [0.05, 0.0, 0.0]\n"
         "  transient_s: 2\n  control_at_stages: true\n";
}

TEST(ClosedLoop, LyapunovFunctionNeverIncreasesWithTheOptimalRulesThroughHoverAndForwardFlight) {
  // With the controller inside every RK4 stage the loop is the continuous one up to O(dt^4); V may rise
  // only by that, 1e-9 relative (the existing rules' test). closest flies the shipped 10 m move (up to
  // 3.3 m/s); blended a 6 m move (up to 2 m/s, w up to 0.21), where it blends towards the coordinated
  // attitude, 90 deg of yaw away from the heading beta (docs/control.md, section 14.6, for the 8 and 10 m
  // moves).
  const std::pair<const char*, double> runs[] = {{"closest", 10.0}, {"blended", 6.0}};
  for (const auto& [rule, distance] : runs) {
    const simulation::RunSummary r =
        simulation::run_scenario(simulation::parse_scenario(hover_move_hover(rule, distance), "hmh.yaml"), nullptr);
    EXPECT_TRUE(r.result.completed()) << rule << ": " << r.result.reason;
    EXPECT_EQ(r.lyapunov_increases, 0) << rule;
    EXPECT_EQ(r.infeasible_steps, 0) << rule;
    EXPECT_LT(r.rms_position_error_after_transient_m, 1e-2) << rule;
  }
}

}  // namespace
}  // namespace aerobat::control
