// Second-order Taylor arithmetic (math/taylor.h) against derivatives worked out by hand and against
// central differences of the same expression evaluated in plain doubles along the path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "aerobat/math/taylor.h"

namespace aerobat::math {
namespace {

/// Hand derivatives evaluated in double: a few roundings of O(1) terms.
constexpr double kExact = 1e-13;
/// Central differences: the first derivative at step 1e-5, error h^2 f''' / 6 + eps / h ~ 1e-10 for
/// |f'''| up to ~50; the second at step 1e-4, error h^2 f'''' / 12 + 4 eps / h^2 ~ 1e-7.
constexpr double kFirstStep = 1e-5;
constexpr double kSecondStep = 1e-4;
constexpr double kFirstDifference = 1e-8;
constexpr double kSecondDifference = 1e-6;

/// Paths x(t) = 1.3 + 0.4 t + 0.25 t^2 (x' = 0.4 + 0.5 t, x'' = 0.5) and y(t) = 0.7 - 0.9 t + 0.6 t^3.
double x_of(double t) { return 1.3 + 0.4 * t + 0.25 * t * t; }
double y_of(double t) { return 0.7 - 0.9 * t + 0.6 * t * t * t; }
Taylor2 x_at(double t) { return {x_of(t), 0.4 + 0.5 * t, 0.5}; }
Taylor2 y_at(double t) { return {y_of(t), -0.9 + 1.8 * t * t, 3.6 * t}; }

/// f(x(t), y(t)) evaluated in Taylor2 must carry the central differences of the same f in double.
void expect_matches_differences(const std::function<Taylor2(const Taylor2&, const Taylor2&)>& f_taylor,
                                const std::function<double(double, double)>& f_double, double t, const char* what) {
  const Taylor2 r = f_taylor(x_at(t), y_at(t));
  const double f0 = f_double(x_of(t), y_of(t));
  auto f = [&](double dt) { return f_double(x_of(t + dt), y_of(t + dt)); };
  EXPECT_NEAR(r.v, f0, kExact * (1 + std::abs(f0))) << what;
  EXPECT_NEAR(r.d1, (f(kFirstStep) - f(-kFirstStep)) / (2 * kFirstStep), kFirstDifference * (1 + std::abs(r.d1))) << what;
  EXPECT_NEAR(r.d2, (f(kSecondStep) - 2 * f0 + f(-kSecondStep)) / (kSecondStep * kSecondStep),
              kSecondDifference * (1 + std::abs(r.d2)))
      << what;
}

TEST(Taylor2, ProductFollowsLeibnizRuleToSecondOrder) {
  // (xy)' = x'y + xy', (xy)'' = x''y + 2x'y' + xy''. At t = 0: x = 1.3, 0.4, 0.5; y = 0.7, -0.9, 0:
  // v = 0.91, d1 = 0.4 * 0.7 + 1.3 * (-0.9) = -0.89, d2 = 0.5 * 0.7 + 2 * 0.4 * (-0.9) + 0 = -0.37.
  const Taylor2 p = x_at(0.0) * y_at(0.0);
  EXPECT_NEAR(p.v, 0.91, kExact);
  EXPECT_NEAR(p.d1, -0.89, kExact);
  EXPECT_NEAR(p.d2, -0.37, kExact);
}

TEST(Taylor2, QuotientHasTheHandDerivatives) {
  // q = x / y at t = 0: q = 1.3 / 0.7; q' = (x' y - x y') / y^2 = (0.28 + 1.17) / 0.49 = 1.45 / 0.49;
  // q'' from (q y)'' = x'': q'' = (x'' - 2 q' y' - q y'') / y = (0.5 + 2 (1.45/0.49) 0.9 - 0) / 0.7.
  const Taylor2 q = x_at(0.0) / y_at(0.0);
  EXPECT_NEAR(q.v, 1.3 / 0.7, kExact);
  EXPECT_NEAR(q.d1, 1.45 / 0.49, kExact);
  EXPECT_NEAR(q.d2, (0.5 + 2 * (1.45 / 0.49) * 0.9) / 0.7, kExact);
}

TEST(Taylor2, SquareRootHasTheHandDerivatives) {
  // s = sqrt(x): s' = x' / (2 s), s'' = x'' / (2 s) - x'^2 / (4 x s). At t = 0, x = 1.3, x' = 0.4, x'' = 0.5.
  const double s = std::sqrt(1.3);
  const Taylor2 r = sqrt(x_at(0.0));
  EXPECT_NEAR(r.v, s, kExact);
  EXPECT_NEAR(r.d1, 0.4 / (2 * s), kExact);
  EXPECT_NEAR(r.d2, 0.5 / (2 * s) - 0.16 / (4 * 1.3 * s), kExact);
}

TEST(Taylor2, SineCosineAndAtan2HaveTheHandDerivatives) {
  // sin(x)'' = cos(x) x'' - sin(x) x'^2; cos(x)'' = -sin(x) x'' - cos(x) x'^2.
  const Taylor2 x = x_at(0.0);
  EXPECT_NEAR(sin(x).d1, std::cos(1.3) * 0.4, kExact);
  EXPECT_NEAR(sin(x).d2, std::cos(1.3) * 0.5 - std::sin(1.3) * 0.16, kExact);
  EXPECT_NEAR(cos(x).d1, -std::sin(1.3) * 0.4, kExact);
  EXPECT_NEAR(cos(x).d2, -std::sin(1.3) * 0.5 - std::cos(1.3) * 0.16, kExact);
  // atan2 of the point (cos u, sin u) * r(t) is u for any positive radius: with u = x(t) and r = 2 + t,
  // atan2(r sin x, r cos x) = x, so its derivatives are x' = 0.4 and x'' = 0.5 at t = 0.
  const Taylor2 r(2.0, 1.0, 0.0);
  const Taylor2 angle = atan2(r * sin(x), r * cos(x));
  EXPECT_NEAR(angle.v, 1.3, kExact);
  EXPECT_NEAR(angle.d1, 0.4, kExact);
  EXPECT_NEAR(angle.d2, 0.5, kExact);
}

TEST(Taylor2, CompoundAssignmentsEqualTheirBinaryForms) {
  Taylor2 a = x_at(0.3), b = y_at(0.3);
  Taylor2 c = a;
  c += b;
  EXPECT_EQ(c.d2, (a + b).d2);
  c = a;
  c -= b;
  EXPECT_EQ(c.d1, (a - b).d1);
  c = a;
  c *= b;
  EXPECT_EQ(c.d2, (a * b).d2);
  c = a;
  c /= b;
  EXPECT_EQ(c.d2, (a / b).d2);
  EXPECT_EQ((-a).d2, -a.d2);
}

TEST(Taylor2, CompositeExpressionsMatchCentralDifferencesAlongThePath) {
  // The look-up rules build their Taylor coefficients from these operations (docs/control.md, section 7).
  for (double t : {-0.4, 0.0, 0.35, 0.8}) {
    expect_matches_differences([](const Taylor2& x, const Taylor2& y) { return sqrt(x * x + y * y) / (x + 2.0); },
                               [](double x, double y) { return std::sqrt(x * x + y * y) / (x + 2.0); }, t,
                               "sqrt(x^2 + y^2) / (x + 2)");
    expect_matches_differences([](const Taylor2& x, const Taylor2& y) { return sin(x * y) - cos(y) * x; },
                               [](double x, double y) { return std::sin(x * y) - std::cos(y) * x; }, t,
                               "sin(xy) - cos(y) x");
    expect_matches_differences([](const Taylor2& x, const Taylor2& y) { return atan2(y - 3.0, x); },
                               [](double x, double y) { return std::atan2(y - 3.0, x); }, t, "atan2(y - 3, x)");
    expect_matches_differences([](const Taylor2& x, const Taylor2& y) { return atan2(x, y - 3.0); },
                               [](double x, double y) { return std::atan2(x, y - 3.0); }, t, "atan2(x, y - 3)");
    expect_matches_differences([](const Taylor2& x, const Taylor2& y) { return Taylor2(1.0) / (x * y * y + 3.0); },
                               [](double x, double y) { return 1.0 / (x * y * y + 3.0); }, t, "1 / (x y^2 + 3)");
  }
}

}  // namespace
}  // namespace aerobat::math
