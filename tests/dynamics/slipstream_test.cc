#include <gtest/gtest.h>

#include <cmath>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/error.h"
#include "test_support.h"

namespace aerobat::dynamics {
namespace {

using testing::kPi;

constexpr double kRho = 1.225;
constexpr double kRadius = 0.1016;  // the Nexus's 8 in propeller

/// Momentum theory's thrust of a disc with induced velocity v_i at free stream V: T = 2 rho A v_i (V + v_i).
double thrust_of(double V, double v_i) { return 2.0 * kRho * kPi * kRadius * kRadius * v_i * (V + v_i); }

TEST(MomentumJet, MassFlowIsTheSameThroughEverySectionBehindTheDisc) {
  constexpr double kTolerance = 1e-9;  // relative; rounding is ~1e-15
  for (double V : {0.0, 3.0, 12.0}) {
    const double far = 4.0;
    const double at_disc = kRho * kPi * kRadius * kRadius * (V + 0.5 * far);
    for (double x : {0.0, 0.01, 0.1, 0.5, 2.0, 100.0}) {
      const JetSection j = momentum_jet(kRadius, V, far, x);
      const double flow = kRho * kPi * j.radius_m * j.radius_m * (V + j.velocity_increment_mps);
      EXPECT_NEAR(flow, at_disc, kTolerance * at_disc) << "V = " << V << ", x = " << x;
    }
  }
}

TEST(MomentumJet, FarWakeMomentumFluxEqualsTheThrustAndTheThesisCylinderCarriesTwice) {
  // Rankine-Froude: the thrust is the jet's excess momentum flux far behind, where the pressure is
  // ambient, mdot * v_far. (Nearer the disc the pressure in the jet is not ambient, so the excess
  // momentum flux alone is not constant there: pressure carries the rest.) The far wake is sampled at
  // 1e6 radii, where v differs from 2 v_i by (R/x)^2 / 2 ~ 1e-13.
  constexpr double kTolerance = 1e-9;
  for (double V : {0.0, 5.0}) {
    const double v_i = 2.5;
    const double T = thrust_of(V, v_i);
    const JetSection far = momentum_jet(kRadius, V, 2.0 * v_i, 1e6 * kRadius);
    const double mdot = kRho * kPi * far.radius_m * far.radius_m * (V + far.velocity_increment_mps);
    EXPECT_NEAR(mdot * far.velocity_increment_mps, T, kTolerance * T) << "V = " << V;
  }
  // The cylinder of the disc's radius at the far-wake speed in hover: rho A v_p^2 = 2 T.
  const double v_p = 2.0 * 2.5;
  EXPECT_NEAR(kRho * kPi * kRadius * kRadius * v_p * v_p, 2.0 * thrust_of(0.0, 2.5), 1e-12);
}

TEST(MomentumJet, InHoverTheFarWakeSpeedIsEquationTwoThirteenAndTheRadiusContractsToROverRootTwo) {
  constexpr double kTolerance = 1e-9;
  geometry::Planform planform = testing::shipped_planform("nexus");
  const PropellerModel propeller = PropellerModel::from_planform(planform);
  const double T = 1.3337;
  const double v_far_eq_2_13 = std::sqrt(2.0 * T / (planform.air_density_kg_m3 * propeller.disc_area_m2()));
  const double R = planform.propeller->radius_m();
  const JetSection far = momentum_jet(R, 0.0, propeller.wake_velocity_mps(T, 0.0), 1e6 * R);
  EXPECT_NEAR(far.velocity_increment_mps, v_far_eq_2_13, kTolerance * v_far_eq_2_13);
  EXPECT_NEAR(far.radius_m, R / std::sqrt(2.0), kTolerance * R);
  // At the disc: half the far-wake increment, the full radius.
  const JetSection disc = momentum_jet(R, 0.0, v_far_eq_2_13, 0.0);
  EXPECT_NEAR(disc.velocity_increment_mps, 0.5 * v_far_eq_2_13, 1e-15);
  EXPECT_NEAR(disc.radius_m, R, 1e-15);
  // Ahead of the disc: no jet.
  EXPECT_EQ(momentum_jet(R, 0.0, v_far_eq_2_13, -0.01).radius_m, 0.0);
}

/// One horizontal strip of width 2 R centred on the hub's axis, `behind` metres behind the disc.
aero::AerodynamicConstants one_strip(double behind, double wake_fraction) {
  aero::AerodynamicConstants c;
  c.air_density_kg_m3 = kRho;
  aero::Strip s;
  s.surface = "tail";
  s.plate = geometry::PlateKind::kHorizontal;
  s.span_m = 0.0;
  s.width_m = 2.0 * kRadius;
  s.chord_m = 0.1;
  s.x_quarter_chord_m = -behind;
  s.k_F = 2.0 * kPi;
  s.wake_fraction = wake_fraction;
  c.strips = {s};
  return c;
}

geometry::Propeller nose_propeller() {
  geometry::Propeller p;
  p.diameter_m = 2.0 * kRadius;
  p.max_thrust_N = 3.0;
  return p;
}

TEST(FiniteSectionSlipstream, MomentumJetWeightsAStripByItsOverlapWithTheContractedJet) {
  // By hand: the strip spans the disc's diameter 0.6 m behind it, so its overlap with the jet is the
  // jet's diameter there, 2 r(x) / (2 R), and the part inside sees v(x); F = -K [(1 - f) |u_z| + f
  // sqrt(v(x)^2 + u_z^2)] u_z with K = (rho/2) c dy k_F.
  constexpr double kTolerance = 1e-13;
  const double behind = 0.6, far = 5.0;
  const geometry::Propeller prop = nose_propeller();
  FiniteSectionOptions o;
  o.slipstream = SlipstreamModel::kMomentum;
  const FiniteSectionModel fs(one_strip(behind, 1.0), Eigen::Vector3d::Zero(), o, &prop);
  const Eigen::Vector3d v(0.0, 0.0, -0.4);
  const double v_i = 0.5 * far;
  const double vx = v_i * (1.0 + behind / std::sqrt(kRadius * kRadius + behind * behind));
  const double r = kRadius * std::sqrt(v_i / vx);
  const double f = r / kRadius;
  const double K = 0.5 * kRho * 0.1 * 2.0 * kRadius * 2.0 * kPi;
  const double expected = -K * ((1.0 - f) * 0.4 + f * std::sqrt(vx * vx + 0.16)) * v.z();
  EXPECT_NEAR(fs.wrench(v, Eigen::Vector3d::Zero(), far).force_B_N.z(), expected, kTolerance * std::abs(expected));
}

TEST(FiniteSectionSlipstream, ThesisCylinderIsTheDefaultAndIgnoresThePropellerGeometry) {
  const geometry::Planform planform = testing::shipped_planform("nexus");
  const aero::AerodynamicConstants constants = aero::compute_constants(planform);
  FiniteSectionOptions cylinder;
  cylinder.slipstream = SlipstreamModel::kThesisCylinder;
  const FiniteSectionModel plain(constants, planform.mass->cg_B_m);
  const FiniteSectionModel with_geometry(constants, planform.mass->cg_B_m, cylinder, &*planform.propeller);
  const Eigen::Vector3d v(2.0, 0.3, 0.5), w(0.1, 1.0, -0.2);
  const Wrench a = plain.wrench(v, w, 4.7), b = with_geometry.wrench(v, w, 4.7);
  EXPECT_EQ(a.force_B_N, b.force_B_N);  // bit for bit: the same arithmetic
  EXPECT_EQ(a.moment_B_Nm, b.moment_B_Nm);
}

TEST(FiniteSectionSlipstream, MomentumJetHoverPitchRateForceLiesBetweenNoWakeAndTheCylinders) {
  // The momentum jet is nowhere faster than the far-wake speed and nowhere wider than the disc, so
  // every strip's in-plane speed, hence the pitch-rate force in hover, lies between the wake-free and
  // the thesis cylinder's.
  const geometry::Planform planform = testing::shipped_planform("nexus");
  const aero::AerodynamicConstants constants = aero::compute_constants(planform);
  const PropellerModel propeller = PropellerModel::from_planform(planform);
  FiniteSectionOptions momentum;
  momentum.slipstream = SlipstreamModel::kMomentum;
  const FiniteSectionModel cylinder(constants, planform.mass->cg_B_m);
  const FiniteSectionModel jet(constants, planform.mass->cg_B_m, momentum, &*planform.propeller);
  const double wake = propeller.wake_velocity_mps(1.3337, 0.0);
  const Eigen::Vector3d still = Eigen::Vector3d::Zero(), pitch(0.0, 1.0, 0.0);
  const double f_cylinder = cylinder.wrench(still, pitch, wake).force_B_N.z();
  const double f_jet = jet.wrench(still, pitch, wake).force_B_N.z();
  const double f_none = cylinder.wrench(still, pitch, 0.0).force_B_N.z();
  EXPECT_LT(std::abs(f_jet), std::abs(f_cylinder));
  EXPECT_GT(std::abs(f_jet), std::abs(f_none));
}

TEST(FiniteSectionSlipstream, MomentumJetWithoutPropellerGeometryIsAnInputError) {
  FiniteSectionOptions o;
  o.slipstream = SlipstreamModel::kMomentum;
  EXPECT_THROW(FiniteSectionModel(one_strip(0.5, 1.0), Eigen::Vector3d::Zero(), o), InputError);
  EXPECT_THROW(parse_slipstream("cylinder", "slipstream"), InputError);
}

}  // namespace
}  // namespace aerobat::dynamics
