// The lifting-line solvers' options validate themselves (docs/conventions.md, "Options"), and the
// solvers call it: a library caller gets the InputError naming the field, not an assertion or a hang.
#include <gtest/gtest.h>

#include <limits>

#include "aerobat/aero/coefficients.h"
#include "aerobat/aero/multi_surface.h"
#include "aerobat/aero/newton_solver.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/aero/thesis_solver.h"
#include "test_support.h"
#include "validation_support.h"

namespace aerobat::aero {
namespace {

using testing::accepts;
using testing::rejects;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(NewtonOptions, TheDefaultsValidateAndEachRuleNamesItsField) {
  EXPECT_TRUE(accepts(NewtonOptions{}));
  NewtonOptions o;
  o.tolerance = 0.0;
  EXPECT_TRUE(rejects(o, "tolerance", "0"));
  o = {};
  o.tolerance = 1.0;
  EXPECT_TRUE(rejects(o, "tolerance", "1"));
  o = {};
  o.max_iterations = 0;
  EXPECT_TRUE(rejects(o, "max_iterations", "0"));
  o = {};
  o.max_backtracks = -1;
  EXPECT_TRUE(rejects(o, "max_backtracks", "-1"));
  o = {};
  o.max_backtracks = 0;
  EXPECT_TRUE(accepts(o)) << "no halving: a full Newton step or none";
  o.reuse_contraction = 1.5;
  EXPECT_TRUE(rejects(o, "reuse_contraction", "1.5"));
  o.reuse_contraction = kNaN;
  EXPECT_TRUE(rejects(o, "reuse_contraction", "nan"));
}

TEST(NewtonOptions, BothLiftingLinesRefuseAnOutOfRangeToleranceNamingTheField) {
  const geometry::Planform& planform = testing::nexus();
  const FlatPlateLaw law;
  NewtonOptions o;
  o.tolerance = -1e-10;
  try {
    NewtonLiftingLine(planform.horizontal, 20, law, o);
    ADD_FAILURE() << "NewtonLiftingLine accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tolerance");
    EXPECT_EQ(e.value(), "-1e-10");
  }
  EXPECT_THROW(MultiSurfaceLiftingLine(planform.horizontal, 20, law, o), InputError);
}

TEST(ThesisOptions, TheDefaultsValidateAndEachRuleNamesItsField) {
  EXPECT_TRUE(accepts(ThesisOptions{}));
  ThesisOptions o;
  o.stations = geometry::kMinSolverStations - 1;
  EXPECT_TRUE(rejects(o, "stations", "7"));
  o.stations = geometry::kMaxSolverStations + 1;
  EXPECT_TRUE(accepts(o)) << "the largest even count made odd (Simpson's rule) is the thesis solver's own";
  o.stations = geometry::kMaxSolverStations + 2;
  EXPECT_TRUE(rejects(o, "stations", "2002"));
  o = {};
  o.fourier_terms = 0;
  EXPECT_TRUE(rejects(o, "fourier_terms", "0"));
  o.fourier_terms = o.stations + 1;
  EXPECT_TRUE(rejects(o, "fourier_terms", "82")) << "more terms than stations";
  o = {};
  o.relaxation = 0.0;
  EXPECT_TRUE(rejects(o, "relaxation", "0"));
  o.relaxation = 1.0;
  EXPECT_TRUE(accepts(o)) << "k_d = 1: the consistent circulation itself";
  o = {};
  o.residual_tolerance = 0.0;
  EXPECT_TRUE(rejects(o, "residual_tolerance", "0"));
  o = {};
  o.marginal_tolerance = -1e-4;
  EXPECT_TRUE(rejects(o, "marginal_tolerance", "-0.0001"));
  o.marginal_tolerance = 0.0;
  EXPECT_TRUE(accepts(o)) << "0: the marginal-gain rule off";
  o.max_iterations = 0;
  EXPECT_TRUE(rejects(o, "max_iterations", "0"));
}

TEST(ThesisOptions, TheThesisSolverRefusesMoreFourierTermsThanStationsAsInputNotAsABug) {
  ThesisOptions o;
  o.stations = 9;
  o.fourier_terms = 10;
  try {
    ThesisLiftingLine(testing::nexus().horizontal, FlatPlateLaw{}, o);
    ADD_FAILURE() << "ThesisLiftingLine accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "fourier_terms");
    EXPECT_EQ(e.value(), "10");
  }
}

TEST(SweepOptions, TheDefaultsValidateAndEachRuleNamesItsFieldTheNewtonOptionsUnderNewton) {
  EXPECT_TRUE(accepts(SweepOptions{}));
  SweepOptions o;
  o.stations = 4;
  EXPECT_TRUE(rejects(o, "stations", "4"));
  o = {};
  o.newton.max_iterations = 0;
  EXPECT_TRUE(rejects(o, "newton.max_iterations", "0"));
  o = {};
  o.resolution_tolerance = 0.0;
  EXPECT_TRUE(rejects(o, "resolution_tolerance", "0"));
  o = {};
  o.regularised_terms = 0;
  EXPECT_TRUE(rejects(o, "regularised_terms", "0"));
  o.regularised_terms = o.stations + 1;
  EXPECT_TRUE(accepts(o)) << "at most `stations` are used: a report's -n below the planform's terms is fine";
  o = {};
  o.max_continuation_step_rad = 0.0;
  EXPECT_TRUE(rejects(o, "max_continuation_step_rad", "0"));
  o.max_continuation_step_rad = kNaN;
  EXPECT_TRUE(rejects(o, "max_continuation_step_rad", "nan"));
}

TEST(SweepOptions, EverySweepRefusesAZeroContinuationStepInsteadOfLoopingForever) {
  const geometry::Plate& plate = testing::nexus().horizontal;
  const FlatPlateLaw law;
  SweepOptions o;
  o.max_continuation_step_rad = 0.0;
  EXPECT_THROW(sweep_newton(plate, law, {0.1}, o), InputError);
  EXPECT_THROW(sweep_multi_surface(plate, law, {0.1}, o), InputError);
}

TEST(SolverSettings, TheDefaultsValidateAndEachRuleNamesItsField) {
  EXPECT_TRUE(accepts(geometry::SolverSettings{}));
  geometry::SolverSettings s;
  s.stations = geometry::kMinSolverStations - 1;
  EXPECT_TRUE(rejects(s, "stations", "7"));
  s.stations = geometry::kMaxSolverStations + 1;
  EXPECT_TRUE(rejects(s, "stations", "2001"));
  s = {};
  s.fourier_terms = 0;
  EXPECT_TRUE(rejects(s, "fourier_terms", "0"));
  s = {};
  s.regularised_terms = s.stations + 1;
  EXPECT_TRUE(rejects(s, "regularised_terms", "81"));
}

TEST(SolverSettings, FittingAPlanformBuiltInCodeRefusesItsBadSettingsUnderSolver) {
  geometry::Planform planform = testing::nexus();
  planform.solver.stations = 2;
  try {
    fit_planform(planform);
    ADD_FAILURE() << "fit_planform accepted 2 stations";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "solver.stations");
    EXPECT_EQ(e.value(), "2");
  }
}

}  // namespace
}  // namespace aerobat::aero
