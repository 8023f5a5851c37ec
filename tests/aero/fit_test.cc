#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aerobat/aero/coefficients.h"
#include "aerobat/aero/fit.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/error.h"
#include "independent_answers.h"
#include "test_support.h"

namespace aerobat::aero {
namespace {

using testing::deg;
using testing::kPi;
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

// Coverage, two-sided: over many noisy data sets the interval k +- 1 s.e. must hold the true k about
// 68.3 % of the time (a t distribution with 90 degrees of freedom: 68.1 %) and k +- 3 s.e. about 99.7 %.
// Standard errors that are too large pass a one-sided "truth inside 3 sigma" test; here they fail the
// 1-sigma count (1.5x too large: 87 % inside), as do too small ones (0.7x: 52 %). Tolerances from the
// binomial distribution of 400 trials: sd sqrt(0.683 x 0.317 / 400) = 0.023, band +- 3 sd; outside
// 3 s.e. the expected count is 1.1 (Poisson), and 6 or more has probability 1e-3.
TEST(SinTwoAlphaFit, StandardErrorCoversTheTrueConstantAsOftenAsANormalErrorShould) {
  constexpr int kTrials = 400;
  constexpr double kTrueK = 2.5, kNoise = 0.01;
  constexpr double kOneSigmaShare = 0.681, kOneSigmaBand = 3 * 0.023;
  constexpr int kMaxOutsideThreeSigma = 5;
  std::mt19937 rng(20101);
  std::normal_distribution<double> noise(0.0, kNoise);
  const std::vector<double> alphas = sweep_angles();
  int inside_one = 0, outside_three = 0;
  for (int t = 0; t < kTrials; ++t) {
    std::vector<double> CL;
    for (double a : alphas) CL.push_back(kTrueK * std::sin(2 * a) + noise(rng));
    const SinTwoAlphaFit fit = fit_sin_two_alpha(alphas, CL);
    const double z = std::abs(fit.k_least_squares - kTrueK) / fit.k_standard_error;
    inside_one += z <= 1.0;
    outside_three += z > 3.0;
  }
  EXPECT_NEAR(static_cast<double>(inside_one) / kTrials, kOneSigmaShare, kOneSigmaBand);
  EXPECT_LE(outside_three, kMaxOutsideThreeSigma);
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

// --- Independent answers for k, the vertical plate and the wake split --------------------------
//
// Two planforms built here, each with a horizontal and a vertical plate whose right answers are known
// without the library: rectangular plates (Glauert's monoplane solution at small angle, solved in
// independent_answers.h) and elliptic plates (one scalar equation per angle at any angle, solved there by
// bisection). Each vertical plate has an aspect ratio of its own (1.5 and 2 against 6 and 8), so a vertical
// plate computed with the horizontal plate's span or chord gets the horizontal plate's k, 10 % to 70 %
// off. The vertical plate is an isolated lifting line of its own span (no reflection in the horizontal
// plate or the fuselage: docs/lifting-line.md, section 1), so its classical answer is that of a wing of
// its own aspect ratio.

constexpr const char* kRectangularPlates = R"(
aircraft: "Test: rectangular AR 6 wing, rectangular AR 1.5 fin"
units: SI
horizontal_plate:
  surfaces:
    - {name: wing, shape: rectangular, span_m: 1.2, chord_m: 0.2, x_le_m: 0.0}
vertical_plate:
  surfaces:
    - {name: fin, shape: rectangular, span_m: 0.3, chord_m: 0.2, x_le_m: -0.5, center_m: -0.05}
solver: {stations: 79}
)";

// Elliptic plates and a propeller. Horizontal: span 1.6 m, root chord 0.8/pi m, S = (pi/4) c0 b = 0.32 m^2,
// AR 8. Vertical: span 0.4 m, the same root chord, S = 0.08 m^2, AR 2, centred at z = -0.05 m (above the
// wing plane). Propeller: diameter 0.3 m (R = 0.15 m), hub at y = 0, z = 0.03 m (below the wing plane).
constexpr const char* kEllipticPlatesWithPropeller = R"(
aircraft: "Test: elliptic AR 8 wing, elliptic AR 2 fin, 0.3 m propeller"
units: SI
air_density_kg_m3: 1.225
propeller: {diameter_m: 0.3, hub_m: [0.1, 0.0, 0.03], max_thrust_N: 3.0}
horizontal_plate:
  surfaces:
    - {name: wing, shape: elliptic, span_m: 1.6, root_chord_m: 0.254647908947033, x_quarter_chord_m: 0.0}
vertical_plate:
  surfaces:
    - {name: fin, shape: elliptic, span_m: 0.4, root_chord_m: 0.254647908947033, x_quarter_chord_m: -0.5, center_m: -0.05}
solver: {stations: 80}
)";

// At a -> 0 the flat-plate law is the linear law (pi sin 2a_eff = 2 pi a_eff (1 + O(a^2))) and atan2 is
// linear, so C_L = C_L_alpha a (1 + O(a^2)), and the eq. A.46 fit over small angles gives
// k = sum C_L sin 2a / sum sin^2 2a = C_L_alpha / 2 (1 + O(a^2)): the thesis's k is half the classical
// lift slope. Independent answer: Glauert's monoplane equation solved in the test with 40 odd modes at
// the 40 half-span points j pi / 80. At 79 stations the library's collocation points theta_i = i pi / 80
// are those same points, so the two discrete answers must agree to the solvers' tolerances, whatever the
// discretisation error; separately, the test's own solve at 100 modes reproduces Glauert's converged
// slope for AR 6 (docs/references.md, 4.53042 /rad) to its 6 printed digits.
TEST(PlateFit, AtSmallAnglesKIsHalfGlauertsLiftSlopeOnBothPlatesEachWithItsOwnSpan) {
  // Angles 1e-4 rad: the O(a^2) nonlinearity is 1e-8 relative; Newton stops at 1e-10 of a chord.
  constexpr double kRelativeTolerance = 1e-7;
  constexpr double kGlauertDigits = 2e-6;  // 4.53042 is printed to 6 digits: half a unit of the last is 1.1e-6
  const geometry::Planform planform = geometry::parse_planform(kRectangularPlates, "rectangular_plates");
  aero::PlanformSweepRequest request;
  request.stations = 79;
  request.alphas_rad = {1e-4, 2e-4};
  const auto sweeps = sweep_planform(planform, request);
  ASSERT_EQ(sweeps.size(), 2u);
  const struct {
    double span_m, chord_m;
  } plates[] = {{1.2, 0.2}, {0.3, 0.2}};
  for (int p = 0; p < 2; ++p) {
    const double b = plates[p].span_m, c = plates[p].chord_m;
    const double slope = testing::monoplane_lift_slope([&](double) { return c; }, b, b * c, 40);
    const PlateCoefficients fit = fit_plate(planform, *sweeps[p].plate, sweeps[p].solutions);
    EXPECT_NEAR(fit.fit.k_closed_form, 0.5 * slope, kRelativeTolerance * slope)
        << to_string(sweeps[p].plate->kind) << " plate, AR " << b / c;
  }
  EXPECT_NEAR(testing::monoplane_lift_slope([](double) { return 0.2; }, 1.2, 0.24, 100), 4.53042, kGlauertDigits * 4.53);
  // The vertical plate's own answer differs from the horizontal one's by far more than the tolerance.
  EXPECT_LT(testing::monoplane_lift_slope([](double) { return 0.2; }, 0.3, 0.06, 40), 0.6 * 4.53042);
}

// Over the whole sweep 0:90:1 deg the elliptic plates' k is the eq. A.46 fit of the scalar equation's
// C_L at each angle (the discrete elliptic loading is exact at every n: docs/lifting-line.md, section 4),
// to the Newton tolerance. AR 8 gives k = 3.05353, AR 2 gives 2.66700 (measured with the scalar
// equation alone), 13 % apart. K = rho S k with S = (pi/4) c0 b by hand.
TEST(PlateFit, EllipticPlatesFitTheScalarEquationsKOverTheWholeSweep) {
  constexpr double kRelativeTolerance = 1e-9;  // Newton stops at 1e-10 of a chord; the bisection at 1e-16 rad
  const geometry::Planform planform = geometry::parse_planform(kEllipticPlatesWithPropeller, "elliptic_plates");
  const std::vector<PlateCoefficients> fits = fit_planform(planform);
  ASSERT_EQ(fits.size(), 2u);
  const std::vector<double> alphas = sweep_angles();
  const double c0 = 0.254647908947033;
  const struct {
    double span_m, aspect_ratio;
  } plates[] = {{1.6, 8.0}, {0.4, 2.0}};
  for (int p = 0; p < 2; ++p) {
    std::vector<double> CL;
    for (double a : alphas) CL.push_back(testing::elliptic_flat_plate_CL(a, plates[p].aspect_ratio));
    const double k = testing::sin_two_alpha_constant(alphas, CL);
    const double S = 0.25 * kPi * c0 * plates[p].span_m;
    EXPECT_NEAR(fits[p].fit.k_closed_form, k, kRelativeTolerance * k) << "AR " << plates[p].aspect_ratio;
    EXPECT_NEAR(fits[p].K_total_kg_m, 1.225 * S * k, kRelativeTolerance * 1.225 * S * k);
    EXPECT_EQ(fits[p].angles_flagged, 0);
  }
}

// The wake split by hand. The wake is a cylinder of radius R = 0.15 m along x through the hub
// (y, z) = (0, 0.03) m. Horizontal plate (plane z = 0, span coordinate y): the cylinder cuts it at the
// distance d = 0.03 m from its axis, in the chord |y| < h = sqrt(R^2 - d^2) = sqrt(0.0216) m. Vertical
// plate (plane y = 0, span coordinate z): d = 0, so the whole diameter, z in [0.03 - R, 0.03 + R] =
// [-0.12, 0.18] m. Station i of n = 80 sits at theta_i = i pi / 81, s_i = s_c - (b/2) cos(theta_i), with
// the cell [s_i - w_i/2, s_i + w_i/2], w_i = (b/2) sin(theta_i) pi / 81; its wake fraction is the overlap
// of the cell with that interval over w_i, computed here from those numbers.
//
// Second, independent of the cells: every strip of an elliptic plate has the same k_F (uniform c_l), so
// K_in / K is the share of the plate's area inside the interval, the integral of the ellipse
// c0 sqrt(1 - u^2), u = (s - s_c)/(b/2):  F(u) = u sqrt(1 - u^2) + asin(u), share = (F(u1) - F(u0)) / pi.
// Horizontal: u = -/+ 2h/1.6, share 0.2325866; vertical: u from (-0.12 + 0.05)/0.2 = -0.35 to the tip 1,
// share 0.7181803. The cells approximate the chord as constant across each partly covered cell and tile
// the span to O(h^2): measured 1.8e-4 and 5.7e-5 relative at 80 stations (9.8e-4 and 2.5e-4 at 40).
// A radius taken as the diameter, or the hub's normal and span coordinates swapped, change the shares
// by more than 10 %.
TEST(PlateFit, WakeFractionIsTheOverlapOfEachCellWithTheJetsChordAndAddsUpToTheAreaInTheJet) {
  constexpr double kCellTolerance = 1e-12;    // the same arithmetic from the same numbers
  constexpr double kShareTolerance = 1e-3;    // relative; 5x the measured cell-quadrature error
  const geometry::Planform planform = geometry::parse_planform(kEllipticPlatesWithPropeller, "elliptic_plates");
  const std::vector<PlateCoefficients> fits = fit_planform(planform);
  ASSERT_EQ(fits.size(), 2u);
  const double R = 0.15, h = std::sqrt(R * R - 0.03 * 0.03);
  auto F = [](double u) { return u * std::sqrt(1.0 - u * u) + std::asin(u); };
  const struct {
    double span_m, centre_m, wake_lo_m, wake_hi_m, share;
  } plates[] = {{1.6, 0.0, -h, h, (F(h / 0.8) - F(-h / 0.8)) / kPi},
                {0.4, -0.05, 0.03 - R, 0.03 + R, (F(1.0) - F(-0.35)) / kPi}};
  EXPECT_NEAR(plates[0].share, 0.2325866, 1e-7);
  EXPECT_NEAR(plates[1].share, 0.7181803, 1e-7);
  constexpr int n = 80;
  for (int p = 0; p < 2; ++p) {
    const auto& plate = plates[p];
    const PlateCoefficients& fit = fits[p];
    ASSERT_EQ(fit.strips.size(), static_cast<std::size_t>(n)) << "one surface, one strip per station";
    for (int i = 1; i <= n; ++i) {
      const Strip& strip = fit.strips[i - 1];
      const double theta = i * kPi / (n + 1);
      const double s = plate.centre_m - 0.5 * plate.span_m * std::cos(theta);
      const double w = 0.5 * plate.span_m * std::sin(theta) * kPi / (n + 1);
      const double fraction = testing::overlap_length(s - 0.5 * w, s + 0.5 * w, plate.wake_lo_m, plate.wake_hi_m) / w;
      EXPECT_NEAR(strip.span_m, s, kCellTolerance) << "strip " << i;
      EXPECT_NEAR(strip.width_m, w, kCellTolerance) << "strip " << i;
      EXPECT_NEAR(strip.wake_fraction, fraction, kCellTolerance) << "strip " << i << " at s = " << s;
    }
    EXPECT_NEAR(fit.K_in_wake_kg_m / fit.K_total_kg_m, plate.share, kShareTolerance * plate.share)
        << to_string(fit.plate) << " plate";
  }
}

// The Nexus itself has no closed-form answer; its constants are documented (docs/nexus-constants.md)
// and the committed report pins them. What can be checked by hand is its wake geometry: the 0.2032 m
// propeller on the axis of both plates (hub (0, 0, 0), both plates' offsets 0) covers |y| < 0.1016 m of
// the horizontal plate and |z| < 0.1016 m of the vertical one, so a strip is fully in the wake inside
// those limits, fully out beyond them, and only the cells that straddle a limit are split, by the share
// of the cell inside it.
TEST(NexusConstants, WakeCoversExactlyTheStripsWithinThePropellerRadiusOfTheHub) {
  constexpr double kRadius_m = 0.1016;
  const geometry::Planform planform = shipped_planform("nexus");
  for (const PlateCoefficients& c : fit_planform(planform)) {
    int split = 0, limits_on_plate = 0;
    double plate_lo = c.strips.front().span_m, plate_hi = plate_lo;
    for (const Strip& s : c.strips) {
      plate_lo = std::min(plate_lo, s.span_m - 0.5 * s.width_m);
      plate_hi = std::max(plate_hi, s.span_m + 0.5 * s.width_m);
    }
    for (double limit : {-kRadius_m, kRadius_m}) limits_on_plate += plate_lo < limit && limit < plate_hi;
    for (const Strip& s : c.strips) {
      const double lo = s.span_m - 0.5 * s.width_m, hi = s.span_m + 0.5 * s.width_m;
      if (hi <= kRadius_m && lo >= -kRadius_m) {
        EXPECT_NEAR(s.wake_fraction, 1.0, 1e-12) << s.surface << " at " << s.span_m;  // (hi - lo) / w rounds
      } else if (lo >= kRadius_m || hi <= -kRadius_m) {
        EXPECT_EQ(s.wake_fraction, 0.0) << s.surface << " at " << s.span_m;
      } else {
        ++split;
        const double inside = std::min(hi, kRadius_m) - std::max(lo, -kRadius_m);
        EXPECT_NEAR(s.wake_fraction, inside / s.width_m, 1e-12) << s.surface << " at " << s.span_m;
      }
    }
    // The vertical plate ends at the belly, z = 0.04 m < R: only -R lies on it.
    EXPECT_EQ(limits_on_plate, c.plate == geometry::PlateKind::kHorizontal ? 2 : 1);
    EXPECT_GE(split, limits_on_plate) << to_string(c.plate) << ": a straddling cell at each limit, one per surface there";
  }
}

}  // namespace
}  // namespace aerobat::aero
