#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "aerobat/aero/elliptic.h"
#include "aerobat/aero/newton_solver.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/aero/thesis_solver.h"
#include "independent_answers.h"
#include "test_support.h"

namespace aerobat::aero {
namespace {

using testing::deg;
using testing::kPi;
using testing::shipped_planform;

std::vector<double> degrees(int from, int to, int step = 1) {
  std::vector<double> out;
  for (int d = from; d <= to; d += step) out.push_back(deg(d));
  return out;
}

// --- Section laws ---------------------------------------------------------------------------

TEST(SectionLaw, FlatPlateSlopeMatchesCentralDifferences) {
  constexpr double kStep = 1e-6, kTolerance = 1e-8;  // central difference error ~ step^2 * c_l'''
  FlatPlateLaw law;
  for (double a = -1.5; a <= 1.5; a += 0.1) {
    const double numeric = (law.cl(a + kStep) - law.cl(a - kStep)) / (2 * kStep);
    EXPECT_NEAR(law.dcl_da(a), numeric, kTolerance) << "a = " << a;
  }
}

TEST(SectionLaw, FlatPlateTrigFreeEvaluationEqualsTheAngleForm) {
  constexpr double kTolerance = 1e-13;
  FlatPlateLaw law;
  for (double normal : {-0.7, 0.0, 0.3, 1.0, 5.0}) {
    for (double tangential : {1e-17, 0.2, 1.0}) {
      double cl = 0, dcl = 0;
      law.cl_and_slope(normal, tangential, &cl, &dcl);
      const double a = std::atan2(normal, tangential);
      EXPECT_NEAR(cl, law.cl(a), kTolerance);
      EXPECT_NEAR(dcl, law.dcl_da(a), kTolerance);
    }
  }
}

TEST(SectionLaw, FlatPlateNormalForceIsLiftOverCosine) {
  FlatPlateLaw law;
  EXPECT_NEAR(law.cn(deg(30)), law.cl(deg(30)) / std::cos(deg(30)), 1e-14);
  EXPECT_NEAR(law.cn(deg(90)), 2 * kPi, 1e-14);
}

// --- Newton solver ----------------------------------------------------------------------------

TEST(NewtonLiftingLine, JacobianMatchesCentralDifferencesOfTheResidual) {
  // 100 sqrt(eps)-sized steps; the residual's curvature bounds the error to ~1e-7 of the entries.
  constexpr double kStep = 1e-6, kTolerance = 1e-6;
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  for (const geometry::Plate* plate : planform.plates()) {
    NewtonLiftingLine solver(*plate, 24, law);
    const Eigen::VectorXd G = solver.solve(deg(50), Eigen::VectorXd::Zero(24)).G_m * 1.1;  // off-solution
    const Eigen::MatrixXd J = solver.consistency_jacobian(deg(50), G);
    for (int k = 0; k < G.size(); ++k) {
      Eigen::VectorXd plus = G, minus = G;
      plus[k] += kStep;
      minus[k] -= kStep;
      const Eigen::VectorXd column =
          (solver.consistency_residual(deg(50), plus) - solver.consistency_residual(deg(50), minus)) / (2 * kStep);
      EXPECT_LT((J.col(k) - column).lpNorm<Eigen::Infinity>(), kTolerance) << "column " << k;
    }
  }
}

TEST(NewtonLiftingLine, ConvergesToTenToTheMinusTenInAHandfulOfIterationsInTheWellPosedRange) {
  constexpr double kTolerance = 1e-10;
  constexpr int kHandful = 6;
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  FlatPlateLaw law;
  SweepOptions options;
  options.stations = 80;
  const auto sweep = sweep_newton(planform.horizontal, law, degrees(0, 50), options);
  for (const PlateSolution& s : sweep) {
    EXPECT_EQ(s.status, SolveStatus::kConverged) << s.alpha_rad;
    EXPECT_LE(s.residual, kTolerance);
    EXPECT_LE(s.iterations, kHandful);
    EXPECT_FALSE(s.regularised);
  }
}

TEST(NewtonLiftingLine, SymmetricSubspaceGivesTheFullSolveAnswer) {
  constexpr double kTolerance = 1e-11;
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  NewtonOptions full;
  full.use_symmetry = false;
  NewtonLiftingLine reduced(planform.horizontal, 40, law), unreduced(planform.horizontal, 40, law, full);
  ASSERT_TRUE(reduced.uses_symmetry());
  ASSERT_FALSE(unreduced.uses_symmetry());
  const auto a = reduced.solve(deg(20), Eigen::VectorXd::Zero(40));
  const auto b = unreduced.solve(deg(20), Eigen::VectorXd::Zero(40));
  ASSERT_TRUE(a.converged() && b.converged());
  EXPECT_LT((a.G_m - b.G_m).lpNorm<Eigen::Infinity>(), kTolerance);
}

TEST(NewtonLiftingLine, AsymmetricPlateIsSolvedWithoutTheSymmetricReduction) {
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  NewtonLiftingLine solver(*planform.vertical, 40, law);
  EXPECT_FALSE(solver.uses_symmetry());
  EXPECT_TRUE(solver.solve(deg(20), Eigen::VectorXd::Zero(40)).converged());
}

// --- Known answers ------------------------------------------------------------------------------

TEST(KnownAnswers, EllipticWingEqualsTheOneEquationSolutionAtEveryAngle) {
  constexpr double kRelativeTolerance = 1e-6;  // the requirement at 200 stations
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  const double AR = planform.horizontal.aspect_ratio();
  FlatPlateLaw law;
  SweepOptions options;
  options.stations = 200;
  const auto sweep = sweep_newton(planform.horizontal, law, degrees(1, 89), options);
  for (const PlateSolution& s : sweep) {
    const EllipticWingAnswer exact = elliptic_wing_flat_plate(s.alpha_rad, AR);
    ASSERT_TRUE(exact.on_branch);
    EXPECT_TRUE(s.converged());
    EXPECT_FALSE(s.regularised);
    EXPECT_NEAR(s.CL, exact.CL, kRelativeTolerance * std::abs(exact.CL)) << "alpha = " << s.alpha_rad * 180 / kPi;
  }
}

/// Glauert's lift slopes of the bundled rectangular wings (docs/references.md, his series converged).
struct GlauertSlope {
  const char* file;
  double slope_per_rad;
};
constexpr GlauertSlope kGlauertRectangularSlopes[] = {
    {"rectangular_ar4", 4.02839}, {"rectangular_ar6", 4.53042}, {"rectangular_ar8", 4.83770}, {"rectangular_ar10", 5.04679}};
constexpr double kGlauertSlopeRelativeTolerance = 1e-3;  // 0.1 %
constexpr double kGlauertSmallAngle_rad = 1e-5;          // atan2's nonlinearity is O(angle^2)

TEST(KnownAnswers, LinearLawReproducesGlauertsRectangularLiftSlopes) {
  constexpr double kRelativeTolerance = kGlauertSlopeRelativeTolerance;
  constexpr double kSmallAngle = kGlauertSmallAngle_rad;
  LinearLaw law;
  for (const auto& c : kGlauertRectangularSlopes) {
    const geometry::Planform planform = shipped_planform(c.file);
    NewtonLiftingLine solver(planform.horizontal, 200, law);
    const PlateSolution s = solver.solve(kSmallAngle, Eigen::VectorXd::Zero(200));
    ASSERT_TRUE(s.converged());
    EXPECT_NEAR(s.CL / kSmallAngle, c.slope_per_rad, kRelativeTolerance * c.slope_per_rad) << c.file;
  }
}

TEST(KnownAnswers, LinearLawOnTheEllipticWingGivesTheClassicalSlopeAndUnitSpanEfficiency) {
  constexpr double kRelativeTolerance = 1e-9;
  constexpr double kSmallAngle = 1e-5;
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  const double AR = planform.horizontal.aspect_ratio();
  LinearLaw law;
  NewtonLiftingLine solver(planform.horizontal, 80, law);
  const PlateSolution s = solver.solve(kSmallAngle, Eigen::VectorXd::Zero(80));
  EXPECT_NEAR(s.CL / kSmallAngle, elliptic_lift_slope(AR, 2 * kPi), 1e-6 * 5.0);
  EXPECT_NEAR(s.CDi, s.CL * s.CL / (kPi * AR), kRelativeTolerance * s.CL * s.CL / (kPi * AR) + 1e-20);
}

TEST(KnownAnswers, PlateNormalToTheFlowCarriesNoCirculationAndTheTwoDimensionalNormalForce) {
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  FlatPlateLaw law;
  const auto sweep = sweep_newton(planform.horizontal, law, {deg(90)}, SweepOptions{});
  EXPECT_NEAR(sweep[0].CL, 0.0, 1e-12);
  EXPECT_NEAR(sweep[0].CN, 2 * kPi, 1e-2);  // quadrature of the elliptic chord at 80 stations
}

// --- Post-stall honesty -------------------------------------------------------------------------

TEST(ResolutionCheck, FlagsRectangularAR6PastTheSectionPeakAndRegularisesThere) {
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  FlatPlateLaw law;
  const auto sweep = sweep_newton(planform.horizontal, law, degrees(0, 90), SweepOptions{});
  for (int d = 0; d <= 50; ++d) EXPECT_FALSE(sweep[d].resolution_dependent) << d << " deg";
  int flagged_high = 0;
  for (int d = 60; d <= 89; ++d) flagged_high += sweep[d].resolution_dependent;
  EXPECT_GE(flagged_high, 25) << "docs/references.md: resolution-independent only up to about 55 deg";
  for (const PlateSolution& s : sweep) {
    EXPECT_TRUE(s.converged()) << "every returned answer is converged, regularised or not";
    if (s.resolution_dependent) {
      EXPECT_TRUE(s.regularised);
    }
    EXPECT_TRUE(std::isfinite(s.CL) && std::isfinite(s.CN) && std::isfinite(s.CDi));
  }
}

/// The flagged angles of one sign, as the run of past-peak answers they sit in: true if no clean
/// answer lies above a flagged one before an answer with no station past the peak (90 deg) ends the run.
bool flags_are_monotone_in_angle(const std::vector<PlateSolution>& sweep) {
  bool flagged_below = false;
  for (const PlateSolution& s : sweep) {
    if (flagged_below && !s.resolution_dependent && std::abs(s.alpha_rad - kPi / 2) > 1e-12) return false;
    flagged_below = flagged_below || s.resolution_dependent;
  }
  return true;
}

TEST(ResolutionCheck, OnceAnAngleIsFlaggedEveryLargerAngleUpToNinetyDegreesIsFlaggedToo) {
  // At 200 stations the n/2 comparison alone agreed at 56 and 59 deg between flagged 55, 57, 58 and 60 deg
  // (issue 16): two resolutions on corresponding branches of a problem that is no longer unique.
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  FlatPlateLaw law;
  SweepOptions options;
  options.stations = 200;
  const auto sweep = sweep_newton(planform.horizontal, law, degrees(0, 90), options);
  EXPECT_TRUE(flags_are_monotone_in_angle(sweep));
  for (int d : {56, 59}) {
    EXPECT_TRUE(sweep[d].resolution_dependent) << d << " deg";
    EXPECT_TRUE(sweep[d].regularised) << d << " deg";
  }
  EXPECT_FALSE(sweep[90].resolution_dependent) << "G = 0 is the one answer at 90 deg";
  // The rule works per sign in order of |alpha|, whatever order the angles are asked in.
  std::vector<double> mirrored;
  for (int d = 90; d >= 0; --d) mirrored.push_back(-deg(d));
  const auto negative = sweep_newton(planform.horizontal, law, mirrored, options);
  for (int d = 0; d <= 90; ++d) {
    EXPECT_EQ(negative[90 - d].resolution_dependent, sweep[d].resolution_dependent) << -d << " deg";
  }
}

TEST(ResolutionCheck, NeverFlagsTheEllipticWing) {
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  FlatPlateLaw law;
  for (int n : {40, 80, 200}) {
    SweepOptions options;
    options.stations = n;
    const auto sweep = sweep_newton(planform.horizontal, law, degrees(0, 90), options);
    for (const PlateSolution& s : sweep) {
      EXPECT_FALSE(s.resolution_dependent) << n << " stations, " << s.alpha_rad * 180 / kPi << " deg";
      EXPECT_LE(s.resolution_change, 1e-10);
    }
  }
}

TEST(ResolutionCheck, WholeSweepCompletesForEveryBundledPlanform) {
  for (const char* name : {"nexus", "elliptic_ar8", "rectangular_ar4", "rectangular_ar6", "rectangular_ar8",
                           "rectangular_ar10"}) {
    const geometry::Planform planform = shipped_planform(name);
    FlatPlateLaw law;
    for (const geometry::Plate* plate : planform.plates()) {
      const auto sweep = sweep_newton(*plate, law, degrees(0, 90), SweepOptions{});
      for (const PlateSolution& s : sweep) {
        EXPECT_TRUE(s.converged()) << name << " at " << s.alpha_rad * 180 / kPi << " deg: " << to_string(s.status);
        EXPECT_TRUE(std::isfinite(s.CL) && std::isfinite(s.CN));
      }
    }
  }
}

// --- Thesis solver (algorithm A.1) --------------------------------------------------------------

TEST(ThesisSolver, ConvergesOnTheEllipticWingAndApproachesTheExactAnswerAsStationsIncrease) {
  constexpr double kFinalRelativeError = 0.02;  // measured 1.7 % at 401 stations (docs/lifting-line.md)
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  FlatPlateLaw law;
  const double exact = elliptic_wing_flat_plate(deg(10), planform.horizontal.aspect_ratio()).CL;
  double previous_error = 1.0;
  for (int n : {41, 81, 201, 401}) {
    ThesisOptions options;
    options.stations = n;
    const PlateSolution s = ThesisLiftingLine(planform.horizontal, law, options).solve(deg(10));
    EXPECT_TRUE(s.converged()) << to_string(s.status);
    const double error = std::abs(s.CL - exact) / exact;
    EXPECT_LT(error, previous_error) << n << " stations";
    EXPECT_LT(error, 3.0 * s.residual + 0.05) << "agrees within its own residual and quadrature error";
    previous_error = error;
  }
  EXPECT_LT(previous_error, kFinalRelativeError);
}

TEST(ThesisSolver, AgreesWithTheFastSolverOnRectangularAR6InTheWellPosedRange) {
  // Algorithm A.1's Simpson quadrature of the tip singularity converges like n^-1/2: at 401 stations
  // its C_L is within 9 % of the converged lifting line (measured 3.4 % at 40 deg to 8 % at 5 deg with
  // N = 15; docs/lifting-line.md). The decrease with n below is the stronger statement.
  constexpr double kAgreement = 0.09;
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  FlatPlateLaw law;
  const auto fast = sweep_newton(planform.horizontal, law, degrees(5, 50, 5), SweepOptions{});
  ThesisOptions coarse_options, fine_options;
  coarse_options.stations = 101;
  coarse_options.fourier_terms = fine_options.fourier_terms = 15;
  fine_options.stations = 401;
  const auto coarse = sweep_thesis(planform.horizontal, law, degrees(5, 50, 5), coarse_options);
  const auto fine = sweep_thesis(planform.horizontal, law, degrees(5, 50, 5), fine_options);
  for (std::size_t i = 0; i < fast.size(); ++i) {
    ASSERT_TRUE(fast[i].converged() && !fast[i].resolution_dependent);
    EXPECT_TRUE(fine[i].converged());
    const double fine_error = std::abs(fine[i].CL - fast[i].CL) / fast[i].CL;
    const double coarse_error = std::abs(coarse[i].CL - fast[i].CL) / fast[i].CL;
    EXPECT_LT(fine_error, kAgreement) << "alpha index " << i;
    EXPECT_LT(fine_error, coarse_error) << "refining algorithm A.1 moves it toward the fast solver";
  }
}

// The stopping rule's value, recomputed from what the solver returns. Algorithm A.1 stops after
// evaluating G = 2b F A, w, a_eff and c_l, and returns those (docs/lifting-line.md, section 6), so its
// reported residual must be r = |G - G'| / |G'| with the consistent G' = (c/2) c_l of the returned
// distributions (eqs. A.39, A.40 in relative form), its stations the 81 strip centres
// s_i = s_min + (i + 1/2) b / 81, its G a combination of the N = 5 modes sin(j theta_i) (the least-squares
// refit of G onto them leaves nothing), and its C_L the thesis's sum c_i c_l,i / sum c_i.
TEST(ThesisSolver, ReportsItsStoppingRuleAndIterationCount) {
  constexpr double kRecomputed = 1e-12;  // the same quantities in another order of summation
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  ThesisOptions options;  // N = 5, elliptic start, as the thesis's Nexus example
  const PlateSolution s = ThesisLiftingLine(planform.horizontal, law, options).solve(deg(10));
  EXPECT_TRUE(s.status == SolveStatus::kConverged || s.status == SolveStatus::kStagnated);
  EXPECT_GT(s.iterations, 10);
  EXPECT_LT(s.iterations, options.max_iterations);
  const int n = 81;  // the default 80 made odd for Simpson's rule
  ASSERT_EQ(s.stations.size(), n);
  const double b = planform.horizontal.span_m(), s_min = planform.horizontal.span_min_m();
  Eigen::MatrixXd modes(n, 5);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(s.stations.s_m[i], s_min + (i + 0.5) * b / n, 1e-15) << i;
    for (int j = 0; j < 5; ++j) modes(i, j) = std::sin((j + 1) * s.stations.theta_rad[i]);
  }
  const Eigen::VectorXd G_consistent = 0.5 * s.stations.chord_m.cwiseProduct(s.cl);
  EXPECT_NEAR(s.residual, (s.G_m - G_consistent).norm() / G_consistent.norm(), kRecomputed);
  EXPECT_GT(s.residual, 0.0);
  const Eigen::VectorXd A = modes.colPivHouseholderQr().solve(s.G_m / (2 * b));
  EXPECT_LT((2 * b * modes * A - s.G_m).norm(), kRecomputed * s.G_m.norm()) << "G is a 5-mode series";
  EXPECT_NEAR(s.CL, s.stations.chord_m.dot(s.cl) / s.stations.chord_m.sum(), kRecomputed);
}

// Algorithm A.1's answer against the classical one: on the elliptic AR 8 wing at 5 deg, C_L =
// 2 pi a / (1 + 2/AR) = 0.43865 at small angle (the flat-plate law's scalar equation, independent_answers.h,
// gives 0.43772 at 5 deg). The algorithm's Simpson quadrature of the tip singularity biases it high by
// +4.2 % at 81 stations and +1.7 % at 401 at 10 deg (docs/lifting-line.md, section 6); at 5 deg it gives
// 0.45664 (+4.3 %) and 0.44553 (+1.8 %). The bands below allow that bias and not much more; a factor 2
// in its downwash or section law, or stations shifted by half a strip, fall outside them.
TEST(ThesisSolver, EllipticWingLiftAtFiveDegreesIsTheClassicalValueWithinItsQuadratureBias) {
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  const double AR = 8.0;
  EXPECT_NEAR(planform.horizontal.aspect_ratio(), AR, 1e-12);
  const double exact = testing::elliptic_flat_plate_CL(deg(5), AR);
  EXPECT_NEAR(exact, 2 * kPi * deg(5) / (1 + 2 / AR), 0.003 * exact) << "the small-angle value, to O(a^2)";
  FlatPlateLaw law;
  const struct {
    int stations;
    double min_bias, max_bias;
  } cases[] = {{81, 0.02, 0.06}, {401, 0.005, 0.025}};
  for (const auto& c : cases) {
    ThesisOptions options;
    options.stations = c.stations;
    const PlateSolution s = ThesisLiftingLine(planform.horizontal, law, options).solve(deg(5));
    const double bias = s.CL / exact - 1.0;
    EXPECT_GT(bias, c.min_bias) << c.stations << " stations: C_L = " << s.CL;
    EXPECT_LT(bias, c.max_bias) << c.stations << " stations: C_L = " << s.CL;
  }
}

// --- The regularised answer and the Fourier tools it is built from ------------------------------

// fourier_coefficients inverts G = 2b sum A_m sin(m theta_i) exactly for m <= n (the DST-I matrix S
// has S S = (n+1)/2 I): a circulation built by hand from three modes gives back those three and zeros.
TEST(FourierTools, CoefficientsOfAHandBuiltCirculationAreItsModes) {
  constexpr double kTolerance = 1e-14;  // a 20 x 20 orthogonal transform in double precision
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  LinearLaw law;
  const int n = 20;
  NewtonLiftingLine solver(planform.horizontal, n, law);
  const double b = 1.2;
  Eigen::VectorXd G(n), expected = Eigen::VectorXd::Zero(n);
  expected[0] = 0.3;
  expected[2] = 0.05;
  expected[7] = -0.02;
  for (int i = 1; i <= n; ++i) {
    const double theta = i * kPi / (n + 1);
    EXPECT_NEAR(solver.stations().theta_rad[i - 1], theta, 1e-15);
    G[i - 1] = 2 * b * (0.3 * std::sin(theta) + 0.05 * std::sin(3 * theta) - 0.02 * std::sin(8 * theta));
  }
  EXPECT_LT((solver.fourier_coefficients(G) - expected).lpNorm<Eigen::Infinity>(), kTolerance);
}

// circulation_at evaluates eq. A.33 anywhere: with A = (0.1, -0.02, 0.03) and b = 1.2 m,
// G(pi/2) = 2b (A1 - A3) = 0.168 m (the centre: sin(pi) = 0, sin(3 pi/2) = -1),
// G(pi/6) = 2b (A1/2 + A2 sqrt(3)/2 + A3) = 2.4 (0.05 - 0.017320508 + 0.03) = 0.150431 m, and G = 0 at the tips.
TEST(FourierTools, CirculationAtKnownStationsIsTheSineSeriesByHand) {
  constexpr double kTolerance = 1e-15;
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  LinearLaw law;
  NewtonLiftingLine solver(planform.horizontal, 10, law);
  Eigen::VectorXd A(3), theta(4);
  A << 0.1, -0.02, 0.03;
  theta << kPi / 2, kPi / 6, 0.0, kPi;
  const Eigen::VectorXd G = solver.circulation_at(A, theta);
  EXPECT_NEAR(G[0], 2.4 * (0.1 - 0.03), kTolerance);
  EXPECT_NEAR(G[1], 2.4 * (0.05 - 0.02 * std::sqrt(3.0) / 2 + 0.03), kTolerance);
  EXPECT_NEAR(G[2], 0.0, kTolerance);
  EXPECT_NEAR(G[3], 0.0, 1e-15 * 2.4);
}

// Elliptic loading is a single mode: truncated to A_1 alone, the consistency equations of the elliptic
// wing still have an exact solution (uniform downwash w = A_1, uniform c_l), so solve_truncated must
// reach a zero residual with C_L = pi AR A_1 equal to the scalar equation's C_L (30 deg, past nothing:
// a_eff < 45 deg; and 60 deg, past the section law's peak).
TEST(FourierTools, OneModeTruncationSolvesTheEllipticWingExactly) {
  constexpr double kTolerance = 1e-9;  // LM stops at 1e-10 of a chord
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  FlatPlateLaw law;
  NewtonLiftingLine solver(planform.horizontal, 40, law);
  for (double degrees : {30.0, 60.0}) {
    const double exact = testing::elliptic_flat_plate_CL(deg(degrees), 8.0);
    Eigen::VectorXd A;
    const PlateSolution s = solver.solve_truncated(deg(degrees), 1, Eigen::VectorXd::Constant(1, 0.05), &A);
    ASSERT_TRUE(s.converged()) << degrees << " deg: " << to_string(s.status);
    EXPECT_LE(s.residual, 1e-10) << degrees << " deg";
    EXPECT_NEAR(s.CL, exact, kTolerance * exact) << degrees << " deg";
    EXPECT_NEAR(A[0], exact / (kPi * 8.0), kTolerance * exact) << degrees << " deg";
  }
}

// A regularised answer against the test's own truncated-Fourier least squares. Rectangular AR 6
// (b = 1.2 m, c = 0.2 m) at 70 deg is flagged resolution-dependent (docs/lifting-line.md, section 5), so
// the sweep returns the regularised answer: the circulation restricted to T = 9 sine modes and fitted
// to the consistency equations at the n = 80 stations in the least-squares sense. The same problem is
// written out here from the equations, not from the library:
//   theta_i = i pi / 81,  G_i = 2b sum_m A_m sin(m theta_i),  w_i = sum_m m A_m sin(m theta_i) / sin(theta_i),
//   R_i = G_i - (c/2) pi sin(2 atan2(sin a - w_i, cos a))          (eqs. A.33, A.38, A.42, A.43),
// minimised over A by Levenberg-Marquardt with a central-difference Jacobian, followed from A = 0 at
// 0 deg in 1 deg steps, each from the last answer (the library predicts by secant extrapolation).
// C_L = (1/S) sum_i (b/2) sin(theta_i) (pi/81) c c_l,i. Both stop at stationarity (the library at
// |J^T R| <= 1e-10 |J| |R|, this solve at 1e-12 with a Jacobian good to ~1e-9), so they agree to 1e-7.
TEST(RegularisedAnswer, EqualsAnIndependentTruncatedFourierLeastSquaresSolve) {
  constexpr double kTolerance = 1e-7;
  constexpr int n = 80, T = 9;
  constexpr double b = 1.2, c = 0.2, S = b * c;
  const double alpha = deg(70);
  const geometry::Planform planform = shipped_planform("rectangular_ar6");
  FlatPlateLaw law;
  // The 1 deg sweep of docs/lifting-line.md, section 5 (a sparser grid can change which angles are flagged).
  const PlateSolution library = sweep_newton(planform.horizontal, law, degrees(0, 90), SweepOptions{})[70];
  ASSERT_TRUE(library.regularised) << "70 deg is flagged on rectangular AR 6 in the 1 deg sweep";
  ASSERT_TRUE(library.converged());

  Eigen::VectorXd theta(n);
  for (int i = 0; i < n; ++i) theta[i] = (i + 1) * kPi / (n + 1);
  auto residual = [&](double a, const Eigen::VectorXd& A) {
    Eigen::VectorXd R(n);
    for (int i = 0; i < n; ++i) {
      double G = 0, w = 0;
      for (int m = 1; m <= T; ++m) {
        G += 2 * b * A[m - 1] * std::sin(m * theta[i]);
        w += m * A[m - 1] * std::sin(m * theta[i]) / std::sin(theta[i]);
      }
      R[i] = G - 0.5 * c * kPi * std::sin(2 * std::atan2(std::sin(a) - w, std::cos(a)));
    }
    return R;
  };
  auto jacobian = [&](double a, const Eigen::VectorXd& A) {
    constexpr double kStep = 1e-7;
    Eigen::MatrixXd J(n, T);
    for (int m = 0; m < T; ++m) {
      Eigen::VectorXd plus = A, minus = A;
      plus[m] += kStep;
      minus[m] -= kStep;
      J.col(m) = (residual(a, plus) - residual(a, minus)) / (2 * kStep);
    }
    return J;
  };
  Eigen::VectorXd A = Eigen::VectorXd::Zero(T);
  for (int d = 1; d <= 70; ++d) {
    const double a = deg(d);
    double damping = 1e-3;
    for (int iteration = 0; iteration < 300; ++iteration) {
      const Eigen::VectorXd R = residual(a, A);
      const Eigen::MatrixXd J = jacobian(a, A);
      const Eigen::VectorXd gradient = J.transpose() * R;
      if (gradient.lpNorm<Eigen::Infinity>() <= 1e-12 * J.norm() * R.norm() || R.norm() < 1e-14) break;
      Eigen::MatrixXd H = J.transpose() * J;
      bool accepted = false;
      for (int k = 0; k < 30 && !accepted; ++k) {
        Eigen::MatrixXd damped = H;
        damped.diagonal() *= 1.0 + damping;
        const Eigen::VectorXd trial = A - damped.ldlt().solve(gradient);
        if (residual(a, trial).squaredNorm() < R.squaredNorm()) {
          A = trial;
          damping = std::max(damping / 3, 1e-15);
          accepted = true;
        } else {
          damping *= 4;
        }
      }
      if (!accepted) break;  // no decrease at any damping: stationary to working precision
    }
  }
  const Eigen::VectorXd R = residual(alpha, A);
  double CL = 0;
  for (int i = 0; i < n; ++i) {
    double w = 0;
    for (int m = 1; m <= T; ++m) w += m * A[m - 1] * std::sin(m * theta[i]) / std::sin(theta[i]);
    const double weight = 0.5 * b * std::sin(theta[i]) * kPi / (n + 1);
    CL += weight * c * kPi * std::sin(2 * std::atan2(std::sin(alpha) - w, std::cos(alpha))) / S;
  }
  EXPECT_NEAR(library.CL, CL, kTolerance * CL);
  const Eigen::VectorXd library_A = NewtonLiftingLine(planform.horizontal, n, law).fourier_coefficients(library.G_m);
  EXPECT_LT((library_A.head(T) - A).lpNorm<Eigen::Infinity>(), kTolerance * A.lpNorm<Eigen::Infinity>());
  EXPECT_LT(library_A.tail(n - T).lpNorm<Eigen::Infinity>(), 1e-14) << "no mode above T";
  EXPECT_NEAR(library.residual, R.lpNorm<Eigen::Infinity>() / c, 1e-6) << "the least-squares residual max |R_i| / c";
  EXPECT_GT(library.residual, 0.01) << "a least-squares answer, not a solution of all 80 equations";
}

// --- The structured path at large n (docs/lifting-line.md, section 3, "Large n") -----------------

/// A straight-tapered wing, 1.2 m span, root chord 0.3 m, tip chords 0.12 m (symmetric) or, with
/// `asymmetric`, 0.12 m at the port tip and 0.2 m at the starboard one.
geometry::Plate tapered_plate(bool asymmetric) {
  geometry::Surface s;
  s.name = "wing";
  s.stations = {{-0.6, 0.05, 0.12}, {0.0, 0.0, 0.3}, {0.6, asymmetric ? 0.03 : 0.05, asymmetric ? 0.2 : 0.12}};
  geometry::Plate p;
  p.surfaces = {s};
  return p;
}

TEST(StructuredPath, MulthoppsClosedFormDownwashEqualsTheProductForm) {
  // The product S diag(m) S sums n terms of size up to n: its rounding is ~ n eps of the largest entry.
  constexpr double kRoundingOfTheProduct = 1e-13;
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  NewtonOptions dense, structured;
  dense.path = NewtonPath::kDense;
  structured.path = NewtonPath::kStructured;
  for (const geometry::Plate* plate : planform.plates()) {
    for (int n : {9, 24, 81, 200}) {
      const NewtonLiftingLine product(*plate, n, law, dense), closed(*plate, n, law, structured);
      ASSERT_FALSE(product.uses_structured_path());
      ASSERT_TRUE(closed.uses_structured_path());
      const Eigen::MatrixXd& D = product.downwash_operator();
      EXPECT_LT((closed.downwash_operator() - D).lpNorm<Eigen::Infinity>(), kRoundingOfTheProduct * D.lpNorm<Eigen::Infinity>())
          << n << " stations";
    }
  }
}

TEST(StructuredPath, FourierCoefficientsBySineTransformEqualTheMatrixProduct) {
  constexpr double kRounding = 1e-14;  // an FFT of length 2(n+1) against n-term dot products
  const geometry::Planform planform = shipped_planform("nexus");
  FlatPlateLaw law;
  NewtonOptions dense, structured;
  dense.path = NewtonPath::kDense;
  structured.path = NewtonPath::kStructured;
  for (int n : {20, 81, 200}) {
    const NewtonLiftingLine a(*planform.vertical, n, law, dense), b(*planform.vertical, n, law, structured);
    const Eigen::VectorXd G = a.solve(deg(10), Eigen::VectorXd::Zero(n)).G_m;
    const Eigen::VectorXd A = a.fourier_coefficients(G);
    EXPECT_LT((b.fourier_coefficients(G) - A).lpNorm<Eigen::Infinity>(), kRounding * A.lpNorm<Eigen::Infinity>()) << n;
  }
}

TEST(StructuredPath, AgreesWithTheDensePathWithinTheSolverTolerance) {
  // Both paths stop at max |R_i| <= 1e-10 mean chords; before the section law's peak every eigenvalue
  // of J is >= 1 (docs/lifting-line.md, section 4), so their answers differ by a few times that.
  constexpr double kAgreement = 1e-8;  // relative to the largest circulation, and on C_L and C_N
  constexpr int kStations = 160;
  const geometry::Planform nexus = shipped_planform("nexus");
  const geometry::Planform rectangular = shipped_planform("rectangular_ar6");
  const geometry::Planform elliptic = shipped_planform("elliptic_ar8");
  const geometry::Plate tapered = tapered_plate(false), skewed = tapered_plate(true);
  const struct {
    const char* name;
    const geometry::Plate* plate;
    bool symmetric;
  } cases[] = {{"rectangular AR 6", &rectangular.horizontal, true},
               {"elliptic AR 8", &elliptic.horizontal, true},
               {"tapered", &tapered, true},
               {"asymmetric taper", &skewed, false},
               {"Nexus horizontal", &nexus.horizontal, true},
               {"Nexus vertical", &*nexus.vertical, false}};
  FlatPlateLaw law;
  for (const auto& c : cases) {
    SweepOptions dense, structured;
    dense.stations = structured.stations = kStations;
    dense.check_resolution = structured.check_resolution = false;
    dense.regularise = structured.regularise = false;
    dense.newton.path = NewtonPath::kDense;
    structured.newton.path = NewtonPath::kStructured;
    EXPECT_EQ(NewtonLiftingLine(*c.plate, kStations, law, structured.newton).uses_symmetry(), c.symmetric) << c.name;
    const auto a = sweep_newton(*c.plate, law, degrees(0, 40, 5), dense);
    const auto b = sweep_newton(*c.plate, law, degrees(0, 40, 5), structured);
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(a[i].converged() && b[i].converged()) << c.name << " at index " << i;
      EXPECT_EQ(b[i].dense_fallbacks, 0) << c.name << ": GMRES solved every step before the peak";
      EXPECT_EQ(b[i].krylov_steps, b[i].iterations) << c.name << ": every step before the peak is GMRES's";
      EXPECT_EQ(a[i].krylov_steps, 0) << c.name << ": the dense path takes no GMRES step";
      const double G_scale = std::max(a[i].G_m.lpNorm<Eigen::Infinity>(), 1e-3);
      EXPECT_LT((a[i].G_m - b[i].G_m).lpNorm<Eigen::Infinity>(), kAgreement * G_scale) << c.name << " " << i;
      EXPECT_NEAR(a[i].CL, b[i].CL, kAgreement * std::max(std::abs(a[i].CL), 1e-3)) << c.name << " " << i;
      EXPECT_NEAR(a[i].CN, b[i].CN, kAgreement * std::max(std::abs(a[i].CN), 1e-3)) << c.name << " " << i;
    }
  }
}

TEST(StructuredPath, TakesOverAboveTheDenseStationLimitsOnly) {
  const geometry::Planform nexus = shipped_planform("nexus");
  const geometry::Planform rectangular = shipped_planform("rectangular_ar6");
  FlatPlateLaw law;
  EXPECT_FALSE(NewtonLiftingLine(*nexus.vertical, kDenseStationLimit, law).uses_structured_path());
  EXPECT_TRUE(NewtonLiftingLine(*nexus.vertical, kDenseStationLimit + 1, law).uses_structured_path());
  EXPECT_FALSE(NewtonLiftingLine(rectangular.horizontal, kDenseStationLimitSymmetric, law).uses_structured_path());
  EXPECT_TRUE(NewtonLiftingLine(rectangular.horizontal, kDenseStationLimitSymmetric + 1, law).uses_structured_path());
}

TEST(StructuredPath, EllipticWingEqualsTheOneEquationSolutionOnTheStructuredPath) {
  constexpr double kRelativeTolerance = 1e-6;  // as KnownAnswers.EllipticWingEqualsTheOneEquationSolutionAtEveryAngle
  const geometry::Planform planform = shipped_planform("elliptic_ar8");
  const double AR = planform.horizontal.aspect_ratio();
  FlatPlateLaw law;
  SweepOptions options;
  options.stations = 500;  // and the check at 250, both on the structured path
  options.newton.path = NewtonPath::kStructured;
  const auto sweep = sweep_newton(planform.horizontal, law, degrees(1, 89, 4), options);
  for (const PlateSolution& s : sweep) {
    const EllipticWingAnswer exact = elliptic_wing_flat_plate(s.alpha_rad, AR);
    ASSERT_TRUE(exact.on_branch);
    EXPECT_TRUE(s.converged());
    EXPECT_FALSE(s.regularised);
    EXPECT_FALSE(s.resolution_dependent);
    EXPECT_NEAR(s.CL, exact.CL, kRelativeTolerance * std::abs(exact.CL)) << "alpha = " << s.alpha_rad * 180 / kPi;
  }
}

TEST(StructuredPath, LinearLawReproducesGlauertsRectangularLiftSlopes) {
  constexpr double kRelativeTolerance = kGlauertSlopeRelativeTolerance;
  constexpr double kSmallAngle = kGlauertSmallAngle_rad;
  LinearLaw law;
  NewtonOptions structured;
  structured.path = NewtonPath::kStructured;
  for (const auto& c : kGlauertRectangularSlopes) {
    const geometry::Planform planform = shipped_planform(c.file);
    for (int n : {200, 1000}) {
      NewtonLiftingLine solver(planform.horizontal, n, law, structured);
      const PlateSolution s = solver.solve(kSmallAngle, Eigen::VectorXd::Zero(n));
      ASSERT_TRUE(s.converged());
      EXPECT_EQ(s.dense_fallbacks, 0);
      EXPECT_GT(s.krylov_steps, 0) << c.file << " " << n << ": the structured path's own steps";
      EXPECT_EQ(s.krylov_steps, s.iterations) << c.file << " " << n;
      EXPECT_NEAR(s.CL / kSmallAngle, c.slope_per_rad, kRelativeTolerance * c.slope_per_rad) << c.file << " " << n;
    }
  }
}

}  // namespace
}  // namespace aerobat::aero
