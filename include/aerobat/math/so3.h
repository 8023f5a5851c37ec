// The math leaf's SO(3) (docs/architecture.md: math/ includes nothing of the library): hat/vee, the
// exponential and its Rodrigues coefficients, the logarithm with small-angle branches, and the inverse
// right Jacobian, templated on the scalar (double, ceres::Jet, math::Taylor2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "aerobat/math/scalar.h"

namespace aerobat::math {

template <typename S>
Mat3<S> hat(const Vec3<S>& w) {
  Mat3<S> m;
  m << S(0), -w.z(), w.y(), w.z(), S(0), -w.x(), -w.y(), w.x(), S(0);
  return m;
}

/// vee of the skew part (M - M^T) / 2.
template <typename S>
Vec3<S> vee(const Mat3<S>& m) {
  return Vec3<S>(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1)) * S(0.5);
}

/// Below this squared angle [rad^2] (an angle of 1e-4 rad) the Rodrigues coefficients come from their
/// Taylor series: the truncation error is below theta^6 / 5040 ~ 2e-28, and the closed forms' cancellation
/// in 1 - cos(theta) would cost digits.
constexpr double kRodriguesSeriesBelowTheta2 = 1e-8;

/// log_so3 takes asin(s) / s from its series below this sin^2(theta) near theta = 0 (the series'
/// truncation, 5 s^6 / 112, stays below 1e-19 relative there) ...
constexpr double kLogSeriesBelowSin2 = 1e-6;
/// ... and the axis from the symmetric part below this sin^2(theta) near theta = pi, where vee(R) has
/// lost the axis to cancellation.
constexpr double kLogNearPiBelowSin2 = 1e-12;
/// inverse_right_jacobian takes its coefficient from the series below this theta^2 [rad^2] (truncation
/// below theta^4 / 30240 ~ 3e-17).
constexpr double kInverseJacobianSeriesBelowTheta2 = 1e-6;

/// The coefficients of exp(hat(w)) = I + a hat(w) + b hat(w)^2 at theta^2 = |w|^2:
/// a = sin(theta) / theta, b = (1 - cos(theta)) / theta^2.
template <typename S>
struct RodriguesCoefficients {
  S a, b;
};

template <typename S>
RodriguesCoefficients<S> rodrigues_coefficients(const S& theta2) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (value_of(theta2) < kRodriguesSeriesBelowTheta2) {
    return {S(1) - theta2 / S(6) + theta2 * theta2 / S(120), S(0.5) - theta2 / S(24) + theta2 * theta2 / S(720)};
  }
  const S theta = sqrt(theta2);
  return {sin(theta) / theta, (S(1) - cos(theta)) / theta2};
}

/// exp(hat(w)) (Rodrigues).
template <typename S>
Mat3<S> exp_so3(const Vec3<S>& w) {
  const RodriguesCoefficients<S> c = rodrigues_coefficients(S(w.squaredNorm()));
  const Mat3<S> W = hat(w);
  return Mat3<S>::Identity() + c.a * W + c.b * W * W;
}

/// log of a rotation as a rotation vector (angle <= pi), with series below 1e-3 rad. The angle comes
/// from atan2(|sin|, cos). The axis comes from vee(R) = sin(theta) axis, whose relative error is
/// eps / sin(theta); within sin(theta) < 1e-6 of a half turn (and at theta = pi, where vee(R) = 0) it comes
/// from the symmetric part instead. At theta = pi the sign of the axis is arbitrary.
template <typename S>
Vec3<S> log_so3(const Mat3<S>& R) {
  using std::atan2;
  using std::sqrt;
  const Vec3<S> v = vee(R);  // sin(theta) * axis
  const S s2 = v.squaredNorm();
  const S c = (R.trace() - S(1)) * S(0.5);
  if (value_of(s2) < kLogSeriesBelowSin2 && value_of(c) > 0.0) {
    return v * (S(1) + s2 / S(6) + S(3) * s2 * s2 / S(40));  // asin(s) / s
  }
  if (value_of(s2) < kLogNearPiBelowSin2 && value_of(c) < 0.0) {
    // (R + R^T) / 2 - cos(theta) I = (1 - cos(theta)) n n^T: n from its column with the largest diagonal
    // entry (1 - cos(theta) is near 2 here), with the sign of vee(R).
    const Mat3<S> B = (R + R.transpose()) * S(0.5) - c * Mat3<S>::Identity();
    int i = 0;
    for (int j = 1; j < 3; ++j) {
      if (value_of(B(j, j)) > value_of(B(i, i))) i = j;
    }
    Vec3<S> n = B.col(i) / sqrt(B(i, i) * (S(1) - c));
    if (value_of(n.dot(v)) < 0.0) n = -n;
    return n * atan2(sqrt(s2), c);
  }
  const S s = sqrt(s2);
  return v * (atan2(s, c) / s);
}

/// J_r^{-1}(psi): d psi / dt = J_r^{-1}(psi) e_w when R_d^T R = exp(hat(psi)) and e_w is the relative
/// body rate. psi^T J_r^{-1}(psi) = psi^T, which the controller's Lyapunov function relies on.
template <typename S>
Mat3<S> inverse_right_jacobian(const Vec3<S>& psi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S theta2 = psi.squaredNorm();
  S k;
  if (value_of(theta2) < kInverseJacobianSeriesBelowTheta2) {
    k = S(1) / S(12) + theta2 / S(720);
  } else {
    const S theta = sqrt(theta2);
    k = S(1) / theta2 - (S(1) + cos(theta)) / (S(2) * theta * sin(theta));
  }
  const Mat3<S> P = hat(psi);
  return Mat3<S>::Identity() + S(0.5) * P + k * P * P;
}

}  // namespace aerobat::math
