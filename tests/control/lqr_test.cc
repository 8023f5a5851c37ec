// The gain-scheduled LQR (control/lqr.h): its trims, its linearisation against central differences of
// the nonlinear error dynamics, the closed loop's eigenvalues at every trim, the schedule's
// interpolation and a hand-solved Riccati gain (its closed loop: tests/simulation/controller_law_test.cc).
#include "aerobat/control/lqr.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/trim.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/error.h"
#include "aerobat/math/scalar.h"
#include "level_flight.h"
#include "test_support.h"

namespace aerobat::control {
namespace {

using testing::nexus;
using testing::nexus_constants;

/// The plant of planforms/nexus.yaml on its simple model (the LQR's design model).
const dynamics::Vehicle& vehicle() {
  static const dynamics::Vehicle v(nexus(), std::make_shared<dynamics::SimpleModel>(nexus_constants().simple));
  return v;
}

const LqrPlant& plant() {
  static const LqrPlant p{ForceModel{nexus_constants().simple, nexus().air_density_kg_m3,
                                     vehicle().propeller().disc_area_m2(), vehicle().mass_kg()},
                          vehicle().inertia_B_kg_m2(), vehicle().propeller()};
  return p;
}

/// The schedule's trims (hover, level flight and 10 deg climbs at 2..12 m/s) and a level
/// coordinated turn at 8 m/s and 0.5 rad/s (a 16 m radius, 22 deg of bank).
constexpr double kTurnSpeed_mps = 8.0, kTurnRate_radps = 0.5;

std::vector<LqrTrim> trims() {
  std::vector<LqrTrim> out;
  const LqrScheduleGrid grid;
  out.push_back(lqr_trim(plant(), 0.0, 0.0));
  for (const double V : grid.speeds_mps) {
    if (V == 0.0) continue;
    for (const double gamma : grid.flight_paths_rad) out.push_back(lqr_trim(plant(), V, gamma));
  }
  out.push_back(lqr_trim(plant(), kTurnSpeed_mps, 0.0, kTurnRate_radps));
  return out;
}

std::string describe(const LqrTrim& t) {
  return std::to_string(t.speed_mps) + " m/s, gamma " + std::to_string(t.flight_path_rad * math::kDegreesPerRadian) +
         " deg, turn " + std::to_string(t.turn_rate_radps) + " rad/s";
}

// --- Trims -----------------------------------------------------------------------------------------

TEST(LqrTrim, LevelFlightTrimsAreTheFlightModelsTrimsOfTheSimplePlant) {
  // The look-up solves the controller's force law (floored in-plane speeds), dynamics/trim.h the
  // plant's (exact speeds) to kTrimTolerance_N; the floor moves the force by ~1e-15 N, so pitch and thrust
  // agree to the trims' own tolerance, stated here with a margin.
  constexpr double kAngleTolerance_rad = 1e-8, kThrustTolerance_N = 1e-8;
  for (const double V : {2.0, 4.0, 8.0, 12.0}) {
    const dynamics::TrimPoint reference = dynamics::trim_level_flight(vehicle(), V);
    ASSERT_TRUE(reference.found) << V;
    const LqrTrim t = lqr_trim(plant(), V, 0.0);
    const Eigen::Vector3d nose_I = t.R_HD.col(0);
    EXPECT_NEAR(std::atan2(-nose_I.z(), nose_I.x()), reference.alpha_rad, kAngleTolerance_rad) << V << " m/s";
    EXPECT_NEAR(t.thrust_N, reference.thrust_N, kThrustTolerance_N) << V << " m/s";
  }
  const dynamics::TrimPoint hover = dynamics::trim_hover(vehicle());
  EXPECT_NEAR(lqr_trim(plant(), 0.0, 0.0).thrust_N, hover.thrust_N, kThrustTolerance_N);
}

TEST(LqrTrim, TheErrorDynamicsVanishAtEachTrim) {
  // Zero error and zero input deviation is an equilibrium: the trim's force residual (the look-up's
  // 1e-12 (1 + |f|) N) divided by the mass, well below this.
  constexpr double kEquilibriumTolerance = 1e-10;
  for (const LqrTrim& t : trims()) {
    EXPECT_LT(lqr_error_dynamics(plant(), t, LqrState::Zero(), LqrInput::Zero()).cwiseAbs().maxCoeff(),
              kEquilibriumTolerance)
        << describe(t);
  }
}

TEST(LqrTrim, TheCoordinatedTurnBanksByTheCentripetalAngleWithoutSideslip) {
  // A level coordinated turn: no side force, so the body y axis is normal to m (a - g), tan(bank) =
  // V Omega / g; no sideslip, v_y = 0.
  constexpr double kTolerance = 1e-10;
  const LqrTrim t = lqr_trim(plant(), kTurnSpeed_mps, 0.0, kTurnRate_radps);
  const double bank = std::atan2(t.R_HD(2, 1), t.R_HD(1, 1));  // the body y axis's dip in H
  EXPECT_NEAR(bank, std::atan(kTurnSpeed_mps * kTurnRate_radps / dynamics::kStandardGravity_mps2), kTolerance);
  EXPECT_NEAR(t.v_B_mps.y(), 0.0, kTolerance);
}

TEST(LqrTrim, RefusesADescentSteeperThanTheGlideAngle) {
  // At 8 m/s the level trim's angle of attack is under 2 deg, so a steady nose-first -10 deg descent
  // needs negative thrust; the look-up's root there flies tail first (the propeller braking), and the
  // trim says so rather than handing the schedule that branch.
  const double gamma = -10.0 * math::kRadiansPerDegree, V = 8.0, m = plant().model.mass_kg;
  LookupRequest descent;
  descent.velocity_I_mps.value = V * Eigen::Vector3d(std::cos(gamma), 0.0, -std::sin(gamma));
  descent.force_I_N.value = Eigen::Vector3d(0.0, 0.0, -m * dynamics::kStandardGravity_mps2);
  descent.beta_rad = {math::kHalfPi, 0.0, 0.0};
  BetaCoordinatedLookup rule;
  const LookupResult root = rule.lookup(descent, plant().model);
  ASSERT_TRUE(root.converged && root.feasible);
  EXPECT_LT(root.R_d.col(0).dot(descent.velocity_I_mps.value), 0.0) << "the look-up's root flies tail first";
  EXPECT_THROW(lqr_trim(plant(), V, gamma), NumericalError);
}

// --- Linearisation ---------------------------------------------------------------------------------

TEST(LqrLinearisation, JacobiansEqualCentralDifferencesOfTheErrorDynamicsAtEachTrim) {
  // Step 1e-7 in every state and input. Where the force law is smooth the difference's error is the
  // truncation h^2 |f'''| / 6 plus the rounding eps |f| / h ~ 2e-8 (|f| ~ g). In hover the in-plane
  // speeds vanish, where the law is only once differentiable (docs/control.md, section 11): there the
  // error is first order, about k_h h / m ~ 3e-7. The tolerance is relative to the largest entry.
  constexpr double kStep = 1e-7, kTolerance = 1e-7;
  for (const LqrTrim& t : trims()) {
    const LqrLinearisation lin = lqr_linearise(plant(), t);
    LqrA A_fd;
    LqrB B_fd;
    for (int j = 0; j < kLqrStates; ++j) {
      LqrState dx = LqrState::Zero();
      dx[j] = kStep;
      A_fd.col(j) = (lqr_error_dynamics(plant(), t, dx, LqrInput::Zero()) -
                     lqr_error_dynamics(plant(), t, -dx, LqrInput::Zero())) / (2.0 * kStep);
    }
    for (int j = 0; j < kLqrInputs; ++j) {
      LqrInput du = LqrInput::Zero();
      du[j] = kStep;
      B_fd.col(j) = (lqr_error_dynamics(plant(), t, LqrState::Zero(), du) -
                     lqr_error_dynamics(plant(), t, LqrState::Zero(), -du)) / (2.0 * kStep);
    }
    const double scale_A = 1.0 + lin.A.cwiseAbs().maxCoeff(), scale_B = 1.0 + lin.B.cwiseAbs().maxCoeff();
    EXPECT_LT((lin.A - A_fd).cwiseAbs().maxCoeff(), kTolerance * scale_A) << describe(t) << "\nA:\n"
                                                                        << lin.A << "\nfd:\n" << A_fd;
    EXPECT_LT((lin.B - B_fd).cwiseAbs().maxCoeff(), kTolerance * scale_B) << describe(t);
  }
}

// --- Gains ------------------------------------------------------------------------------------------

TEST(LqrGain, DoubleIntegratorGainEqualsTheHandSolvedRiccatiCase) {
  // A = [0 1; 0 0], B = [0; 1], Q = diag(q1, q2), R = r (tests/math/riccati_test.cc derives P):
  //   K = [sqrt(q1 / r), sqrt((q2 + 2 sqrt(q1 r)) / r)].
  constexpr double kTolerance = 1e-10;
  const double q1 = 4.0, q2 = 0.5, r = 0.25;
  Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Zero(2, 2), R(1, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  Q.diagonal() << q1, q2;
  R << r;
  const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
  EXPECT_NEAR(K(0, 0), std::sqrt(q1 / r), kTolerance);
  EXPECT_NEAR(K(0, 1), std::sqrt((q2 + 2.0 * std::sqrt(q1 * r)) / r), kTolerance);
}

TEST(LqrGain, RefusesAnUnstabilisableSystemWithANumericalError) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  EXPECT_THROW(lqr_gain(A, B, Eigen::MatrixXd::Identity(2, 2), Eigen::MatrixXd::Identity(1, 1)), NumericalError);
}

TEST(LqrGain, RefusesAnInputWeightThatIsNotPositiveDefinite) {
  EXPECT_THROW(lqr_gain(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Identity(1, 1),
                        Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Zero(1, 1)),
               InputError);
}

/// Every closed-loop eigenvalue of the designs lies left of -kStabilityMargin_per_s: the slowest mode
/// decays with a time constant below 1 / kStabilityMargin_per_s = 5 s, a requirement of a tracking
/// controller on a trajectory of tens of seconds, not a number read off the result.
constexpr double kStabilityMargin_per_s = 0.2;

TEST(LqrSchedule, TheClosedLoopLinearisationIsStableWithMarginAtEachTrim) {
  const LqrWeights weights;
  for (const LqrTrim& t : trims()) {
    const LqrDesignPoint p = lqr_design(plant(), t, weights);
    const LqrA closed = p.linearisation.A - p.linearisation.B * p.K;
    EXPECT_LT(closed.eigenvalues().real().maxCoeff(), -kStabilityMargin_per_s) << describe(t);
    std::cout << "[ trim ] " << describe(t) << ": pitch " << std::asin(-t.R_HD(2, 0)) * math::kDegreesPerRadian
              << " deg, thrust " << t.thrust_N << " N, max Re eig(A - B K) " << p.spectral_abscissa << " 1/s\n";
  }
}

TEST(LqrSchedule, TheLevelFlightGainAlsoStabilisesTheCoordinatedTurn) {
  // The schedule has no turn-rate axis: the gain it gives at the turn's speed and flight path must
  // stabilise the turn's own linearisation.
  const LqrSchedule schedule(plant(), LqrScheduleGrid{}, LqrWeights{});
  const LqrLinearisation turn = lqr_linearise(plant(), lqr_trim(plant(), kTurnSpeed_mps, 0.0, kTurnRate_radps));
  const LqrA closed = turn.A - turn.B * schedule.gain(kTurnSpeed_mps, 0.0);
  EXPECT_LT(closed.eigenvalues().real().maxCoeff(), -kStabilityMargin_per_s);
  std::cout << "[ turn ] level gain on the turn: max Re eig(A - B K) " << closed.eigenvalues().real().maxCoeff()
            << " 1/s\n";
}

TEST(LqrSchedule, GivesTheDesignedGainAtEachGridPointAndInterpolatesLinearlyBetween) {
  constexpr double kTolerance = 1e-12;  // a weighted sum of two gains of O(10..100)
  const LqrSchedule schedule(plant(), LqrScheduleGrid{}, LqrWeights{});
  const LqrScheduleGrid& grid = schedule.grid();
  const std::size_t n_g = grid.flight_paths_rad.size();
  for (std::size_t i = 0; i < grid.speeds_mps.size(); ++i) {
    for (std::size_t j = 0; j < n_g; ++j) {
      const LqrGain K = schedule.gain(grid.speeds_mps[i], grid.flight_paths_rad[j]);
      EXPECT_LT((K - schedule.points()[i * n_g + j].K).cwiseAbs().maxCoeff(), kTolerance) << i << ", " << j;
    }
  }
  // A quarter of the way from 4 to 6 m/s at gamma = 0 (the first row), half way up to the 10 deg row
  // at 4 m/s, and beyond the grid's ends (clamped: a descent takes the level gains).
  ASSERT_EQ(grid.flight_paths_rad.front(), 0.0);
  const LqrGain& K4 = schedule.points()[2 * n_g].K;
  const LqrGain& K6 = schedule.points()[3 * n_g].K;
  const LqrGain& K4_climb = schedule.points()[2 * n_g + 1].K;
  const double half_row = 0.5 * grid.flight_paths_rad[1];
  EXPECT_LT((schedule.gain(4.5, 0.0) - (0.75 * K4 + 0.25 * K6)).cwiseAbs().maxCoeff(), kTolerance * K4.norm());
  EXPECT_LT((schedule.gain(4.0, half_row) - 0.5 * (K4 + K4_climb)).cwiseAbs().maxCoeff(), kTolerance * K4.norm());
  EXPECT_GT((K4_climb - K4).cwiseAbs().maxCoeff(), 1e3 * kTolerance * K4.norm()) << "the rows differ";
  EXPECT_EQ(schedule.gain(20.0, 0.0), schedule.gain(grid.speeds_mps.back(), 0.0));
  EXPECT_EQ(schedule.gain(8.0, 1.0), schedule.gain(8.0, grid.flight_paths_rad.back()));
  EXPECT_EQ(schedule.gain(8.0, -0.2), schedule.gain(8.0, 0.0));
}

// --- Closed loop ---------------------------------------------------------------------------------

using testing::LevelFlight;

/// The plant on the reference in the look-up's attitude and thrust (at rest in T').
ControllerInput on_the_reference(const TrajectorySample& ref, const LookupResult& L) {
  ControllerInput in;
  in.state.p_I_m = ref.p_I[0];
  in.state.q_IB = Eigen::Quaterniond(L.R_d);
  in.state.v_B_mps = L.R_d.transpose() * ref.p_I[1];
  in.thrust_N = L.T_d;
  return in;
}

TEST(LqrController, OnItsReferenceTheErrorStateVanishesAndTheInputsAreTheTrims) {
  // On the 8 m/s level path in the look-up's attitude and thrust, x = 0 (to the look-up's tolerance) and
  // the output is the trim's: no moment (no rate to hold) and no thrust acceleration.
  constexpr double kTolerance = 1e-9;
  const LevelFlight path(8.0, 20.0);
  LqrController controller(plant(), LqrScheduleGrid{}, LqrWeights{}, std::make_unique<BetaCoordinatedLookup>());
  const TrajectorySample ref = path.sample(3.0);
  const LookupResult L = controller.nominal(ref);
  const ControllerInput in = on_the_reference(ref, L);
  EXPECT_LT(controller.error_state(ref, in, L).cwiseAbs().maxCoeff(), kTolerance);
  const ControllerOutput out = controller.compute(ref, in);
  EXPECT_LT(out.moment_B_Nm.norm(), kTolerance);
  EXPECT_LT(std::abs(out.thrust_ddot_Nps2), kTolerance);
  EXPECT_NEAR(L.T_d, lqr_trim(plant(), 8.0, 0.0).thrust_N, kTolerance);
}

TEST(LqrController, SaysWhenItsGainsComeFromOutsideTheScheduleAndRefusesANonFiniteReference) {
  // The default grid ends at 12 m/s and has no descent: 8 m/s level is inside, 15 m/s level and an
  // 8 m/s descent are outside (the edge's gains, flagged); a NaN speed is a numerical error.
  LqrController controller(plant(), LqrScheduleGrid{}, LqrWeights{}, std::make_unique<BetaCoordinatedLookup>());
  auto fly = [&](const Trajectory& path) {
    const TrajectorySample ref = path.sample(1.0);
    controller.compute(ref, on_the_reference(ref, controller.nominal(ref)));
    return controller.last_outside_schedule();
  };
  EXPECT_FALSE(fly(LevelFlight(8.0, 20.0)));
  EXPECT_TRUE(fly(LevelFlight(15.0, 20.0)));
  EXPECT_FALSE(fly(LevelFlight(8.0, 20.0))) << "the flag is the last call's, not a latch";
  EXPECT_FALSE(controller.schedule().covers(8.0, -0.1)) << "no descending design point";
  TrajectorySample bad = LevelFlight(8.0, 20.0).sample(1.0);
  bad.p_I[1].x() = std::numeric_limits<double>::quiet_NaN();
  ControllerInput in;
  EXPECT_THROW(controller.compute(bad, in), NumericalError);
}

}  // namespace
}  // namespace aerobat::control
