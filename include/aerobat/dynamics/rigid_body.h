// The rigid body on SE(3) (thesis eqs. 3.3-3.6), one templated function per equation: the one source
// that the plant (Vehicle::derivative) and the identification's output error
// (identification/shooting.h, on Jets, with the attitude and rate in a narrower Jet than the rest)
// evaluate. Each takes only what its equation reads, so a caller can give the rotational and the
// translational parts different scalar types.
//
// Frames as in state.h: q rotates body vectors into the inertial NED frame, gravity along +z_I.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aerobat/math/scalar.h"

namespace aerobat::dynamics {

/// Eq. 3.3: p' = R(q) v [m/s in I], q a unit quaternion.
template <typename S>
math::Vec3<S> position_rate_I_mps(const Eigen::Quaternion<S>& q_IB_unit, const math::Vec3<S>& v_B_mps) {
  return q_IB_unit * v_B_mps;
}

/// The attitude's kinematics, R' = R hat(w) as q' = q (0, w) / 2, in (w, x, y, z) order [1/s].
template <typename S>
Eigen::Matrix<S, 4, 1> quaternion_rate(const Eigen::Quaternion<S>& q_IB, const math::Vec3<S>& w_B_radps) {
  const Eigen::Quaternion<S> product = q_IB * Eigen::Quaternion<S>(S(0), w_B_radps.x(), w_B_radps.y(), w_B_radps.z());
  return S(0.5) * Eigen::Matrix<S, 4, 1>(product.w(), product.x(), product.y(), product.z());
}

/// Gravity in body axes, R(q)^T (0, 0, g) [m/s^2], q a unit quaternion.
template <typename S>
math::Vec3<S> gravity_B_mps2(const Eigen::Quaternion<S>& q_IB_unit, double g_mps2) {
  return q_IB_unit.conjugate() * math::Vec3<S>(S(0), S(0), S(g_mps2));
}

/// Eq. 3.4: m v' = -w x m v + F, i.e. v' = -w x v + F / m + g_B [m/s^2], all in the velocity's scalar
/// type TV (a caller whose rate and attitude have a narrower type widens them first).
template <typename TV>
math::Vec3<TV> velocity_rate_B_mps2(const math::Vec3<TV>& w_B_radps, const math::Vec3<TV>& v_B_mps,
                                    const math::Vec3<TV>& force_B_N, double mass_kg, const math::Vec3<TV>& gravity_B_mps2) {
  return -w_B_radps.cross(v_B_mps) + force_B_N / TV(mass_kg) + gravity_B_mps2;
}

/// Eqs. 3.5-3.6: J w' = -w x (J w + h_r) + M [rad/s^2], with the rotor's angular momentum h_r
/// [kg m^2/s] (nullptr: no gyroscopic term) and J^-1 given.
template <typename S>
math::Vec3<S> angular_acceleration_B_radps2(const Eigen::Matrix3d& J_kg_m2, const Eigen::Matrix3d& J_inverse,
                                            const math::Vec3<S>& w_B_radps, const Eigen::Vector3d* rotor_momentum_B,
                                            const math::Vec3<S>& moment_B_Nm) {
  // The inertia multiplies S directly (Ceres declares double x Jet): no Jet copy of the matrices.
  math::Vec3<S> H = J_kg_m2 * w_B_radps;
  if (rotor_momentum_B) H += *rotor_momentum_B;
  return J_inverse * math::Vec3<S>(-w_B_radps.cross(H) + moment_B_Nm);
}

}  // namespace aerobat::dynamics
