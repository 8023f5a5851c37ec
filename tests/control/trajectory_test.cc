#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aerobat/control/trajectory.h"
#include "aerobat/error.h"

namespace aerobat::control {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Every analytic derivative against the central difference of the one below it.
void expect_derivatives_match_finite_differences(const Trajectory& trajectory) {
  constexpr double kStep_s = 1e-5;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> time(0.0, trajectory.duration_s());
  for (int trial = 0; trial < 200; ++trial) {
    const double t = time(rng);
    const TrajectorySample plus = trajectory.sample(t + kStep_s), minus = trajectory.sample(t - kStep_s);
    const TrajectorySample at = trajectory.sample(t);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d numeric = (plus.p_I[k] - minus.p_I[k]) / (2 * kStep_s);
      // Central-difference error ~ h^2 |p^(k+3)| / 6 plus rounding ~ eps |p^(k)| / h.
      const double tolerance = 1e-6 * (1.0 + at.p_I[k + 1].norm() + at.p_I[k].norm() * 1e-3);
      EXPECT_LT((numeric - at.p_I[k + 1]).norm(), tolerance) << trajectory.name() << " t = " << t << " order " << k + 1;
    }
    for (int k = 0; k < 2; ++k) {
      const double numeric = (plus.beta_rad[k] - minus.beta_rad[k]) / (2 * kStep_s);
      EXPECT_NEAR(numeric, at.beta_rad[k + 1], 1e-6) << trajectory.name() << " t = " << t << " beta order " << k + 1;
    }
  }
}

/// Four continuous derivatives of position and two of beta across every segment boundary.
void expect_continuous_at_knots(const PiecewiseTrajectory& trajectory) {
  constexpr double kTolerance = 1e-8;
  for (std::size_t i = 1; i < trajectory.segments().size(); ++i) {
    const HermiteSegment& left = trajectory.segments()[i - 1];
    const double t = trajectory.segments()[i].t0_s;
    EXPECT_NEAR(left.t0_s + left.duration_s, t, 1e-12);
    const TrajectorySample before = trajectory.sample(t - 1e-12), after = trajectory.sample(t + 1e-12);
    for (int k = 0; k < 5; ++k) EXPECT_LT((before.p_I[k] - after.p_I[k]).norm(), kTolerance) << "order " << k << " at " << t;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(before.beta_rad[k], after.beta_rad[k], kTolerance) << "beta order " << k;
  }
}

TEST(Trajectory, HelixDerivativesMatchFiniteDifferences) {
  const HelixTrajectory helix(Eigen::Vector3d(0, 0, -10), 5.0, 0.8, 0.5, 30.0);
  expect_derivatives_match_finite_differences(helix);
  const TrajectorySample s = helix.sample(1.3);
  EXPECT_NEAR((s.p_I[0] - Eigen::Vector3d(0, 0, -10 - 0.65)).head<2>().norm(), 5.0, 1e-12);
  EXPECT_NEAR(s.p_I[1].z(), -0.5, 1e-15) << "climbing is -z in NED";
}

TEST(Trajectory, HelixHeadingKeepsTheBodyYAxisNormalToTheHorizontalVelocity) {
  for (double rate : {0.8, -0.5}) {
    const HelixTrajectory helix(Eigen::Vector3d::Zero(), 4.0, rate, 0.0, 20.0);
    for (double t : {0.0, 1.0, 7.3}) {
      const TrajectorySample s = helix.sample(t);
      const Eigen::Vector2d y_axis(std::cos(s.beta_rad[0]), std::sin(s.beta_rad[0]));
      EXPECT_NEAR(y_axis.dot(s.p_I[1].head<2>().normalized()), 0.0, 1e-12);
      // Heading + 90 deg: the y axis is the velocity turned clockwise (to starboard) seen from above.
      const Eigen::Vector2d v = s.p_I[1].head<2>().normalized();
      EXPECT_NEAR(y_axis.x(), -v.y(), 1e-12);
      EXPECT_NEAR(y_axis.y(), v.x(), 1e-12);
    }
  }
}

TEST(Trajectory, HoverToHoverHoldsThenCruisesAtConstantVelocityThenHoldsFromEightSeconds) {
  const Eigen::Vector3d from(0, 0, -5), to(12, 3, -8);
  const auto traj = hover_to_hover_trajectory(from, to, 0.3, 14.0);
  expect_derivatives_match_finite_differences(*traj);
  expect_continuous_at_knots(*traj);
  for (double t : {0.0, 2.0, 3.999}) {
    EXPECT_LT((traj->sample(t).p_I[0] - from).norm(), 1e-12);
    EXPECT_LT(traj->sample(t).p_I[1].norm(), 1e-12);
  }
  for (double t : {8.0, 10.0, 14.0}) EXPECT_LT((traj->sample(t).p_I[0] - to).norm(), 1e-9) << t;
  const Eigen::Vector3d V = traj->sample(5.5).p_I[1];
  for (double t : {5.0, 6.0, 7.0}) {
    EXPECT_LT((traj->sample(t).p_I[1] - V).norm(), 1e-9) << "constant-velocity segment";
    EXPECT_LT(traj->sample(t).p_I[2].norm(), 1e-9);
  }
  EXPECT_NEAR(traj->duration_s(), 14.0, 1e-12);
}

TEST(Trajectory, FourPointHoverHoldsEachPointTenSecondsWhileBetaTurnsNinetyDegrees) {
  const auto traj = four_point_hover_trajectory(Eigen::Vector3d(0, 0, -5), 4.0, 5.0);
  expect_derivatives_match_finite_differences(*traj);
  expect_continuous_at_knots(*traj);
  for (int i = 0; i < 4; ++i) {
    const double start = 15.0 * i;  // 10 s hold + 5 s transition
    const Eigen::Vector3d p = traj->sample(start).p_I[0];
    for (double dt : {0.0, 3.0, 6.0, 9.99}) EXPECT_LT((traj->sample(start + dt).p_I[0] - p).norm(), 1e-9);
    EXPECT_NEAR(traj->sample(start + 10.0).beta_rad[0] - traj->sample(start).beta_rad[0], kPi / 2, 1e-9);
  }
  EXPECT_NEAR(traj->duration_s(), 4 * 10.0 + 3 * 5.0, 1e-12);
}

TEST(Trajectory, WaypointsJoinWithFourContinuousDerivatives) {
  const std::vector<Waypoint> points = {{Eigen::Vector3d(0, 0, -3), 0.0, 2.0, 3.0},
                                        {Eigen::Vector3d(5, -2, -6), 1.0, 0.0, 2.5},
                                        {Eigen::Vector3d(1, 1, -4), -0.5, 1.0, 1.0}};
  const auto traj = waypoint_trajectory(points);
  expect_derivatives_match_finite_differences(*traj);
  expect_continuous_at_knots(*traj);
  EXPECT_LT((traj->sample(5.0).p_I[0] - points[1].p_I_m).norm(), 1e-9);
  EXPECT_NEAR(traj->sample(5.0).beta_rad[0], 1.0, 1e-9);
}

TEST(Trajectory, BadWaypointsAreRejectedNamingTheField) {
  EXPECT_THROW(waypoint_trajectory({}), InputError);
  try {
    waypoint_trajectory({{Eigen::Vector3d::Zero(), 0.0, 1.0, -2.0}, {Eigen::Vector3d::Ones(), 0.0, 1.0, 1.0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waypoints[0].transition_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(waypoint_trajectory({{Eigen::Vector3d(std::nan(""), 0, 0), 0.0, 1.0, 1.0}}), InputError);
}


// Issue 13: with the degree-9 pieces solved on [0, T] unscaled, a 100 s segment's 10 x 10 system held
// entries from 1 to 100^9 and its end conditions were lost (the reference jumped back to the start).
// The end knot is the independent answer: a Hermite piece must reproduce it whatever its length.
TEST(Trajectory, LongHermiteSegmentsStillMeetTheirEndConditions) {
  Knot a = Knot::at_rest(Eigen::Vector3d(0, 0, -5), 0.2), b = Knot::at_rest(Eigen::Vector3d(10, 0, -5), 1.0);
  a.p_I[1] = Eigen::Vector3d(0.3, 0, 0);
  constexpr double kTolerance_m = 1e-9;  // a few hundred ulps of a 10 m distance
  for (double T_s : {1.0, 50.0, 100.0, 1000.0}) {
    const PiecewiseTrajectory traj("long", {hermite_segment(0.0, T_s, a, b)});
    const TrajectorySample start = traj.sample(0.0), end = traj.sample(T_s);
    EXPECT_LT((start.p_I[0] - a.p_I[0]).norm(), kTolerance_m) << "T = " << T_s;
    EXPECT_LT((start.p_I[1] - a.p_I[1]).norm(), kTolerance_m / T_s) << "T = " << T_s;
    EXPECT_LT((end.p_I[0] - b.p_I[0]).norm(), kTolerance_m) << "T = " << T_s;
    EXPECT_LT(end.p_I[1].norm(), kTolerance_m / T_s) << "T = " << T_s;
    EXPECT_NEAR(end.beta_rad[0], 1.0, 1e-9) << "T = " << T_s;
  }
  const auto hover = hover_to_hover_trajectory(Eigen::Vector3d(0, 0, -5), Eigen::Vector3d(10, 0, -5), 0.0, 100.0);
  expect_continuous_at_knots(*hover);
  EXPECT_LT((hover->sample(99.0).p_I[0] - Eigen::Vector3d(10, 0, -5)).norm(), 1e-9);
}

}  // namespace
}  // namespace aerobat::control
