#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aerobat/aero/elliptic.h"
#include "aerobat/aero/fit.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/error.h"
#include "test_support.h"

namespace aerobat::aero {
namespace {

using testing::deg;
using testing::shipped_planform;

std::vector<double> sweep_angles() {
  std::vector<double> out;
  for (int d = 0; d <= 90; ++d) out.push_back(deg(d));
  return out;
}

TEST(SinTwoAlphaFit, ClosedFormAndCeresRecoverTheConstantFromNoisyData) {
  constexpr double kTrueK = 2.5, kNoise = 0.01;
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, kNoise);
  std::vector<double> alphas = sweep_angles(), CL;
  double sum_sq = 0.0;
  for (double a : alphas) {
    CL.push_back(kTrueK * std::sin(2 * a) + noise(rng));
    sum_sq += std::sin(2 * a) * std::sin(2 * a);
  }
  const SinTwoAlphaFit fit = fit_sin_two_alpha(alphas, CL);
  EXPECT_NEAR(fit.k_closed_form, fit.k_least_squares, 1e-9);
  const double expected_standard_error = kNoise / std::sqrt(sum_sq);
  EXPECT_NEAR(fit.k_closed_form, kTrueK, 4 * expected_standard_error);
  EXPECT_NEAR(fit.k_standard_error, expected_standard_error, 0.3 * expected_standard_error);
  EXPECT_NEAR(fit.rms_residual, kNoise, 0.3 * kNoise);
}

TEST(SinTwoAlphaFit, RefusesDataThatCannotDetermineTheConstant) {
  EXPECT_THROW(fit_sin_two_alpha({0.0, deg(90)}, {0.0, 0.0}), InputError);
}

TEST(PlateFit, StripConstantsAddUpToTheWholePlateAndTheWakeSplitIsComplete) {
  constexpr double kTolerance = 1e-10;
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  for (const geometry::Plate* plate : planform.plates()) {
    const auto sweep = sweep_newton(*plate, law, sweep_angles(), SweepOptions{});
    const PlateCoefficients c = fit_plate(planform, *plate, sweep);
    double K_strips = 0.0;
    for (const Strip& s : c.strips) {
      K_strips += 0.5 * planform.air_density_kg_m3 * s.width_m * s.chord_m * s.k_F;
      EXPECT_GE(s.wake_fraction, 0.0);
      EXPECT_LE(s.wake_fraction, 1.0);
    }
    EXPECT_NEAR(K_strips, c.K_total_kg_m, kTolerance * c.K_total_kg_m);
    EXPECT_NEAR(c.K_in_wake_kg_m + c.K_out_wake_kg_m, c.K_total_kg_m, kTolerance);
    EXPECT_NEAR(c.K_total_kg_m, planform.air_density_kg_m3 * c.area_m2 * c.fit.k_closed_form, kTolerance);
    EXPECT_GT(c.K_in_wake_kg_m, 0.0) << "the 8 in propeller's wake covers part of every Nexus plate";
  }
}

TEST(PlateFit, WithoutAPropellerNothingIsInTheWake) {
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  ASSERT_FALSE(planform.propeller.has_value());
  FlatPlateLaw law;
  const auto sweep = sweep_newton(planform.horizontal, law, sweep_angles(), SweepOptions{});
  const PlateCoefficients c = fit_plate(planform, planform.horizontal, sweep);
  EXPECT_EQ(c.K_in_wake_kg_m, 0.0);
  EXPECT_DOUBLE_EQ(c.K_out_wake_kg_m, c.K_total_kg_m);
}

// Regression on the Nexus constants (80 stations, flat-plate law, 0:90:1 deg). Independent argument
// (docs/nexus-constants.md): (1) K = rho S k by hand; (2) an elliptic wing of the same aspect ratio,
// solved by the independent scalar equation, bounds the horizontal plate's k from above (elliptic
// loading is the most effective) and lies within 10 % of it for this mildly tapered plate.
TEST(NexusConstants, MatchTheCheckedValues) {
  constexpr double kRegression = 1e-6;  // relative: catches any change of solver or geometry
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  const auto h_sweep = sweep_newton(planform.horizontal, law, sweep_angles(), SweepOptions{});
  const auto v_sweep = sweep_newton(*planform.vertical, law, sweep_angles(), SweepOptions{});
  const PlateCoefficients h = fit_plate(planform, planform.horizontal, h_sweep);
  const PlateCoefficients v = fit_plate(planform, *planform.vertical, v_sweep);
  EXPECT_NEAR(h.fit.k_closed_form, 2.744665761, kRegression * 2.744665761);
  EXPECT_NEAR(v.fit.k_closed_form, 1.078357868, kRegression * 1.078357868);
  EXPECT_NEAR(h.K_out_wake_kg_m, 0.4863210751, kRegression * 0.4863210751);
  EXPECT_NEAR(h.K_in_wake_kg_m, 0.277910521, kRegression * 0.277910521);
  EXPECT_NEAR(v.K_out_wake_kg_m, 0.03692495018, kRegression * 0.03692495018);
  EXPECT_NEAR(v.K_in_wake_kg_m, 0.07629432256, kRegression * 0.07629432256);
}

TEST(NexusConstants, HorizontalPlateIsBoundedByTheEllipticWingOfTheSameAspectRatio) {
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  const std::vector<double> alphas = sweep_angles();
  std::vector<double> CL_elliptic;
  for (double a : alphas) CL_elliptic.push_back(elliptic_wing_flat_plate(a, planform.horizontal.aspect_ratio()).CL);
  const double k_elliptic = fit_sin_two_alpha_closed_form(alphas, CL_elliptic);
  const auto sweep = sweep_newton(planform.horizontal, law, alphas, SweepOptions{});
  const double k = fit_plate(planform, planform.horizontal, sweep).fit.k_closed_form;
  EXPECT_LT(k, k_elliptic);
  EXPECT_GT(k, 0.9 * k_elliptic);
}

}  // namespace
}  // namespace aerobat::aero
