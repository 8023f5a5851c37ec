#include "aerobat/aero/elliptic.h"

#include <cmath>

#include "aerobat/math/scalar.h"

namespace aerobat::aero {

namespace {

/// |f'(a_eff)| at most this is a fold of the branch: Newton's step would leave it.
constexpr double kFoldSlope = 1e-12;
/// Newton on a_eff stops at a step below this [rad] (elliptic.h: "tolerance 1e-15 rad"), a few units of
/// rounding of an angle near 1 rad.
constexpr double kNewtonStep_rad = 1e-15;

}  // namespace

EllipticWingAnswer elliptic_wing_flat_plate(double alpha, double AR) {
  // f(x) = x - atan2(sin a - sin(2x) / AR, cos a) = 0 for x = a_eff (C_L / (pi AR) = sin(2x) / AR).
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(alpha) / (0.25 * math::kPi / 180.0))));
  double x = 0.0;
  EllipticWingAnswer answer;
  answer.on_branch = true;
  for (int k = 1; k <= steps; ++k) {
    const double a = alpha * k / steps;
    const double s = std::sin(a), c = std::cos(a);
    bool converged = false;
    for (int it = 0; it < 50; ++it) {
      const double u = s - std::sin(2.0 * x) / AR;
      const double f = x - std::atan2(u, c);
      // d/dx atan2(u, c) = c u' / (u^2 + c^2) with u' = -2 cos(2x) / AR.
      const double df = 1.0 + c * 2.0 * std::cos(2.0 * x) / AR / (u * u + c * c);
      if (!(std::abs(df) > kFoldSlope)) break;  // fold: the branch ends
      const double dx = -f / df;
      x += dx;
      if (std::abs(dx) < kNewtonStep_rad) {
        converged = true;
        break;
      }
    }
    if (!converged) {
      answer.on_branch = false;
      break;
    }
  }
  answer.a_eff_rad = x;
  answer.CL = math::kPi * std::sin(2.0 * x);
  return answer;
}

double elliptic_lift_slope(double AR, double a0) { return a0 / (1.0 + a0 / (math::kPi * AR)); }

}  // namespace aerobat::aero
