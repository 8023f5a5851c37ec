// Second-order univariate Taylor arithmetic: a scalar carrying x(t), x'(t), x''(t). Evaluating any
// function on it yields the function's first and second time derivatives along the given path
// (the chain rule to second order). Used for the look-up rules' derivatives (omega_d, omega_d').
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aerobat::math {

struct Taylor2 {
  double v = 0.0, d1 = 0.0, d2 = 0.0;
  Taylor2() = default;
  Taylor2(double value) : v(value) {}  // NOLINT: constants convert implicitly
  Taylor2(double value, double first, double second) : v(value), d1(first), d2(second) {}

  Taylor2& operator+=(const Taylor2& b) { return *this = *this + b; }
  Taylor2& operator-=(const Taylor2& b) { return *this = *this - b; }
  Taylor2& operator*=(const Taylor2& b) { return *this = *this * b; }
  Taylor2& operator/=(const Taylor2& b) { return *this = *this / b; }

  friend Taylor2 operator+(const Taylor2& a, const Taylor2& b) { return {a.v + b.v, a.d1 + b.d1, a.d2 + b.d2}; }
  friend Taylor2 operator-(const Taylor2& a, const Taylor2& b) { return {a.v - b.v, a.d1 - b.d1, a.d2 - b.d2}; }
  friend Taylor2 operator-(const Taylor2& a) { return {-a.v, -a.d1, -a.d2}; }
  friend Taylor2 operator*(const Taylor2& a, const Taylor2& b) {
    return {a.v * b.v, a.d1 * b.v + a.v * b.d1, a.d2 * b.v + 2.0 * a.d1 * b.d1 + a.v * b.d2};
  }
  friend Taylor2 operator/(const Taylor2& a, const Taylor2& b) {
    const double q = a.v / b.v;
    const double q1 = (a.d1 - q * b.d1) / b.v;
    const double q2 = (a.d2 - 2.0 * q1 * b.d1 - q * b.d2) / b.v;
    return {q, q1, q2};
  }
  friend bool operator<(const Taylor2& a, const Taylor2& b) { return a.v < b.v; }
  friend bool operator>(const Taylor2& a, const Taylor2& b) { return a.v > b.v; }
};

/// f(x) with f, f', f'' at x.v.
inline Taylor2 chain(const Taylor2& x, double f, double df, double ddf) {
  return {f, df * x.d1, ddf * x.d1 * x.d1 + df * x.d2};
}
inline Taylor2 sqrt(const Taylor2& x) {
  const double s = std::sqrt(x.v);
  return chain(x, s, 0.5 / s, -0.25 / (s * x.v));
}
inline Taylor2 sin(const Taylor2& x) { return chain(x, std::sin(x.v), std::cos(x.v), -std::sin(x.v)); }
inline Taylor2 cos(const Taylor2& x) { return chain(x, std::cos(x.v), -std::sin(x.v), -std::cos(x.v)); }
inline Taylor2 atan2(const Taylor2& y, const Taylor2& x) {
  // theta = atan2(y, x): theta' = (x y' - y x') / r^2, differentiated once more.
  const double r2 = x.v * x.v + y.v * y.v;
  const double n1 = x.v * y.d1 - y.v * x.d1;
  const double t1 = n1 / r2;
  const double n2 = x.v * y.d2 - y.v * x.d2;  // derivative of n1 (the x' y' terms cancel)
  const double r2_1 = 2.0 * (x.v * x.d1 + y.v * y.d1);
  return {std::atan2(y.v, x.v), t1, (n2 - t1 * r2_1) / r2};
}
inline double value_of(const Taylor2& x) { return x.v; }

}  // namespace aerobat::math

namespace Eigen {
template <>
struct NumTraits<aerobat::math::Taylor2> : GenericNumTraits<aerobat::math::Taylor2> {
  using Real = aerobat::math::Taylor2;
  using NonInteger = aerobat::math::Taylor2;
  using Nested = aerobat::math::Taylor2;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 3, AddCost = 3, MulCost = 9 };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<aerobat::math::Taylor2, double, BinaryOp> {
  using ReturnType = aerobat::math::Taylor2;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, aerobat::math::Taylor2, BinaryOp> {
  using ReturnType = aerobat::math::Taylor2;
};
}  // namespace Eigen
