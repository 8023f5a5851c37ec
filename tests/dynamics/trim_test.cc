// Trims against answers solved here by hand, and the vehicle utilities no other test runs: the
// input saturation and the rotor speed.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/dynamics/trim.h"
#include "aerobat/dynamics/vehicle.h"
#include "test_support.h"

namespace aerobat::dynamics {
namespace {

using testing::kPi;

// g written out (the standard value, 9.80665 m/s^2 exactly), not taken from the library.
constexpr double kG = 9.80665;

using testing::nexus;
using testing::nexus_constants;

double mass() { return nexus().mass->mass_kg; }
double disc_area() {
  const double r = 0.5 * nexus().propeller->diameter_m;
  return kPi * r * r;
}

// --- Level flight solved by hand -------------------------------------------------------------------
//
// Wings level at airspeed V heading north with no wind, pitch = angle of attack a. In B the free
// stream is v = (V cos a, 0, V sin a) and gravity R^T g = g (-sin a, 0, cos a). The simple model
// (eqs. 2.7-2.14) has no force along x_B and, with v_y = 0, none along y; along z it gives
//   F_z = -N,  N = (k_h v_h + k_hp v_hp) V sin a,  v_h = V,  v_hp = |(V cos a + v_p, V sin a)|,
// with the wake v_p = sqrt(2 T / (rho A)) (eq. 2.13, static) or -v_x + sqrt(v_x^2 + 2 T / (rho A))
// (momentum form, flight-models.md section 3). Steady flight, m v' = 0 (eq. 3.4 with w = 0):
//   x_B:  T - m g sin a = 0                      -> T = m g sin a
//   z_B:  -N + m g cos a = 0                     -> N(a, T(a)) = m g cos a
// (the wind-axes form of the brief: lift N cos a + T sin a = m g and T cos a = drag N sin a, the
// same two equations rotated by a). Substituting T gives one scalar equation in a,
//   f(a) = N(a, m g sin a) - m g cos a = 0,
// with f(0) = -m g < 0 and f(pi/2) = (k_h V + k_hp v_hp) V > 0; N grows and cos falls with a, so the
// root is unique and bisection finds it to the last bit.

double hand_wake(double thrust_N, double vx, WakeModel wake) {
  if (!(thrust_N > 0.0)) return 0.0;
  const double induced_squared = 2.0 * thrust_N / (nexus().air_density_kg_m3 * disc_area());
  if (wake == WakeModel::kMomentum && vx > 0.0) return -vx + std::sqrt(vx * vx + induced_squared);
  return std::sqrt(induced_squared);
}

double level_flight_residual(double a, double V, WakeModel wake, double m) {
  const aero::SimpleModelConstants& k = nexus_constants().simple;
  const double T = m * kG * std::sin(a);
  const double vx = V * std::cos(a), vz = V * std::sin(a);
  const double v_p = hand_wake(T, vx, wake);
  const double v_hp = std::sqrt((vx + v_p) * (vx + v_p) + vz * vz);
  const double N = (k.k_h_kg_m * V + k.k_hp_kg_m * v_hp) * vz;
  return N - m * kG * std::cos(a);
}

struct HandTrim {
  double alpha_rad, thrust_N;
};

/// The root of f by bisection on (0, pi/2), for a mass `m` (default: planforms/nexus.yaml's).
HandTrim hand_level_flight(double V, WakeModel wake = WakeModel::kStatic, double m = mass()) {
  double lo = 0.0, hi = kPi / 2;
  for (int i = 0; i < 200 && hi - lo > 0.0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (level_flight_residual(mid, V, wake, m) < 0.0 ? lo : hi) = mid;
  }
  const double a = 0.5 * (lo + hi);
  return {a, m * kG * std::sin(a)};
}

// The library's trim stops at a force residual of 1e-9 N (kTrimTolerance_N). The z-force changes by
// about m g = 1.3 N per radian of alpha and the x-force by m g cos a per radian, so a found trim fixes
// alpha to about 1e-9 rad and T to about 1e-9 N; 1e-8 is ten times that, and a wrong factor in any
// force term moves alpha by degrees.
constexpr double kAlphaTolerance_rad = 1e-8;
constexpr double kThrustTolerance_N = 1e-8;

Vehicle simple_vehicle(WakeModel wake = WakeModel::kStatic) {
  VehicleOptions o;
  o.wake = wake;
  return Vehicle(nexus(), std::make_shared<SimpleModel>(nexus_constants().simple), o);
}

TEST(Trim, LevelFlightOfTheSimpleModelMatchesTheHandSolvedBalanceAtEverySpeed) {
  const Vehicle vehicle = simple_vehicle();
  for (double V : {0.5, 1.0, 2.0, 4.0, 8.0, 12.0, 30.0}) {
    const HandTrim hand = hand_level_flight(V);
    const TrimPoint p = trim_level_flight(vehicle, V);
    ASSERT_TRUE(p.found) << V << " m/s: " << p.note;
    EXPECT_NEAR(p.alpha_rad, hand.alpha_rad, kAlphaTolerance_rad) << V << " m/s";
    EXPECT_NEAR(p.thrust_N, hand.thrust_N, kThrustTolerance_N) << V << " m/s";
  }
}

TEST(Trim, TheHandSolutionReproducesTheDocumentedTableOfTheThesisMass) {
  // docs/flight-models.md section 8 tabulates planforms/nexus_thesis_mass.yaml (the thesis's 0.136 kg,
  // otherwise nexus.yaml: the same plates, so the same constants) to 10 digits: 5.102170522 deg and
  // 0.1186090392 N at 4 m/s; with the momentum wake 16.19 deg and 0.3718 N at 2 m/s. The hand balance
  // above gives them to the table's last digit, so it is the documented one.
  const double thesis_mass = testing::shipped_planform("nexus_thesis_mass").mass->mass_kg;
  EXPECT_NEAR(thesis_mass, 0.136, 1e-12);
  const HandTrim at_4 = hand_level_flight(4.0, WakeModel::kStatic, thesis_mass);
  EXPECT_NEAR(at_4.alpha_rad * 180.0 / kPi, 5.102170522, 1e-9);
  EXPECT_NEAR(at_4.thrust_N, 0.1186090392, 1e-10);
  const HandTrim momentum_at_2 = hand_level_flight(2.0, WakeModel::kMomentum, thesis_mass);
  EXPECT_NEAR(momentum_at_2.alpha_rad * 180.0 / kPi, 16.19, 0.005);
  EXPECT_NEAR(momentum_at_2.thrust_N, 0.3718, 0.00005);
}

TEST(Trim, WithTheMomentumWakeTheTrimMatchesTheHandBalanceWithTheWeakerWake) {
  const Vehicle vehicle = simple_vehicle(WakeModel::kMomentum);
  for (double V : {1.0, 2.0, 6.0}) {
    const HandTrim hand = hand_level_flight(V, WakeModel::kMomentum);
    const TrimPoint p = trim_level_flight(vehicle, V);
    ASSERT_TRUE(p.found) << V << " m/s: " << p.note;
    EXPECT_NEAR(p.alpha_rad, hand.alpha_rad, kAlphaTolerance_rad) << V << " m/s";
    EXPECT_NEAR(p.thrust_N, hand.thrust_N, kThrustTolerance_N) << V << " m/s";
    EXPECT_GT(p.alpha_rad, hand_level_flight(V).alpha_rad) << "a weaker wake needs more angle";
  }
}

TEST(Trim, TheFiniteSectionModelWithoutRotationTrimsAtTheSameHandSolvedBalance) {
  // Without rotation the strip forces sum to the simple model's (flight-models.md section 6), so the
  // hand balance is its answer too; only the required moment differs.
  const Vehicle vehicle(nexus(), std::make_shared<FiniteSectionModel>(nexus_constants(), nexus().mass->cg_B_m));
  for (double V : {1.0, 4.0, 12.0}) {
    const HandTrim hand = hand_level_flight(V);
    const TrimPoint p = trim_level_flight(vehicle, V);
    ASSERT_TRUE(p.found) << V << " m/s: " << p.note;
    EXPECT_NEAR(p.alpha_rad, hand.alpha_rad, kAlphaTolerance_rad) << V << " m/s";
    EXPECT_NEAR(p.thrust_N, hand.thrust_N, kThrustTolerance_N) << V << " m/s";
  }
}

TEST(Trim, TheTrimmedStateFliesNorthAtTheRequestedSpeedNoseUpByAlpha) {
  const TrimPoint p = trim_level_flight(simple_vehicle(), 4.0);
  ASSERT_TRUE(p.found) << p.note;
  const Eigen::Vector3d v_I = p.state.q_IB * p.state.v_B_mps;
  EXPECT_NEAR((v_I - Eigen::Vector3d(4.0, 0.0, 0.0)).norm(), 0.0, 1e-12) << "north, level";
  const Eigen::Vector3d nose_I = p.state.q_IB * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(-nose_I.z(), std::sin(p.alpha_rad), 1e-12) << "z is down: the nose is up by alpha";
  EXPECT_NEAR(p.state.w_B_radps.norm(), 0.0, 0.0);
}

// Hover: no free stream, so the plates carry no force (eqs. 2.11, 2.12 with v = 0; the wake runs along
// the plates), and nose straight up R e_x = -e_z. Eq. 3.4 then reads m v' = T e_x + m R^T g, with
// R^T g = -g e_x: T = m g. The answer here is m g with g = 9.80665 written out, and the state's own
// acceleration is evaluated by hand from its quaternion.
TEST(Trim, HoverHoldsTheNoseStraightUpWithTheThrustOfTheWeight) {
  for (std::shared_ptr<const AeroModel> aero :
       {std::shared_ptr<const AeroModel>(std::make_shared<SimpleModel>(nexus_constants().simple)),
        std::shared_ptr<const AeroModel>(std::make_shared<FiniteSectionModel>(nexus_constants(), nexus().mass->cg_B_m))}) {
    const Vehicle vehicle(nexus(), aero);
    const TrimPoint hover = trim_hover(vehicle);
    EXPECT_TRUE(hover.found && hover.feasible) << hover.note;
    EXPECT_NEAR(hover.thrust_N, mass() * kG, 1e-12 * mass() * kG) << aero->name();
    EXPECT_NEAR(hover.alpha_rad, kPi / 2, 1e-15);
    const Eigen::Matrix3d R = hover.state.q_IB.toRotationMatrix();
    EXPECT_NEAR((R.col(0) - Eigen::Vector3d(0.0, 0.0, -1.0)).norm(), 0.0, 1e-15) << "nose up";
    EXPECT_EQ(hover.state.v_B_mps, Eigen::Vector3d::Zero());
    const Eigen::Vector3d a_B = Eigen::Vector3d(hover.thrust_N / mass(), 0.0, 0.0) + R.transpose() * Eigen::Vector3d(0.0, 0.0, kG);
    EXPECT_LT(a_B.norm(), 1e-14) << "the hand-evaluated eq. 3.4 at the trimmed state";
  }
}

TEST(Trim, ASweepContinuesFromNeighboursToTheSameHandSolvedAnswers) {
  const std::vector<TrimPoint> sweep = trim_sweep(simple_vehicle(), {0.0, 1.0, 3.0, 9.0});
  ASSERT_EQ(sweep.size(), 4u);
  EXPECT_NEAR(sweep[0].thrust_N, mass() * kG, 1e-12);
  for (std::size_t i = 1; i < sweep.size(); ++i) {
    const HandTrim hand = hand_level_flight(sweep[i].speed_mps);
    EXPECT_NEAR(sweep[i].alpha_rad, hand.alpha_rad, kAlphaTolerance_rad) << sweep[i].speed_mps;
    EXPECT_NEAR(sweep[i].thrust_N, hand.thrust_N, kThrustTolerance_N) << sweep[i].speed_mps;
  }
}

// --- Saturation ------------------------------------------------------------------------------------

Vehicle saturating_vehicle() {
  VehicleOptions o;
  o.saturate_thrust = true;
  o.max_moment_B_Nm = Eigen::Vector3d(0.1, 0.2, 0.05);
  return Vehicle(nexus(), std::make_shared<SimpleModel>(nexus_constants().simple), o);
}

TEST(VehicleSaturation, ThrustIsClippedToZeroAndTheLimitAndPassedUnchangedBetween) {
  const Vehicle v = saturating_vehicle();
  const double limit = nexus().propeller->max_thrust_N;  // 3 N in planforms/nexus.yaml
  ASSERT_EQ(limit, 3.0);
  const std::pair<double, double> cases[] = {{-1.0, 0.0}, {0.0, 0.0}, {1.5, 1.5}, {3.0, 3.0}, {2.999, 2.999}, {5.0, 3.0}};
  for (const auto& [commanded, applied] : cases) {
    Inputs in;
    in.thrust_N = commanded;
    EXPECT_EQ(v.saturate(in).thrust_N, applied) << "commanded " << commanded << " N";
  }
}

TEST(VehicleSaturation, EachMomentComponentIsClippedToItsOwnLimitOfEitherSign) {
  const Vehicle v = saturating_vehicle();
  Inputs in;
  in.moment_B_Nm = Eigen::Vector3d(0.05, -0.3, 0.07);  // below, beyond (negative), beyond (positive)
  EXPECT_EQ(v.saturate(in).moment_B_Nm, Eigen::Vector3d(0.05, -0.2, 0.05));
  in.moment_B_Nm = Eigen::Vector3d(-0.1, 0.2, -0.05);  // exactly at the limits
  EXPECT_EQ(v.saturate(in).moment_B_Nm, Eigen::Vector3d(-0.1, 0.2, -0.05));
  in.moment_B_Nm = Eigen::Vector3d(7.0, -7.0, 7.0);
  EXPECT_EQ(v.saturate(in).moment_B_Nm, Eigen::Vector3d(0.1, -0.2, 0.05));
}

TEST(VehicleSaturation, WithoutLimitsNothingIsClipped) {
  const Vehicle v(nexus(), std::make_shared<SimpleModel>(nexus_constants().simple));
  Inputs in;
  in.thrust_N = -2.0;
  in.moment_B_Nm = Eigen::Vector3d(5.0, -5.0, 5.0);
  EXPECT_EQ(v.saturate(in).thrust_N, -2.0);
  EXPECT_EQ(v.saturate(in).moment_B_Nm, in.moment_B_Nm);
}

TEST(VehicleSaturation, TheDynamicsFeelTheClippedInputsNotTheCommandedOnes) {
  // Hovering nose up at rest: v'_x = (T_applied - m g) / m and w' = J^-1 M_applied (w = 0, so no
  // gyroscopic or cross term), with T_applied = 3 N for a commanded 5 N.
  const Vehicle v = saturating_vehicle();
  RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()));
  Inputs in;
  in.thrust_N = 5.0;
  in.moment_B_Nm = Eigen::Vector3d(0.0, 1.0, 0.0);
  const StateDerivative d = v.derivative(s, in);
  EXPECT_NEAR(d.v_dot_B_mps2.x(), (3.0 - mass() * kG) / mass(), 1e-12);
  const Eigen::Vector3d w_dot = nexus().mass->inertia_B_kg_m2.inverse() * Eigen::Vector3d(0.0, 0.2, 0.0);
  EXPECT_NEAR((d.w_dot_B_radps2 - w_dot).norm(), 0.0, 1e-12 * w_dot.norm());
}

// --- Gravity in the rigid body ---------------------------------------------------------------------

TEST(RigidBodyGravity, LevelAndAtRestWithoutThrustTheBodyFallsAtGDownward) {
  // Level attitude (R = I), v = w = 0, T = 0: eq. 3.4 gives v' = R^T g = (0, 0, +g) in B, z down.
  const Vehicle v(nexus(), std::make_shared<SimpleModel>(nexus_constants().simple));
  const StateDerivative d = v.derivative(RigidBodyState{}, Inputs{});
  EXPECT_NEAR((d.v_dot_B_mps2 - Eigen::Vector3d(0.0, 0.0, kG)).norm(), 0.0, 1e-15);
  // Rolled 90 deg to starboard (right wing down): down is +y_B.
  RigidBodyState rolled;
  rolled.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));
  EXPECT_NEAR((v.derivative(rolled, Inputs{}).v_dot_B_mps2 - Eigen::Vector3d(0.0, kG, 0.0)).norm(), 0.0, 1e-14);
}

// --- Rotor speed -----------------------------------------------------------------------------------
//
// T = C_T rho n^2 D^4 with n in rev/s (propeller.h), so w_r = 2 pi n = 2 pi sqrt(T / (C_T rho D^4)).
// For the Nexus (C_T = 0.11, rho = 1.225 kg/m^3, D = 0.2032 m) at the hover thrust 1.3337 N,
// flight-models.md section 3 works it out as n = 76.19 rev/s, w_r = 478.7 rad/s.

TEST(Propeller, RotorSpeedFollowsTheThrustCoefficientLawWorkedOutByHand) {
  const PropellerModel p = PropellerModel::from_planform(nexus());
  const double D = 0.2032, rho = 1.225, C_T = 0.11;
  for (double T : {0.01, 0.5, 1.3337044, 3.0}) {
    const double expected = 2.0 * kPi * std::sqrt(T / (C_T * rho * D * D * D * D));
    EXPECT_NEAR(p.rotor_speed_radps(T), expected, 1e-12 * expected) << T << " N";
  }
  EXPECT_NEAR(p.rotor_speed_radps(1.3337), 478.7, 0.05) << "flight-models.md section 3";
}

TEST(Propeller, FourTimesTheThrustDoublesTheRotorSpeed) {
  const PropellerModel p = PropellerModel::from_planform(nexus());
  EXPECT_NEAR(p.rotor_speed_radps(2.0), 2.0 * p.rotor_speed_radps(0.5), 1e-12 * p.rotor_speed_radps(2.0));
}

TEST(Propeller, NoThrustOrNegativeThrustMeansARotorAtRest) {
  const PropellerModel p = PropellerModel::from_planform(nexus());
  EXPECT_EQ(p.rotor_speed_radps(0.0), 0.0);
  EXPECT_EQ(p.rotor_speed_radps(-1.0), 0.0);
  EXPECT_EQ(p.rotor_angular_momentum_B(-1.0), Eigen::Vector3d::Zero());
}

TEST(Propeller, RotorAngularMomentumIsTheRodInertiaTimesTheSpeedAlongTheNose) {
  // No rotor inertia in planforms/nexus.yaml, so J_r = m D^2 / 12 = 0.0218 x 0.2032^2 / 12 = 7.50e-5
  // kg m^2 (flight-models.md section 3), and J_r w_r = 0.0359 N m s at the hover thrust.
  const PropellerModel p = PropellerModel::from_planform(nexus());
  const double J_r = 0.0218 * 0.2032 * 0.2032 / 12.0;
  const Eigen::Vector3d h = p.rotor_angular_momentum_B(1.3337);
  EXPECT_NEAR(h.x(), J_r * p.rotor_speed_radps(1.3337), 1e-15);
  EXPECT_NEAR(h.x(), 0.0359, 5e-5);
  EXPECT_EQ(h.y(), 0.0);
  EXPECT_EQ(h.z(), 0.0);
}

}  // namespace
}  // namespace aerobat::dynamics
