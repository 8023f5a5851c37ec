// The CARE solver (math/riccati.h): closed forms, random systems, and the failures it must report.
#include "aerobat/math/riccati.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace aerobat::math {
namespace {

/// Agreement with a closed form: the solver's own acceptance (kRiccatiResidualTolerance) bounds the
/// residual relative to the equation's terms; for these O(1) systems P is then right to about that
/// relative size times the conditioning, below 1e-10.
constexpr double kClosedFormTolerance = 1e-10;

Eigen::MatrixXd scalar(double x) { return Eigen::MatrixXd::Constant(1, 1, x); }

TEST(Riccati, ScalarCaseEqualsItsClosedForm) {
  // x' = a x + b u, cost q x^2 + r u^2: 2 a p - b^2 p^2 / r + q = 0, whose positive root is
  //   p = r (a + sqrt(a^2 + b^2 q / r)) / b^2,   k = b p / r,   a - b k = -sqrt(a^2 + b^2 q / r).
  for (const double a : {-2.0, 0.0, 0.5, 3.0}) {
    const double b = 1.5, q = 2.0, r = 0.3;
    const RiccatiSolution s = solve_care(scalar(a), scalar(b), scalar(q), scalar(r));
    ASSERT_TRUE(s.converged()) << to_string(s.status);
    const double root = std::sqrt(a * a + b * b * q / r);
    const double p = r * (a + root) / (b * b);
    EXPECT_NEAR(s.P(0, 0), p, kClosedFormTolerance * p) << "a = " << a;
    EXPECT_NEAR(s.spectral_abscissa, -root, kClosedFormTolerance * root) << "a = " << a;
  }
}

TEST(Riccati, DoubleIntegratorEqualsItsClosedForm) {
  // A = [0 1; 0 0], B = [0; 1], Q = diag(q1, q2), R = r, P = [p1 p2; p2 p3]. The CARE's entries:
  //   (1,1): q1 - p2^2 / r = 0              -> p2 = sqrt(q1 r)
  //   (2,2): 2 p2 + q2 - p3^2 / r = 0       -> p3 = sqrt(r (q2 + 2 p2))
  //   (1,2): p1 - p2 p3 / r = 0             -> p1 = p2 p3 / r = sqrt(q1 (q2 + 2 sqrt(q1 r)))
  // (the positive roots: P > 0 and the closed loop s^2 + (p3 / r) s + p2 / r Hurwitz), so
  //   K = B^T P / r = [sqrt(q1 / r), sqrt((q2 + 2 sqrt(q1 r)) / r)].
  const double q1 = 2.0, q2 = 3.0, r = 0.5;
  Eigen::MatrixXd A(2, 2), B(2, 1), Q = Eigen::MatrixXd::Zero(2, 2);
  A << 0, 1, 0, 0;
  B << 0, 1;
  Q.diagonal() << q1, q2;
  const RiccatiSolution s = solve_care(A, B, Q, scalar(r));
  ASSERT_TRUE(s.converged()) << to_string(s.status);
  const double p2 = std::sqrt(q1 * r), p3 = std::sqrt(r * (q2 + 2.0 * p2)), p1 = p2 * p3 / r;
  EXPECT_NEAR(s.P(0, 0), p1, kClosedFormTolerance * p1);
  EXPECT_NEAR(s.P(0, 1), p2, kClosedFormTolerance * p2);
  EXPECT_NEAR(s.P(1, 0), p2, kClosedFormTolerance * p2);
  EXPECT_NEAR(s.P(1, 1), p3, kClosedFormTolerance * p3);
}

TEST(Riccati, RandomStabilisableSystemsLeaveAResidualBelowToleranceAndAHurwitzClosedLoop) {
  // Gaussian A (unstable modes included), B (generically controllable), Q = M M^T (full rank, so every
  // mode is seen) and R = S S^T + I: each has a unique stabilising solution.
  std::mt19937_64 rng(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto random = [&](Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = normal(rng);
    return m;
  };
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Index n = trial % 2 == 0 ? 12 : 14, m = 4;
    const Eigen::MatrixXd A = random(n, n), B = random(n, m), M = random(n, n), S = random(m, m);
    const Eigen::MatrixXd Q = M * M.transpose(), R = S * S.transpose() + Eigen::MatrixXd::Identity(m, m);
    const RiccatiSolution s = solve_care(A, B, Q, R);
    ASSERT_TRUE(s.converged()) << "trial " << trial << ": " << to_string(s.status);
    // The residual recomputed here, not taken from the solver.
    const Eigen::MatrixXd G = B * R.llt().solve(B.transpose());
    const Eigen::MatrixXd res = A.transpose() * s.P + s.P * A - s.P * G * s.P + Q;
    const double scale = Q.norm() + 2.0 * (A.transpose() * s.P).norm() + (s.P * G * s.P).norm();
    EXPECT_LT(res.norm() / scale, kRiccatiResidualTolerance) << "trial " << trial;
    EXPECT_LT((s.P - s.P.transpose()).norm(), kClosedFormTolerance * s.P.norm()) << "P symmetric";
    EXPECT_GT(s.P.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0) << "P positive definite";
    EXPECT_LT((A - G * s.P).eigenvalues().real().maxCoeff(), 0.0) << "A - B K Hurwitz, trial " << trial;
  }
}

TEST(Lyapunov, RecoversAKnownSolutionOfRandomHurwitzSystemsWithComplexEigenvalues) {
  // X0 symmetric, C = -(A^T X0 + X0 A) with A Hurwitz (a random matrix shifted left of its spectral
  // abscissa; random matrices have complex pairs, which the complex Schur form must carry): the solver
  // returns X0 to rounding times the operator's condition, far below kLyapunovTolerance.
  constexpr double kLyapunovTolerance = 1e-10;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (const int n : {1, 2, 5, 14}) {
    Eigen::MatrixXd A(n, n), X0(n, n);
    for (int i = 0; i < n * n; ++i) A.data()[i] = normal(rng);
    for (int i = 0; i < n * n; ++i) X0.data()[i] = normal(rng);
    X0 = 0.5 * (X0 + X0.transpose()).eval();
    const double abscissa = A.eigenvalues().real().maxCoeff();
    A -= (abscissa + 0.5) * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd C = -(A.transpose() * X0 + X0 * A);
    const Eigen::MatrixXd X = detail::solve_lyapunov(A, C);
    EXPECT_LT((X - X0).norm(), kLyapunovTolerance * X0.norm()) << "n = " << n;
  }
}

TEST(Riccati, ReportsAnUnstabilisableSystemInsteadOfReturningAnotherRoot) {
  // x1' = x1 with no input reaching it: no feedback stabilises it, so no stabilising P exists.
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  const RiccatiSolution s = solve_care(A, B, Eigen::MatrixXd::Identity(2, 2), scalar(1.0));
  EXPECT_FALSE(s.converged());
  EXPECT_EQ(s.status, RiccatiStatus::kNoStabilisingSolution) << to_string(s.status);
}

TEST(Riccati, ReportsAHamiltonianEigenvalueOnTheImaginaryAxis) {
  // x' = u with Q = 0: the only solution is P = 0, leaving the closed loop x' = 0 (not stabilising),
  // and H = [0 -1; 0 0] is singular: the sign iteration cannot start.
  const RiccatiSolution s = solve_care(scalar(0.0), scalar(1.0), scalar(0.0), scalar(1.0));
  EXPECT_FALSE(s.converged());
  EXPECT_NE(s.status, RiccatiStatus::kInvalidInput) << to_string(s.status);
}

TEST(Riccati, RefusesAnRThatIsNotPositiveDefinite) {
  EXPECT_EQ(solve_care(scalar(1.0), scalar(1.0), scalar(1.0), scalar(0.0)).status, RiccatiStatus::kInvalidInput);
  EXPECT_EQ(solve_care(scalar(1.0), scalar(1.0), scalar(1.0), scalar(-1.0)).status, RiccatiStatus::kInvalidInput);
}

}  // namespace
}  // namespace aerobat::math
