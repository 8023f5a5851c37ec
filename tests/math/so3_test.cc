// The SO(3) maps of math/so3.h against answers that do not come from so3.h: the power series of the
// exponential and of the inverse right Jacobian, Eigen's own angle-axis conversions (a second
// implementation of Rodrigues' formula and of the logarithm), the closed form of the right Jacobian, and
// central differences. Series and Jacobians as in J. Sola, J. Deray and D. Atchuthan, "A micro Lie theory
// for state estimation in robotics", 2018 (docs/references.md, "SO(3) maps and their Jacobians").
#include <gtest/gtest.h>
#include <ceres/jet.h>  // math/scalar.h only declares ceres::Jet (its installed header needs no Ceres)

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "aerobat/math/so3.h"
#include "test_support.h"

namespace aerobat::math {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using testing::kPi;

constexpr double kEps = 2.220446049250313e-16;
/// Rounding of a handful of products and sums of O(1) numbers: a few ulps, with room for the series'
/// accumulation (the exponential series of a matrix of norm up to pi sums terms up to pi^3 / 6 ~ 5).
constexpr double kRounding = 64 * kEps;
/// Central differences with step kStep: truncation h^2 |f'''| / 6 ~ 1e-11 and cancellation eps / h ~ 1e-11
/// on O(1) maps; 100 sqrt(eps) as in manif and Sophus.
constexpr double kStep = 1e-5;
constexpr double kDifferenceTolerance = 100 * 1.4901161193847656e-08;

Matrix3d eigen_exp(const Vector3d& w) {
  const double theta = w.norm();
  if (theta == 0.0) return Matrix3d::Identity();
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

Vector3d eigen_log(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// exp(W) = sum W^k / k!, summed until the terms no longer change the sum (|W| <= pi: 40 terms are
/// far more than enough, pi^40 / 40! ~ 1e-28).
Matrix3d exp_series(const Vector3d& w) {
  const Matrix3d W = hat<double>(w);
  Matrix3d sum = Matrix3d::Identity(), term = Matrix3d::Identity();
  for (int k = 1; k < 40; ++k) {
    term = term * W / static_cast<double>(k);
    sum += term;
  }
  return sum;
}

/// J_r^{-1}(w) = sum_n B_n / n! (-W)^n with the Bernoulli numbers B_0 = 1, B_1 = -1/2, B_2 = 1/6, B_4 = -1/30,
/// B_6 = 1/42, B_8 = -1/30, B_10 = 5/66, B_12 = -691/2730, B_14 = 7/6, B_16 = -3617/510, B_18 = 43867/798,
/// B_20 = -174611/330 (odd ones beyond B_1 vanish). The series converges for |w| < 2 pi; at |w| = 1 the
/// first omitted term, B_22 / 22! ~ 5e-16, is below rounding, at |w| = 2 it is ~ 2e-9.
Matrix3d inverse_right_jacobian_series(const Vector3d& w) {
  constexpr double kBernoulli[21] = {1.0, -0.5, 1.0 / 6, 0, -1.0 / 30, 0, 1.0 / 42, 0, -1.0 / 30, 0, 5.0 / 66, 0,
                                     -691.0 / 2730, 0, 7.0 / 6, 0, -3617.0 / 510, 0, 43867.0 / 798, 0, -174611.0 / 330};
  const Matrix3d minus_W = -hat<double>(w);
  Matrix3d sum = Matrix3d::Zero(), power = Matrix3d::Identity();
  double factorial = 1.0;
  for (int n = 0; n <= 20; ++n) {
    if (n > 0) {
      power = power * minus_W;
      factorial *= n;
    }
    sum += kBernoulli[n] / factorial * power;
  }
  return sum;
}

/// The right Jacobian in closed form, J_r(w) = I - (1 - cos t) / t^2 W + (t - sin t) / t^3 W^2 (Sola et al.,
/// docs/references.md, "SO(3) maps and their Jacobians"), evaluated in long double so that its
/// cancellations stay below double rounding for t >= 1e-2.
Matrix3d right_jacobian_closed_form(const Vector3d& w) {
  const long double t = static_cast<long double>(w.norm());
  const double a = static_cast<double>((1.0L - std::cos(t)) / (t * t));
  const double b = static_cast<double>((t - std::sin(t)) / (t * t * t));
  const Matrix3d W = hat<double>(w);
  return Matrix3d::Identity() - a * W + b * W * W;
}

Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
}

double max_abs(const Matrix3d& m) { return m.cwiseAbs().maxCoeff(); }

/// How well log_so3 can recover a rotation vector of angle theta. The angle is rounding. The axis comes
/// from vee(R) = sin(theta) axis, whose relative error is eps / sin(theta) (the map's conditioning, not
/// hidden), until sin(theta) < 1e-6, where it comes from the symmetric part of R, accurate to rounding.
double log_tolerance(double theta) {
  const double s = std::sin(theta);
  return kRounding * (1.0 + (s >= 1e-6 ? theta / s : 1.0));
}

TEST(So3, HatTurnsACrossProductIntoAMatrixProductAndVeeUndoesIt) {
  std::mt19937_64 rng(14);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d a(normal(rng), normal(rng), normal(rng)), b(normal(rng), normal(rng), normal(rng));
    EXPECT_LT((hat<double>(a) * b - a.cross(b)).norm(), kRounding * (1 + a.norm() * b.norm()));
    EXPECT_EQ(vee<double>(hat<double>(a)), a);
    EXPECT_EQ(hat<double>(a).transpose(), -hat<double>(a));
  }
}

TEST(So3, VeeOfAnyMatrixIsTheVeeOfItsSkewPart) {
  // vee((M - M^T) / 2): for M = hat(a) + S with S symmetric the answer is a whatever S is.
  const Vector3d a(0.3, -1.2, 2.5);
  Matrix3d S;
  S << 4, 1, -2, 1, 5, 7, -2, 7, -3;
  EXPECT_LT((vee<double>(Matrix3d(hat<double>(a) + S)) - a).norm(), kRounding);
}

TEST(So3, ExponentialEqualsItsPowerSeriesAndEigensAngleAxisAtEveryAngleUpToPi) {
  std::mt19937_64 rng(1);
  // Angles through both branches (series below 1e-4 rad) and up to pi.
  for (double theta : {0.0, 1e-12, 1e-8, 5e-5, 9.999e-5, 1.0001e-4, 1e-3, 0.1, 1.0, 2.0, 3.0, kPi - 1e-4, kPi - 1e-9, kPi}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vector3d w = theta * random_unit(rng);
      const Matrix3d R = exp_so3<double>(w);
      EXPECT_LT(max_abs(R - exp_series(w)), kRounding) << "theta = " << theta;
      EXPECT_LT(max_abs(R - eigen_exp(w)), kRounding) << "theta = " << theta;
      EXPECT_LT(max_abs(R.transpose() * R - Matrix3d::Identity()), kRounding) << "theta = " << theta;
      EXPECT_NEAR(R.determinant(), 1.0, kRounding) << "theta = " << theta;
    }
  }
}

TEST(So3, LogarithmInvertsTheExponentialBelowPiAndEqualsEigensAngleAxis) {
  std::mt19937_64 rng(2);
  // log(exp(w)) = w for |w| < pi, on the series branch (below 1e-3 rad), the vee branch and the
  // half-turn branch (sin(theta) < 1e-6).
  for (double theta : {1e-12, 1e-9, 1e-6, 5e-4, 9.99e-4, 1.001e-3, 1e-2, 0.5, 1.5, 2.5, 3.0, kPi - 1e-2, kPi - 1e-4,
                       kPi - 2e-6, kPi - 1e-9}) {
    const double tolerance = log_tolerance(theta);
    for (int trial = 0; trial < 5; ++trial) {
      const Vector3d w = theta * random_unit(rng);
      const Matrix3d R = eigen_exp(w);
      const Vector3d psi = log_so3<double>(R);
      EXPECT_LT((psi - w).norm(), tolerance * std::max(1.0, theta)) << "theta = " << theta;
      EXPECT_LT((psi - eigen_log(R)).norm(), tolerance * std::max(1.0, theta)) << "theta = " << theta;
    }
  }
}

TEST(So3, ExponentialOfTheLogarithmGivesBackTheRotationNearZeroAndNearPi) {
  std::mt19937_64 rng(3);
  // Exactly pi included: Eigen's half turn about a random axis carries sin(pi) ~ 1e-16 of rounding in its
  // skew part, from which no axis can be read (before issue 14, log_so3 returned a wrong axis there, with
  // |exp(log R) - R| ~ 0.7, and NaN for an exact half turn about a coordinate axis).
  for (double theta : {0.0, 1e-10, 1e-7, 9.99e-4, 1.001e-3, 1.0, 3.0, kPi - 1e-4, kPi - 2e-6, kPi - 1e-9, kPi}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Matrix3d R = eigen_exp(theta * random_unit(rng));
      const Vector3d psi = log_so3<double>(R);
      EXPECT_LE(psi.norm(), kPi + kRounding) << "theta = " << theta;
      EXPECT_LT(max_abs(exp_so3<double>(psi) - R), log_tolerance(theta)) << "theta = " << theta;
    }
  }
}

TEST(So3, LogarithmOfAHalfTurnAboutACoordinateAxisIsPiAboutThatAxis) {
  // A half turn about axis n is R = 2 n n^T - I exactly (Rodrigues at theta = pi), with vee(R) = 0: the
  // angle must come out as pi and the axis from the symmetric part, n n^T = (R + I) / 2 (up to sign).
  for (const Vector3d& n : {Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1), Vector3d(0.6, 0.8, 0),
                            Vector3d(0, -0.6, 0.8)}) {
    const Matrix3d R = 2.0 * n * n.transpose() - Matrix3d::Identity();
    const Vector3d psi = log_so3<double>(R);
    ASSERT_TRUE(psi.allFinite()) << "axis " << n.transpose();
    EXPECT_NEAR(psi.norm(), kPi, kRounding) << "axis " << n.transpose();
    EXPECT_NEAR(std::abs(psi.normalized().dot(n)), 1.0, kRounding) << "axis " << n.transpose();
    EXPECT_LT(max_abs(exp_so3<double>(psi) - R), kRounding) << "axis " << n.transpose();
  }
}

TEST(So3, InverseRightJacobianEqualsItsBernoulliSeriesOnBothBranches) {
  std::mt19937_64 rng(4);
  // The series is truncated after B_20: below |w| = 1 it is exact to rounding.
  for (double theta : {0.0, 1e-9, 1e-5, 9.99e-4, 1.001e-3, 1e-2, 0.3, 1.0}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vector3d w = theta * random_unit(rng);
      // The closed form's 1/t^2 - (1 + cos t) / (2 t sin t) cancels: its error is ~ eps / t^2 relative
      // to k = 1/12, multiplied by |W^2| = t^2 in the matrix, so ~ eps absolute on every branch.
      EXPECT_LT(max_abs(inverse_right_jacobian<double>(w) - inverse_right_jacobian_series(w)), kRounding)
          << "theta = " << theta;
    }
  }
}

TEST(So3, InverseRightJacobianInvertsTheRightJacobianUpToNearPi) {
  std::mt19937_64 rng(5);
  for (double theta : {1e-2, 0.5, 1.0, 2.0, 3.0, kPi - 1e-2}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Vector3d w = theta * random_unit(rng);
      // J_r^{-1} has a 1 / sin(t) entry: its size, and so the product's rounding, grows as 1 / (pi - t).
      const double tolerance = kRounding / std::sin(theta) * 10;
      EXPECT_LT(max_abs(inverse_right_jacobian<double>(w) * right_jacobian_closed_form(w) - Matrix3d::Identity()),
                tolerance)
          << "theta = " << theta;
    }
  }
}

TEST(So3, InverseRightJacobianIsTheDerivativeOfTheLogarithmUnderARightPerturbation) {
  // log(exp(w) exp(d)) = w + J_r^{-1}(w) d + O(d^2): column k of J_r^{-1}(w) by central differences of
  // Eigen's log along d = +-h e_k. This is the kinematics the controller uses, psi' = J_r^{-1}(psi) e_w for
  // R_d^T R = exp(psi) moving by (R_d^T R)' = (R_d^T R) hat(e_w) (docs/control.md, section 4).
  std::mt19937_64 rng(6);
  for (double theta : {1e-4, 1e-2, 0.7, 1.5, 2.5, 3.0}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Vector3d w = theta * random_unit(rng);
      Matrix3d numeric;
      for (int k = 0; k < 3; ++k) {
        const Vector3d d = kStep * Vector3d::Unit(k);
        numeric.col(k) = (eigen_log(eigen_exp(w) * eigen_exp(d)) - eigen_log(eigen_exp(w) * eigen_exp(-d))) / (2 * kStep);
      }
      EXPECT_LT(max_abs(inverse_right_jacobian<double>(w) - numeric), kDifferenceTolerance) << "theta = " << theta;
      // And the left one, log(exp(d) exp(w)) = w + J_l^{-1}(w) d, is J_r^{-1}(-w): a different matrix
      // (they differ by hat(w)), so this test tells right from left.
      Matrix3d numeric_left;
      for (int k = 0; k < 3; ++k) {
        const Vector3d d = kStep * Vector3d::Unit(k);
        numeric_left.col(k) =
            (eigen_log(eigen_exp(d) * eigen_exp(w)) - eigen_log(eigen_exp(-d) * eigen_exp(w))) / (2 * kStep);
      }
      EXPECT_LT(max_abs(inverse_right_jacobian<double>(Vector3d(-w)) - numeric_left), kDifferenceTolerance);
      if (theta > 0.1) {
        EXPECT_GT(max_abs(numeric - numeric_left), 0.1 * theta);
      }
    }
  }
}

TEST(So3, TheRotationVectorIsALeftEigenvectorOfTheInverseRightJacobian) {
  // psi^T J_r^{-1}(psi) = psi^T because psi^T hat(psi) = 0: what makes d/dt |psi|^2 / 2 = psi . e_w
  // (docs/control.md, section 4).
  std::mt19937_64 rng(7);
  for (double theta : {1e-6, 1e-3, 0.5, 2.0, 3.1}) {
    const Vector3d w = theta * random_unit(rng);
    EXPECT_LT((w.transpose() * inverse_right_jacobian<double>(w) - w.transpose()).norm(),
              kRounding * theta / std::sin(theta) * 10)
        << "theta = " << theta;
  }
}

TEST(So3, LogarithmDifferentiatedByJetsEqualsTheInverseRightJacobianTimesTheRate) {
  // The controller differentiates psi = log(R_d^T R) with first-order Jets. Along R(t) = R0 exp(t hat(w))
  // the rate of log R is J_r^{-1}(log R0) w at t = 0: compare the Jet's derivative with that product.
  using J1 = ceres::Jet<double, 1>;
  std::mt19937_64 rng(8);
  for (double theta : {5e-4, 0.2, 1.0, 2.5}) {
    const Vector3d psi0 = theta * random_unit(rng), w(0.3, -0.7, 0.4);
    const Matrix3d R0 = eigen_exp(psi0), R0_dot = R0 * hat<double>(w);
    Mat3<J1> RJ;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        RJ(i, j) = J1(R0(i, j), 0);
        RJ(i, j).v[0] = R0_dot(i, j);
      }
    }
    const Vec3<J1> psiJ = log_so3<J1>(RJ);
    const Vector3d expected = right_jacobian_closed_form(psi0).inverse() * w;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(psiJ[i].a, psi0[i], kRounding * 10) << "theta = " << theta;
      EXPECT_NEAR(psiJ[i].v[0], expected[i], 1e-9) << "theta = " << theta;
    }
  }
}

}  // namespace
}  // namespace aerobat::math
