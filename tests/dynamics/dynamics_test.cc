#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aerobat/aero/coefficients.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/dynamics/integrator.h"
#include "aerobat/dynamics/trim.h"
#include "aerobat/error.h"
#include "aerobat/aero/coefficients_file.h"
#include "test_support.h"

namespace aerobat::dynamics {
namespace {

using testing::deg;
using testing::kPi;

/// No aerodynamic force at all: isolates the rigid body.
class NoAero final : public AeroModel {
 public:
  Wrench wrench(const Eigen::Vector3d&, const Eigen::Vector3d&, double) const override { return {}; }
  const char* name() const override { return "none"; }
};

using testing::nexus;
using testing::nexus_constants;

Vehicle rigid_body(const geometry::Planform& planform = nexus()) {
  return Vehicle(planform, std::make_shared<NoAero>());
}

double rotational_energy(const Vehicle& v, const RigidBodyState& s) {
  return 0.5 * s.w_B_radps.dot(v.inertia_B_kg_m2() * s.w_B_radps);
}

Eigen::Vector3d angular_momentum_I(const Vehicle& v, const RigidBodyState& s, double thrust_N) {
  return s.q_IB * (v.inertia_B_kg_m2() * s.w_B_radps + v.propeller().rotor_angular_momentum_B(thrust_N));
}

// --- Rigid body and integrator --------------------------------------------------------------------

TEST(RigidBody, TorqueFreeMotionConservesEnergyAndAngularMomentum) {
  constexpr double kRelativeTolerance = 1e-9;
  constexpr double kDuration_s = 10.0;
  const Vehicle vehicle = rigid_body();
  // With thrust the spinning rotor adds a gyroscopic torque (no work). Its momentum, 0.036 kg m^2/s at
  // hover, dominates the Nexus's own, so the nutation is fast (~30 rad/s) and needs a finer step.
  for (const auto& [thrust, kStep_s] : {std::pair{0.0, 1e-3}, std::pair{1.3, 2.5e-4}}) {
    RigidBodyState s;
    s.w_B_radps = Eigen::Vector3d(2.0, 0.7, -0.4);
    const Inputs in{thrust, Eigen::Vector3d::Zero()};
    const double E0 = rotational_energy(vehicle, s);
    const Eigen::Vector3d H0 = angular_momentum_I(vehicle, s, thrust);
    auto f = [&](double, const RigidBodyState& x) { return vehicle.derivative(x, in); };
    for (int k = 0; k < static_cast<int>(kDuration_s / kStep_s); ++k) s = rk4_step(f, k * kStep_s, s, kStep_s);
    EXPECT_NEAR(rotational_energy(vehicle, s), E0, kRelativeTolerance * E0) << "thrust " << thrust;
    EXPECT_LT((angular_momentum_I(vehicle, s, thrust) - H0).norm(), kRelativeTolerance * H0.norm()) << "thrust " << thrust;
  }
}

TEST(RigidBody, AttitudeStaysOrthogonalAfterAMillionSteps) {
  constexpr double kOrthogonality = 1e-12;
  const Vehicle vehicle = rigid_body();
  RigidBodyState s;
  s.w_B_radps = Eigen::Vector3d(5.0, -3.0, 2.0);
  const Inputs in{1.0, Eigen::Vector3d(1e-4, -2e-4, 1e-4)};
  auto f = [&](double, const RigidBodyState& x) { return vehicle.derivative(x, in); };
  for (int k = 0; k < 1000000; ++k) s = rk4_step(f, k * 1e-3, s, 1e-3);
  const Eigen::Matrix3d R = s.R_IB();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).lpNorm<Eigen::Infinity>(), kOrthogonality);
  EXPECT_NEAR(R.determinant(), 1.0, kOrthogonality);
}

TEST(RigidBody, FreeFallMatchesTheAnalyticSolution) {
  constexpr double kTolerance_m = 1e-10;  // RK4 is exact for a quadratic; rounding only
  const Vehicle vehicle = rigid_body();
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d v0_I(3.0, -1.0, -4.0);
  s.v_B_mps = s.q_IB.conjugate() * v0_I;
  auto f = [&](double, const RigidBodyState& x) { return vehicle.derivative(x, Inputs{}); };
  const double dt = 1e-2;
  for (int k = 0; k < 300; ++k) s = rk4_step(f, k * dt, s, dt);
  const double t = 3.0;
  const Eigen::Vector3d expected = v0_I * t + 0.5 * Eigen::Vector3d(0, 0, kStandardGravity_mps2) * t * t;
  EXPECT_LT((s.p_I_m - expected).norm(), kTolerance_m);
}

TEST(RigidBody, GyroscopicTermHasTheHandComputedSignAndSize) {
  // A pitch rate q with the rotor's momentum h along +x_B: J w' = -w x h = (0, 0, q h) for diagonal J,
  // so a nose-up pitch yaws the nose right for a clockwise (seen from behind) tractor propeller.
  geometry::Planform planform = nexus();
  planform.mass->inertia_B_kg_m2 = Eigen::Vector3d(9.59e-5, 1.30e-3, 1.25e-3).asDiagonal();
  const Vehicle vehicle = rigid_body(planform);
  const double T = 1.3337044, q = 0.5;
  // By hand: J_r = m D^2 / 12 = 0.0218 * 0.2032^2 / 12; n = sqrt(T / (C_T rho D^4)); w_r = 2 pi n.
  const double J_r = 0.0218 * 0.2032 * 0.2032 / 12.0;
  const double n = std::sqrt(T / (0.11 * 1.225 * std::pow(0.2032, 4)));
  const double h = J_r * 2.0 * kPi * n;
  RigidBodyState s;
  s.w_B_radps = Eigen::Vector3d(0.0, q, 0.0);
  const StateDerivative d = vehicle.derivative(s, Inputs{T, Eigen::Vector3d::Zero()});
  EXPECT_NEAR(d.w_dot_B_radps2.z(), q * h / 1.25e-3, 1e-12);
  EXPECT_GT(d.w_dot_B_radps2.z(), 0.0);
  EXPECT_NEAR(d.w_dot_B_radps2.x(), 0.0, 1e-15);
  EXPECT_NEAR(d.w_dot_B_radps2.y(), 0.0, 1e-15);
}

TEST(Integrator, AdaptiveDormandPrinceAgreesWithFineRK4OnAFlight) {
  constexpr double kTolerance_m = 1e-7;
  const Vehicle vehicle(nexus(), std::make_shared<FiniteSectionModel>(nexus_constants(), nexus().mass->cg_B_m));
  RigidBodyState s0;
  s0.v_B_mps = Eigen::Vector3d(5.0, 0.2, 0.5);
  s0.w_B_radps = Eigen::Vector3d(0.3, 0.2, -0.1);
  const Inputs in{0.4, Eigen::Vector3d(0.0, -0.2, 0.0)};
  auto f = [&](double, const RigidBodyState& x) { return vehicle.derivative(x, in); };
  RigidBodyState fine = s0;
  for (int k = 0; k < 20000; ++k) fine = rk4_step(f, k * 5e-5, fine, 5e-5);
  const AdaptiveResult adaptive = integrate_adaptive(f, 0.0, s0, 1.0);
  ASSERT_TRUE(adaptive.ok);
  EXPECT_LT((adaptive.state.p_I_m - fine.p_I_m).norm(), kTolerance_m);
  EXPECT_LT(adaptive.accepted, 20000);
}

TEST(Integrator, AdaptiveIntegrationReportsFailureInsteadOfReturningGarbage) {
  auto blow_up = [](double, const RigidBodyState& x) {
    StateDerivative d;
    d.v_dot_B_mps2 = Eigen::Vector3d::Constant(x.v_B_mps.squaredNorm() * 1e6 + 1.0);  // finite-time blow-up
    return d;
  };
  const AdaptiveResult r = integrate_adaptive(blow_up, 0.0, RigidBodyState{}, 10.0);
  EXPECT_FALSE(r.ok);
}

// --- Propeller -------------------------------------------------------------------------------------

TEST(Propeller, MomentumWakeEqualsTheStaticOneAtRestAndShrinksWithSpeed) {
  const PropellerModel stat = PropellerModel::from_planform(nexus(), WakeModel::kStatic);
  const PropellerModel mom = PropellerModel::from_planform(nexus(), WakeModel::kMomentum);
  const double T = 1.0, A = kPi * 0.1016 * 0.1016;
  EXPECT_NEAR(stat.wake_velocity_mps(T, 0.0), std::sqrt(2 * T / (1.225 * A)), 1e-12);  // eq. 2.13
  EXPECT_DOUBLE_EQ(mom.wake_velocity_mps(T, 0.0), stat.wake_velocity_mps(T, 0.0));
  EXPECT_LT(mom.wake_velocity_mps(T, 5.0), stat.wake_velocity_mps(T, 5.0));
  EXPECT_NEAR(mom.wake_velocity_mps(T, 5.0), -5.0 + std::sqrt(25.0 + 2 * T / (1.225 * A)), 1e-12);
  EXPECT_EQ(stat.wake_velocity_mps(0.0, 3.0), 0.0);
  EXPECT_EQ(stat.wake_velocity_mps(-1.0, 3.0), 0.0);
}

// --- Aerodynamic models ----------------------------------------------------------------------------

TEST(FiniteSectionModel, ReproducesTheSimpleModelsForceWithoutRotation) {
  // k_h = sum K_i (1 - f_i) and k_hp = sum K_i f_i by construction (aerobat fit), so with w = 0 the
  // two force models agree term by term: the bound is rounding, ~ n eps sum |K_i| |v|^2 (docs/flight-models.md).
  constexpr double kRelativeTolerance = 1e-12;
  const SimpleModel simple(nexus_constants().simple);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-8.0, 8.0);
  for (bool wake : {true, false}) {
    FiniteSectionOptions o;
    o.wake_term = wake;
    const FiniteSectionModel fs(nexus_constants(), nexus().mass->cg_B_m, o);
    for (int trial = 0; trial < 50; ++trial) {
      const Eigen::Vector3d v(u(rng), u(rng), u(rng));
      const double v_p = std::abs(u(rng));
      const Wrench a = simple.wrench(v, Eigen::Vector3d::Zero(), wake ? v_p : 0.0);
      const Wrench b = fs.wrench(v, Eigen::Vector3d::Zero(), v_p);
      EXPECT_LT((a.force_B_N - b.force_B_N).norm(), kRelativeTolerance * (1.0 + a.force_B_N.norm()));
    }
  }
}

TEST(FiniteSectionModel, MirroredSideslipAndRatesMirrorTheLateralForceAndMoments) {
  constexpr double kTolerance = 1e-12;
  geometry::Planform symmetric = nexus();
  symmetric.mass->cg_B_m.y() = 0.0;  // the thesis's 1.2 mm starboard CG offset breaks the mirror
  const aero::AerodynamicConstants constants = aero::compute_constants(symmetric);
  const FiniteSectionModel fs(constants, symmetric.mass->cg_B_m);
  const Eigen::Vector3d v(4.0, 1.5, 1.0), w(0.4, -0.3, 0.6);
  const Eigen::Vector3d v_mirror(v.x(), -v.y(), v.z()), w_mirror(-w.x(), w.y(), -w.z());
  const Wrench a = fs.wrench(v, w, 3.0), b = fs.wrench(v_mirror, w_mirror, 3.0);
  EXPECT_NEAR(b.force_B_N.y(), -a.force_B_N.y(), kTolerance);
  EXPECT_NEAR(b.force_B_N.z(), a.force_B_N.z(), kTolerance);
  EXPECT_NEAR(b.moment_B_Nm.x(), -a.moment_B_Nm.x(), kTolerance);
  EXPECT_NEAR(b.moment_B_Nm.y(), a.moment_B_Nm.y(), kTolerance);
  EXPECT_NEAR(b.moment_B_Nm.z(), -a.moment_B_Nm.z(), kTolerance);
}

TEST(FiniteSectionModel, WakeReachesOnlyTheStripsInsideIt) {
  aero::AerodynamicConstants outside_only = nexus_constants();
  int in_wake = 0;
  for (aero::Strip& s : outside_only.strips) {
    if (s.wake_fraction > 0.0) {
      s.k_F = 0.0;  // silence every strip the wake touches
      ++in_wake;
    }
  }
  ASSERT_GT(in_wake, 0);
  ASSERT_LT(in_wake, static_cast<int>(outside_only.strips.size()));
  const FiniteSectionModel fs(outside_only, nexus().mass->cg_B_m);
  const Eigen::Vector3d v(3.0, 0.5, 1.0), w(0.2, 0.1, -0.3);
  const Wrench no_wake = fs.wrench(v, w, 0.0), strong_wake = fs.wrench(v, w, 12.0);
  EXPECT_LT((no_wake.force_B_N - strong_wake.force_B_N).norm(), 1e-14);
  EXPECT_LT((no_wake.moment_B_Nm - strong_wake.moment_B_Nm).norm(), 1e-14);
  const FiniteSectionModel all(nexus_constants(), nexus().mass->cg_B_m);
  EXPECT_GT((all.wrench(v, w, 12.0).force_B_N - all.wrench(v, w, 0.0).force_B_N).norm(), 1e-3);
}

TEST(FiniteSectionModel, AngularVelocityTermCanBeSwitchedOff) {
  FiniteSectionOptions off;
  off.angular_velocity_term = false;
  const FiniteSectionModel with(nexus_constants(), nexus().mass->cg_B_m), without(nexus_constants(), nexus().mass->cg_B_m, off);
  const Eigen::Vector3d v(4.0, 0.0, 0.5);
  EXPECT_LT((without.wrench(v, Eigen::Vector3d(0, 2, 0), 2.0).force_B_N - without.wrench(v, Eigen::Vector3d::Zero(), 2.0).force_B_N).norm(), 1e-15);
  // A pitch rate moves the tail strips down through the air: they push up at the tail, a pitch damping moment.
  EXPECT_LT(with.wrench(v, Eigen::Vector3d(0, 2, 0), 2.0).moment_B_Nm.y(), with.wrench(v, Eigen::Vector3d::Zero(), 2.0).moment_B_Nm.y());
}

TEST(FiniteSectionModel, RefusesCoefficientsThatHoldTheSimpleModelAloneNamingThePlates) {
  aero::AerodynamicConstants identified = nexus_constants();
  identified.strips.clear();  // what an identified file (aerobat identify) gives: no lifting line, no strips
  try {
    const FiniteSectionModel model(identified, nexus().mass->cg_B_m);
    FAIL() << "a finite-section model without strips was built";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "plates");
    EXPECT_NE(std::string(e.what()).find("simple model alone"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(SimpleModel{identified.simple});  // the simple model needs only its four constants
}

// --- Trim ------------------------------------------------------------------------------------------

TEST(Trim, LevelFlightResidualsAreBelowTheToleranceForBothModels) {
  const auto& c = nexus_constants();
  for (std::shared_ptr<const AeroModel> aero :
       {std::shared_ptr<const AeroModel>(std::make_shared<SimpleModel>(c.simple)),
        std::shared_ptr<const AeroModel>(std::make_shared<FiniteSectionModel>(c, nexus().mass->cg_B_m))}) {
    const Vehicle vehicle(nexus(), aero);
    for (const TrimPoint& p : trim_sweep(vehicle, {0.0, 0.5, 1.0, 3.0, 6.0, 12.0})) {
      EXPECT_TRUE(p.found && p.feasible) << aero->name() << " at " << p.speed_mps << ": " << p.note;
      EXPECT_LE(p.residual_N, kTrimTolerance_N);
      EXPECT_GT(p.alpha_rad, 0.0);
      EXPECT_LE(p.alpha_rad, kPi / 2 + 1e-12);
    }
  }
}

// The hover thrust itself is checked against an independent answer in trim_test.cc
// (Trim.HoverHoldsTheNoseStraightUpWithTheThrustOfTheWeight); here: the finite-section model's hover
// balances (the residual is the vehicle's own dynamics evaluated at the trim) with no aerodynamic moment.
TEST(Trim, FiniteSectionHoverBalancesWithNoAerodynamicMoment) {
  const Vehicle vehicle(nexus(), std::make_shared<FiniteSectionModel>(nexus_constants(), nexus().mass->cg_B_m));
  const TrimPoint hover = trim_hover(vehicle);
  EXPECT_TRUE(hover.feasible);
  EXPECT_LE(hover.residual_N, kTrimTolerance_N);
  EXPECT_LT(hover.moment_required_B_Nm.norm(), 1e-12) << "still air along the plates: no aerodynamic moment";
}

TEST(Trim, ThrustBeyondTheLimitIsReportedInfeasible) {
  geometry::Planform weak = nexus();
  weak.propeller->max_thrust_N = 1.0;  // below the 1.56 N weight
  const Vehicle vehicle(weak, std::make_shared<SimpleModel>(nexus_constants().simple));
  const TrimPoint hover = trim_hover(vehicle);
  EXPECT_TRUE(hover.found);
  EXPECT_FALSE(hover.feasible);
  EXPECT_NE(hover.note.find("max_thrust_N"), std::string::npos) << hover.note;
  EXPECT_TRUE(trim_level_flight(vehicle, 8.0).feasible) << "fast flight needs little thrust";
}

// --- Bad inputs ------------------------------------------------------------------------------------

// A non-finite state inside a model is a computation that blew up, not bad user input: NumericalError.
TEST(VehicleInputs, NonFiniteStateIsANumericalErrorNamingTheField) {
  const Vehicle vehicle = rigid_body();
  RigidBodyState s;
  s.v_B_mps.y() = std::nan("");
  try {
    vehicle.derivative(s, Inputs{});
    FAIL() << "NaN accepted";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("state.v_B_mps"), std::string::npos) << e.what();
  }
  s.v_B_mps.y() = 0.0;
  EXPECT_THROW(vehicle.derivative(s, Inputs{std::numeric_limits<double>::infinity(), Eigen::Vector3d::Zero()}),
               NumericalError);
}

TEST(VehicleInputs, PlanformsWithoutMassPropertiesOrPropellerAreRejected) {
  const geometry::Planform wing = testing::shipped_planform("rectangular_ar6");
  EXPECT_THROW(rigid_body(wing), InputError);
  geometry::Planform no_mass = nexus();
  no_mass.mass.reset();
  EXPECT_THROW(rigid_body(no_mass), InputError);
}

TEST(CoefficientsFile, RoundTripsTheConstantsTheModelsUse) {
  constexpr double kTolerance = 1e-11;  // the writer keeps 12 significant digits
  const aero::AerodynamicConstants& c = nexus_constants();
  const std::vector<aero::PlateCoefficients> plates = aero::fit_planform(nexus());  // the constants' source fit
  const std::string text = [&] {
    aero::FitProvenance provenance;
    provenance.solver = "newton";
    provenance.stations = 80;
    provenance.section_law = "flat_plate";
    return aero::write_coefficients(aero::fitted_coefficients(nexus(), plates, provenance));
  }();
  const aero::AerodynamicConstants read = aero::parse_coefficients(text, "round-trip");
  EXPECT_EQ(read.planform_fingerprint, nexus().fingerprint());
  EXPECT_NEAR(read.simple.k_h_kg_m, c.simple.k_h_kg_m, kTolerance);
  EXPECT_NEAR(read.simple.k_vp_kg_m, c.simple.k_vp_kg_m, kTolerance);
  ASSERT_EQ(read.strips.size(), c.strips.size());
  for (std::size_t i = 0; i < c.strips.size(); ++i) {
    EXPECT_NEAR(read.strips[i].k_F, c.strips[i].k_F, kTolerance);
    EXPECT_EQ(read.strips[i].plate, c.strips[i].plate);
  }
  EXPECT_NO_THROW(aero::check_coefficients_match(read, nexus(), "round-trip"));
}

TEST(CoefficientsFile, FromAnotherPlanformIsRejectedNamingBothAircraft) {
  const geometry::Planform wing = testing::shipped_planform("rectangular_ar6");
  try {
    aero::check_coefficients_match(nexus_constants(), wing, "nexus_coefficients.yaml");
    FAIL() << "mismatch accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("nexus_coefficients.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(nexus().name), std::string::npos) << what;
    EXPECT_NE(what.find(wing.name), std::string::npos) << what;
  }
}

TEST(CoefficientsFile, MalformedValuesAreRejectedWithTheirLine) {
  const std::string base =
      "format: aerobat-coefficients/1\nplanform: {aircraft: x, file: x.yaml, fingerprint: 0123456789abcdef}\n"
      "air_density_kg_m3: 1.225\nsimple_model: {k_h_kg_m: 0.5, k_hp_kg_m: 0.2, k_v_kg_m: 0.1, k_vp_kg_m: 0.1}\n"
      "plates:\n  horizontal:\n    strips:\n      - {surface: w, span_m: 0, width_m: 0.1, chord_m: 0.2, "
      "x_quarter_chord_m: 0, offset_m: 0, k_F: 5, wake_fraction: WAKE}\n";
  auto with_wake = [&](const std::string& wake) {
    std::string text = base;
    text.replace(text.find("WAKE"), 4, wake);
    return text;
  };
  EXPECT_NO_THROW(aero::parse_coefficients(with_wake("0.5"), "c.yaml"));
  try {
    aero::parse_coefficients(with_wake("1.5"), "c.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:8"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wake_fraction"), std::string::npos) << e.what();
  }
  std::string negative = with_wake("0");
  negative.replace(negative.find("k_h_kg_m: 0.5"), 13, "k_h_kg_m: -0.5");
  EXPECT_THROW(aero::parse_coefficients(negative, "c.yaml"), InputError);
  EXPECT_THROW(aero::load_coefficients("/nonexistent/coefficients.yaml"), InputError);
}

}  // namespace
}  // namespace aerobat::dynamics
