// The math leaf's scalar vocabulary (docs/architecture.md: math/ includes nothing of the library): the
// fixed-size vector and matrix of any scalar (double, ceres::Jet, math::Taylor2), the plain value of
// such a scalar, and the constants that more than one stage needs.
#pragma once

#include <Eigen/Core>

// Declared, not included: value_of below must see ceres::Jet when the templates that call it are
// defined (a Jet's only associated namespace is ceres, so a later overload would not be found), but an
// installed header must not need Ceres, which the library links privately (docs/install.md, "The
// public headers"). A translation unit that differentiates with Jets includes <ceres/jet.h> itself;
// this matches Ceres's own ceres/jet_fwd.h.
namespace ceres {
template <typename T, int N>
struct Jet;
}  // namespace ceres

namespace aerobat::math {

/// pi and its multiples (exact in binary: doubling and halving do not round) and the degree.
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kHalfPi = 0.5 * kPi;
constexpr double kDegreesPerRadian = 180.0 / kPi;
constexpr double kRadiansPerDegree = kPi / 180.0;

template <typename S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

/// The plain value of a scalar, through any nesting of Jets (math::Taylor2 has its own, taylor.h).
inline double value_of(double x) { return x; }
template <typename T, int N>
double value_of(const ceres::Jet<T, N>& x) {
  return value_of(x.a);
}

}  // namespace aerobat::math
