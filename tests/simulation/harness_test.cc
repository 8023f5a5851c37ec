// The fidelity harness: outcome classes, the numerical status of a run, the net-moment premise, the
// rate-term factors, the critical-factor search and the thesis's coordinated hover to hover.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <type_traits>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/backstepping.h"
#include "aerobat/control/lookup.h"
#include "aerobat/control/trajectory.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/error.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/critical_rate.h"
#include "aerobat/simulation/outcome.h"
#include "aerobat/simulation/scenario.h"
#include "closed_loop_support.h"
#include "test_support.h"

namespace aerobat::simulation {
namespace {

using testing::source_path;

using testing::nexus;
using testing::nexus_constants;

Scenario shipped(const std::string& name) { return load_scenario(source_path("data/scenarios/" + name + ".yaml")); }

// --- Outcome classes ------------------------------------------------------------------------------

TEST(Outcome, DefaultThresholdsScaleWithTheSpanAndTheThrustLimit) {
  constexpr double kTolerance = 1e-12;
  const OutcomeThresholds t = OutcomeThresholds{}.resolve(nexus());
  const double span_m = nexus().horizontal.span_m();
  EXPECT_NEAR(*t.tracked_rms_position_m, 0.25 * span_m, kTolerance);
  EXPECT_NEAR(*t.lost_position_m, 50.0 * span_m, kTolerance);
  EXPECT_NEAR(moment_authority_Nm(nexus()), nexus().propeller->max_thrust_N * 0.5 * span_m, kTolerance);
  geometry::Planform doubled = nexus();
  for (geometry::Surface& s : doubled.horizontal.surfaces) {
    for (geometry::Station& st : s.stations) st.span_m *= 2.0;
  }
  EXPECT_NEAR(*OutcomeThresholds{}.resolve(doubled).tracked_rms_position_m, 0.5 * span_m, kTolerance);
  OutcomeThresholds given;
  given.tracked_rms_position_m = 0.7;
  EXPECT_EQ(*given.resolve(nexus()).tracked_rms_position_m, 0.7) << "a given threshold is kept";
}

TEST(Outcome, AThresholdThatIsNotPositiveIsRejectedByName) {
  OutcomeThresholds t;
  t.lost_attitude_s = -1.0;
  try {
    t.resolve(nexus());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outcome.lost_attitude_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_outcome("flown", "outcome"), InputError);
  EXPECT_EQ(parse_outcome("lost", "outcome"), Outcome::kLost);
}

TEST(ClosedLoop, AnAttitudeErrorAboveNinetyDegreesForLongerThanTheBoundIsLost) {
  Scenario s = shipped("four_point_hover_beta");
  s.options.duration_s = 1.0;
  s.options.initial_attitude_offset_B_rad = Eigen::Vector3d(0.0, 0.0, testing::deg(170.0));
  s.outcome.lost_attitude_s = 0.02;  // shorter than the controller needs to turn 80 deg back
  const RunSummary r = run_scenario(s, nullptr);
  ASSERT_EQ(r.outcome, Outcome::kLost) << r.result.reason;
  EXPECT_NE(r.result.reason.find("attitude error above 90 deg"), std::string::npos) << r.result.reason;
  EXPECT_LT(r.result.stopped_at_s, 0.1);
  Scenario patient = s;
  patient.outcome.lost_attitude_s = 5.0;
  EXPECT_EQ(run_scenario(patient, nullptr).result.reason.find("attitude error above 90 deg"), std::string::npos)
      << "with a longer bound the same start is not lost by attitude";
}

TEST(ClosedLoop, ACompletedRunOutsideTheTrackedThresholdsIsDegraded) {
  Scenario s = shipped("four_point_hover_beta");
  s.options.duration_s = 8.0;
  const RunSummary tracked = run_scenario(s, nullptr);
  ASSERT_EQ(tracked.outcome, Outcome::kTracked);
  s.outcome.tracked_rms_position_m = 0.5 * tracked.rms_position_error_after_transient_m;
  const RunSummary degraded = run_scenario(s, nullptr);
  EXPECT_EQ(degraded.outcome, Outcome::kDegraded);
  EXPECT_TRUE(degraded.result.completed());
}

// --- The numerical status of a run ----------------------------------------------------------------

/// An aerodynamic model that throws once the speed exceeds a bound: a NumericalError (a computation
/// that blew up) or an InputError (which inside a run can only be a bug).
template <typename Error>
class ThrowingModel final : public dynamics::AeroModel {
 public:
  dynamics::Wrench wrench(const Eigen::Vector3d&, const Eigen::Vector3d&, double) const override {
    if constexpr (std::is_same_v<Error, InputError>) {
      throw InputError("", 0, "test", "an input error raised inside a run");
    } else {
      throw NumericalError("a numerical error raised inside a run");
    }
  }
  const char* name() const override { return "throwing"; }
};

template <typename Error>
ClosedLoopResult run_with_throwing_plant() {
  const dynamics::Vehicle plant(nexus(), std::make_shared<ThrowingModel<Error>>());
  control::BacksteppingController controller = testing::nexus_controller(plant);
  const auto trajectory = control::four_point_hover_trajectory(Eigen::Vector3d(0, 0, -5), 4.0, 5.0);
  Estimator estimator(EstimatorNoise{});
  ClosedLoopOptions options;
  options.duration_s = 0.01;
  return run_closed_loop(plant, controller, *trajectory, estimator, options, {});
}

TEST(ClosedLoop, ANumericalErrorInThePlantIsADivergenceNotAnException) {
  const ClosedLoopResult r = run_with_throwing_plant<NumericalError>();
  EXPECT_EQ(r.termination, Termination::kDiverged);
  EXPECT_NE(r.reason.find("a numerical error raised inside a run"), std::string::npos) << r.reason;
}

TEST(ClosedLoop, AnInputErrorRaisedInsideARunIsABugAndPropagates) {
  EXPECT_THROW(run_with_throwing_plant<InputError>(), InputError);
}

TEST(ClosedLoop, ARunWithNoStepOrTooManyStepsIsRefusedBeforeItStarts) {
  Scenario s = shipped("four_point_hover_beta");
  s.options.dt_s = 1e-3;
  s.options.duration_s = 1e-12;
  EXPECT_THROW(run_scenario(s, nullptr), InputError);
  s.options.dt_s = 1e-300;
  s.options.duration_s = 1.0;
  EXPECT_THROW(run_scenario(s, nullptr), InputError);
}

// --- The moment premise and the rate-term factors -------------------------------------------------

TEST(Vehicle, UnderTheNetPremiseTheAirframeMomentIsCancelledAndItsForcesAct) {
  constexpr double kTolerance = 1e-15;
  auto fs = std::make_shared<dynamics::FiniteSectionModel>(nexus_constants(), nexus().mass->cg_B_m);
  dynamics::VehicleOptions net, unmodelled;
  net.moment = dynamics::MomentPremise::kNet;
  unmodelled.moment = dynamics::MomentPremise::kAirframeUnmodelled;
  const dynamics::Vehicle a(nexus(), fs, net), b(nexus(), fs, unmodelled);
  dynamics::RigidBodyState s;
  s.v_B_mps = Eigen::Vector3d(6.0, 0.4, 0.9);
  s.w_B_radps = Eigen::Vector3d(0.3, -0.8, 0.5);
  const dynamics::Inputs in{1.2, Eigen::Vector3d(0.01, -0.02, 0.03)};
  const dynamics::Wrench wa = a.applied_wrench(s, in), wb = b.applied_wrench(s, in);
  EXPECT_LT((wa.moment_B_Nm - in.moment_B_Nm).norm(), kTolerance) << "net: the body moment is the commanded one";
  EXPECT_LT((wa.force_B_N - wb.force_B_N).norm(), kTolerance) << "the premise does not touch the forces";
  const Eigen::Vector3d airframe = fs->wrench(s.v_B_mps, s.w_B_radps, b.propeller().wake_velocity_mps(1.2, 6.0)).moment_B_Nm;
  EXPECT_LT((wb.moment_B_Nm - in.moment_B_Nm - airframe).norm(), kTolerance);
  EXPECT_GT(airframe.norm(), 1e-3) << "the test needs an airframe moment to cancel";
}

/// One horizontal strip of constant K at p (from the CG, the CG at the origin), with a fraction f in the wash.
aero::AerodynamicConstants one_strip(const Eigen::Vector3d& p, double chord_m, double width_m, double k_F, double f) {
  aero::AerodynamicConstants c;
  c.air_density_kg_m3 = 1.2;
  aero::Strip s;
  s.plate = geometry::PlateKind::kHorizontal;
  s.x_quarter_chord_m = p.x();
  s.span_m = p.y();
  s.offset_m = p.z();
  s.chord_m = chord_m;
  s.width_m = width_m;
  s.k_F = k_F;
  s.k_cl = 0.5 * k_F;
  s.wake_fraction = f;
  c.strips = {s};
  return c;
}

TEST(FiniteSectionModel, RateFactorsScaleTheRateTermOfEachPartOfAStripAsComputedByHand) {
  constexpr double kTolerance = 1e-13;
  const Eigen::Vector3d p(-0.6, 0.15, 0.02), v(4.0, 0.3, 0.7), w(0.4, -1.1, 0.6);
  const double chord = 0.14, width = 0.05, k_F = 5.2, f = 0.3, wake = 7.0, eps_in = 0.25, eps_out = 0.8;
  dynamics::FiniteSectionOptions o;
  o.rate_factor_in_wash = eps_in;
  o.rate_factor_out_of_wash = eps_out;
  const dynamics::FiniteSectionModel model(one_strip(p, chord, width, k_F, f), Eigen::Vector3d::Zero(), o);
  // By hand (eq. 2.15 with the factors): K = rho/2 c dy k_F; u = v + eps w x p; the part in the wash sees
  // u_x + v_p; F_z = -K [f |(u_in,x + v_p, u_in,z)| u_in,z + (1 - f) |(u_out,x, u_out,z)| u_out,z].
  const double K = 0.5 * 1.2 * chord * width * k_F;
  const Eigen::Vector3d wxp = w.cross(p);
  const Eigen::Vector3d u_in = v + eps_in * wxp, u_out = v + eps_out * wxp;
  const double F = -K * (f * std::hypot(u_in.x() + wake, u_in.z()) * u_in.z() +
                         (1.0 - f) * std::hypot(u_out.x(), u_out.z()) * u_out.z());
  const dynamics::Wrench got = model.wrench(v, w, wake);
  EXPECT_NEAR(got.force_B_N.z(), F, kTolerance);
  EXPECT_NEAR(got.moment_B_Nm.x(), p.y() * F, kTolerance);
  EXPECT_NEAR(got.moment_B_Nm.y(), -p.x() * F, kTolerance);
  // Factors 1, 1 are eq. 2.15 as written; 0, 0 the simple model's force with the strip's K split by f.
  const dynamics::FiniteSectionModel full(one_strip(p, chord, width, k_F, f), Eigen::Vector3d::Zero());
  dynamics::FiniteSectionOptions one;
  one.rate_factor_in_wash = one.rate_factor_out_of_wash = 1.0;
  EXPECT_EQ(dynamics::FiniteSectionModel(one_strip(p, chord, width, k_F, f), Eigen::Vector3d::Zero(), one)
                .wrench(v, w, wake)
                .force_B_N,
            full.wrench(v, w, wake).force_B_N);
  dynamics::FiniteSectionOptions zero;
  zero.rate_factor_in_wash = zero.rate_factor_out_of_wash = 0.0;
  aero::SimpleModelConstants k;
  k.k_h_kg_m = (1.0 - f) * K;
  k.k_hp_kg_m = f * K;
  const dynamics::SimpleModel simple(k);
  EXPECT_NEAR(dynamics::FiniteSectionModel(one_strip(p, chord, width, k_F, f), Eigen::Vector3d::Zero(), zero)
                  .wrench(v, w, wake)
                  .force_B_N.z(),
              simple.wrench(v, w, wake).force_B_N.z(), kTolerance);
}

TEST(FiniteSectionModel, ARateFactorOutsideTheUnitIntervalIsRejected) {
  dynamics::FiniteSectionOptions o;
  o.rate_factor_in_wash = 1.5;
  EXPECT_THROW(dynamics::FiniteSectionModel(nexus_constants(), nexus().mass->cg_B_m, o), InputError);
}

// --- The critical factor ----------------------------------------------------------------------------

TEST(CriticalRate, TheBracketAgreesWithItsOwnRunsAndIsNarrowerThanTheTolerance) {
  Scenario s = shipped("four_point_hover_beta");
  s.planform_path = source_path("planforms/nexus_thesis_mass.yaml");
  s.plant = PlantKind::kFiniteSection;
  s.options.duration_s = 12.0;
  CriticalRateSpec spec;
  spec.coarse_grid = {0.0, 0.5, 1.0};
  spec.tolerance = 0.05;
  const auto results = run_critical_rate({{CompareCase{s, CompareOption::kNominal, {}, ""}, RateTermMask::kBoth}}, spec, 2);
  ASSERT_EQ(results.size(), 1u);
  const CriticalRateResult& r = results[0];
  ASSERT_EQ(r.status, "bracketed") << "the thesis-mass four-point hover is tracked at 0 and not at 1";
  EXPECT_LE(r.critical - r.last_tracked, spec.tolerance * (1 + 1e-9));
  // The runs at the bracket's ends are among the points, with the classes the bracket says.
  bool saw_lower = false, saw_upper = false;
  for (const CompareRow& p : r.points) {
    EXPECT_EQ(p.rate_factor_in_wash, p.rate_factor_out_of_wash) << "mask both";
    if (p.rate_factor_in_wash == r.last_tracked) saw_lower = p.summary.outcome == Outcome::kTracked;
    if (p.rate_factor_in_wash == r.critical) saw_upper = p.summary.outcome != Outcome::kTracked;
  }
  EXPECT_TRUE(saw_lower && saw_upper);
  EXPECT_EQ(r.points.size(), 3u + static_cast<std::size_t>(std::ceil(std::log2(0.5 / spec.tolerance))));
}

TEST(CriticalRate, AGridThatDoesNotIncreaseWithinTheUnitIntervalIsRejected) {
  CriticalRateSpec spec;
  spec.coarse_grid = {0.0, 0.5, 0.5};
  EXPECT_THROW(spec.validate(), InputError);
  spec.coarse_grid = {0.0, 1.5};
  EXPECT_THROW(spec.validate(), InputError);
  spec.coarse_grid = {0.0, 1.0};
  spec.tolerance = 0.0;
  EXPECT_THROW(spec.validate(), InputError);
  EXPECT_THROW(parse_rate_term_mask("tail", "--mask"), InputError);
}

// --- The thesis's coordinated hover to hover (fig. 5-5/5-6) --------------------------------------

TEST(Lookup, IdentityFrameDerivativesMatchCentralDifferencesAndItsBodyXZEquationsHold) {
  constexpr double kStep = 1e-4, kFirst = 1e-6, kSecond = 1e-4;
  const aero::AerodynamicConstants& c = nexus_constants();
  const control::ForceModel m{c.simple, nexus().air_density_kg_m3, nexus().propeller->disc_area_m2(), nexus().mass->mass_kg};
  // A slow, decelerating, climbing drift with analytic derivatives, below the identity frame's speed.
  auto request = [&](double t) {
    control::LookupRequest r;
    const double g = dynamics::kStandardGravity_mps2;
    r.velocity_I_mps = {Eigen::Vector3d(0.3 * std::cos(t), 0.1 * std::sin(t), -0.05 * t),
                        Eigen::Vector3d(-0.3 * std::sin(t), 0.1 * std::cos(t), -0.05),
                        Eigen::Vector3d(-0.3 * std::cos(t), -0.1 * std::sin(t), 0.0)};
    r.force_I_N = {m.mass_kg * Eigen::Vector3d(0.4 * std::sin(t), 0.2, -g + 0.3 * std::cos(t)),
                   m.mass_kg * Eigen::Vector3d(0.4 * std::cos(t), 0.0, -0.3 * std::sin(t)),
                   m.mass_kg * Eigen::Vector3d(-0.4 * std::sin(t), 0.0, -0.3 * std::cos(t))};
    return r;
  };
  for (double t : {0.0, 0.8, 2.1}) {
    control::CoordinatedLookup rule(1.0);
    rule.lookup(request(t - 2 * kStep), m);
    const control::LookupResult minus = rule.lookup(request(t - kStep), m);
    const control::LookupResult at = rule.lookup(request(t), m);
    const control::LookupResult plus = rule.lookup(request(t + kStep), m);
    ASSERT_TRUE(at.converged && !at.fallback);
    EXPECT_LT(((plus.R_d - minus.R_d) / (2 * kStep) - at.R_d_dot).norm(), kFirst);
    EXPECT_LT(((plus.R_d - 2 * at.R_d + minus.R_d) / (kStep * kStep) - at.R_d_ddot).norm(), kSecond);
    EXPECT_NEAR((plus.T_d - minus.T_d) / (2 * kStep), at.T_d_dot, kFirst);
    EXPECT_NEAR((plus.T_d - 2 * at.T_d + minus.T_d) / (kStep * kStep), at.T_d_ddot, kSecond);
    // R_d = R_y(alpha): body y is east; the body x and z equations hold, east is what it cannot produce.
    EXPECT_LT((at.R_d.col(1) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
    const Eigen::Vector3d u_B = at.R_d.transpose() * request(t).velocity_I_mps.value;
    const Eigen::Vector3d residual_B = m.force<double>(u_B, at.T_d) - at.R_d.transpose() * request(t).force_I_N.value;
    EXPECT_NEAR(residual_B.x(), 0.0, 1e-12);
    EXPECT_NEAR(residual_B.z(), 0.0, 1e-12);
  }
  EXPECT_THROW(control::make_lookup_rule("beta_coordinated", 1.0), InputError);
}

TEST(ClosedLoop, TheThesisCoordinatedHoverToHoverCompletesWithItsHoverAngularAccelerationRatioPinned) {
  // Regression of the thesis's fig. 5-6 comparison on the simple plant (docs/control.md): on the
  // reference, no noise, R_v the identity below 1 m/s. The ratio of the coordinated rule's peak angular
  // acceleration in hover to the beta rule's on the same trajectory, as measured when pinned.
  constexpr double kPinnedRatio = 3.754, kRelativeTolerance = 0.01;
  const RunSummary coordinated = run_scenario(shipped("hover_to_hover_coordinated_thesis"), nullptr);
  const RunSummary beta = run_scenario(shipped("hover_to_hover_beta"), nullptr);
  ASSERT_TRUE(coordinated.result.completed()) << coordinated.result.reason;
  EXPECT_EQ(coordinated.result.steps, 14000) << "the whole 14 s";
  ASSERT_TRUE(beta.result.completed()) << beta.result.reason;
  const double ratio =
      coordinated.peak_angular_acceleration_in_hover_radps2 / beta.peak_angular_acceleration_in_hover_radps2;
  EXPECT_NEAR(ratio, kPinnedRatio, kRelativeTolerance * kPinnedRatio);
}

}  // namespace
}  // namespace aerobat::simulation
