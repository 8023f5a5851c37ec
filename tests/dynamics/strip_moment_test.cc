// The finite-section model's wrench (eq. 2.15, dynamics/aero_model.h) for configurations small enough to
// work out by hand: one strip of one plate, offset from the CG, on a body that rotates. Each test derives
// the strip's local velocity v + w x p, the flat-plate normal force of the model (thin-airfoil theory:
// c_n = k_F sin a on the strip's plane, docs/references.md, "The thesis's force model"), its lift and drag,
// and the moment p x F about the CG, and compares them with FiniteSectionModel::wrench.
#include <gtest/gtest.h>

#include <cmath>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/aero_model.h"

namespace aerobat::dynamics {
namespace {

using Eigen::Vector3d;

/// The hand values below are exact decimals; the model forms them in a dozen roundings.
constexpr double kHand = 1e-13;

aero::AerodynamicConstants one_strip(const aero::Strip& strip) {
  aero::AerodynamicConstants c;
  c.aircraft = "one strip";
  c.air_density_kg_m3 = 1.2;
  c.strips = {strip};
  return c;
}

// Horizontal strip (plate in the plane z = offset_m of B): chord 0.2 m, width 0.1 m, k_F = 2.5, quarter
// chord at x = -0.3 m, span station y = 0.25 m, z = 0; CG at (0.1, 0, 0.05) m. So the strip sits at
// p = (-0.4, 0.25, -0.05) m from the CG, behind it, to starboard and above it.
aero::Strip horizontal_strip() {
  aero::Strip s;
  s.surface = "wing";
  s.plate = geometry::PlateKind::kHorizontal;
  s.span_m = 0.25;
  s.width_m = 0.1;
  s.chord_m = 0.2;
  s.x_quarter_chord_m = -0.3;
  s.offset_m = 0.0;
  s.k_F = 2.5;
  s.k_cl = 1.25;
  s.wake_fraction = 0.0;
  return s;
}
const Vector3d kCg_B_m(0.1, 0.0, 0.05);

TEST(StripMoment, OneHorizontalStripOffsetFromTheCgOnARotatingBodyGivesTheHandComputedWrench) {
  // Rate w = (0.5, 2, -1) rad/s. w x p = (w_y p_z - w_z p_y, w_z p_x - w_x p_z, w_x p_y - w_y p_x)
  //   = (2 (-0.05) + 0.25, (-1)(-0.4) - 0.5 (-0.05), 0.5 (0.25) - 2 (-0.4)) = (0.15, 0.425, 0.925) m/s.
  // Body velocity v = (3.85, 0.6, 2.075) m/s, chosen so that the strip's velocity is
  //   u = v + w x p = (4, 1.025, 3) m/s.
  // The horizontal plate sees the part of u in its x-z plane: speed |(4, 3)| = 5 m/s, angle of attack
  // a = atan2(3, 4), sin a = 0.6 (eq. 2.7 per strip). Dynamic pressure q = rho/2 5^2 = 15 Pa; normal-force
  // coefficient c_n = k_F sin a = 1.5; normal force N = q c dy c_n = 15 (0.2)(0.1)(1.5) = 0.45 N, along -z
  // (against u_z). As lift and drag: L = N cos a = 0.36 N normal to the strip's flow, D = N sin a = 0.27 N
  // along -u: D (-0.8, -0.6) + L (0.6, -0.8) in (x, z) = (-0.216 + 0.216, -0.162 - 0.288) = (0, -0.45) N.
  // Moment about the CG: p x F = (p_y F_z, -p_x F_z, 0) = (0.25 (-0.45), -(-0.4)(-0.45), 0)
  //   = (-0.1125, -0.18, 0) N m: the aft strip's upward force pitches the nose down.
  const FiniteSectionModel model(one_strip(horizontal_strip()), kCg_B_m);
  const Wrench W = model.wrench(Vector3d(3.85, 0.6, 2.075), Vector3d(0.5, 2.0, -1.0), 0.0);
  EXPECT_NEAR(W.force_B_N.x(), 0.0, kHand);
  EXPECT_NEAR(W.force_B_N.y(), 0.0, kHand);
  EXPECT_NEAR(W.force_B_N.z(), -0.45, kHand);
  EXPECT_NEAR(W.moment_B_Nm.x(), -0.1125, kHand) << "rolling moment";
  EXPECT_NEAR(W.moment_B_Nm.y(), -0.18, kHand) << "pitching moment";
  EXPECT_NEAR(W.moment_B_Nm.z(), 0.0, kHand) << "yawing moment";
}

TEST(StripMoment, WithoutTheRateTermTheSameStripSeesOnlyTheBodyVelocity) {
  // angular_velocity_term = false: u = v = (3.85, 0.6, 2.075), in-plane speed sqrt(3.85^2 + 2.075^2),
  // N = K |u_xz| u_z with K = rho/2 c dy k_F = 0.6 (0.2)(0.1)(2.5) = 0.03 kg/m.
  FiniteSectionOptions options;
  options.angular_velocity_term = false;
  const FiniteSectionModel model(one_strip(horizontal_strip()), kCg_B_m, options);
  const Wrench W = model.wrench(Vector3d(3.85, 0.6, 2.075), Vector3d(0.5, 2.0, -1.0), 0.0);
  const double F = -0.03 * std::hypot(3.85, 2.075) * 2.075;
  EXPECT_NEAR(W.force_B_N.z(), F, kHand);
  EXPECT_NEAR(W.moment_B_Nm.x(), 0.25 * F, kHand);
  EXPECT_NEAR(W.moment_B_Nm.y(), 0.4 * F, kHand);
}

TEST(StripMoment, AStripWhollyInTheWakeSeesTheWakeAlongItsChord) {
  // wake_fraction = 1, wake 4 m/s: the in-plane speed is |(u_x + 4, u_z)| = |(8, 3)| = sqrt(73) m/s for the
  // u of the first test, and the normal component u_z = 3 m/s is unchanged: N = 0.03 sqrt(73) 3 N.
  aero::Strip s = horizontal_strip();
  s.wake_fraction = 1.0;
  const FiniteSectionModel model(one_strip(s), kCg_B_m);
  const Wrench W = model.wrench(Vector3d(3.85, 0.6, 2.075), Vector3d(0.5, 2.0, -1.0), 4.0);
  const double F = -0.03 * std::sqrt(73.0) * 3.0;
  EXPECT_NEAR(W.force_B_N.z(), F, kHand);
  EXPECT_NEAR(W.moment_B_Nm.x(), 0.25 * F, kHand);
  EXPECT_NEAR(W.moment_B_Nm.y(), 0.4 * F, kHand);
}

TEST(StripMoment, OneVerticalStripAboveAndBehindTheCgGivesTheHandComputedYawAndRoll) {
  // Vertical strip (plate in the plane y = offset_m): chord 0.1 m, width 0.2 m, k_F = 2, quarter chord at
  // x = -0.5 m, y = 0, span station z = -0.1 m; from the CG p = (-0.6, 0, -0.15) m. K = 0.6 (0.1)(0.2)(2)
  // = 0.024 kg/m. Rate w = (1, 0, 0.5) rad/s: w x p = (0 - 0.5 (0), 0.5 (-0.6) - 1 (-0.15), 1 (0) - 0)
  // = (0, -0.15, 0) m/s. With v = (4, 3.15, 0.2) the strip's velocity is u = (4, 3, 0.2); the plate sees
  // |(u_x, u_y)| = 5 m/s at sin a = 0.6 (eq. 2.8 per strip): N = q c dy k_F sin a = 15 (0.1)(0.2)(2)(0.6)
  // = 0.36 N along -y. Moment p x (0, F_y, 0) = (-p_z F_y, 0, p_x F_y) = (-(-0.15)(-0.36), 0, (-0.6)(-0.36))
  // = (-0.054, 0, 0.216) N m: air from starboard on a fin behind the CG yaws the nose to starboard.
  aero::Strip s;
  s.surface = "fin";
  s.plate = geometry::PlateKind::kVertical;
  s.span_m = -0.1;
  s.width_m = 0.2;
  s.chord_m = 0.1;
  s.x_quarter_chord_m = -0.5;
  s.offset_m = 0.0;
  s.k_F = 2.0;
  s.k_cl = 1.0;
  const FiniteSectionModel model(one_strip(s), kCg_B_m);
  const Wrench W = model.wrench(Vector3d(4.0, 3.15, 0.2), Vector3d(1.0, 0.0, 0.5), 0.0);
  EXPECT_NEAR(W.force_B_N.x(), 0.0, kHand);
  EXPECT_NEAR(W.force_B_N.y(), -0.36, kHand);
  EXPECT_NEAR(W.force_B_N.z(), 0.0, kHand);
  EXPECT_NEAR(W.moment_B_Nm.x(), -0.054, kHand) << "rolling moment";
  EXPECT_NEAR(W.moment_B_Nm.y(), 0.0, kHand) << "pitching moment";
  EXPECT_NEAR(W.moment_B_Nm.z(), 0.216, kHand) << "yawing moment";
}

}  // namespace
}  // namespace aerobat::dynamics
