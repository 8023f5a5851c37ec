// Rigid-body state on SE(3) and its time derivative (thesis sec. 3, eqs. 3.1-3.6).
//
// Frames: inertial I is north-east-down (z down, gravity +z); body B is x nose, y starboard, z down.
// The attitude is the unit quaternion q_IB rotating body vectors into inertial ones (R_IB = R(q_IB)).
// No Euler angles are stored.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aerobat::dynamics {

struct RigidBodyState {
  Eigen::Vector3d p_I_m = Eigen::Vector3d::Zero();          ///< CG position in I [m]
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();  ///< attitude, body to inertial
  Eigen::Vector3d v_B_mps = Eigen::Vector3d::Zero();        ///< CG velocity in B [m/s]
  Eigen::Vector3d w_B_radps = Eigen::Vector3d::Zero();      ///< angular velocity of B in I, in B [rad/s]

  Eigen::Matrix3d R_IB() const { return q_IB.toRotationMatrix(); }
  /// True if every component is finite and the quaternion has unit norm to 1e-3 (the tolerance that
  /// Runge-Kutta stage states need).
  bool valid() const;
};

/// d/dt of each part: p' = R v, q' = q (0, w) / 2 (R' = R hat(w)), v', w' (eqs. 3.3-3.6).
struct StateDerivative {
  Eigen::Vector3d p_dot_I_mps = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();  ///< (w, x, y, z) order
  Eigen::Vector3d v_dot_B_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_dot_B_radps2 = Eigen::Vector3d::Zero();
};

/// Commands: thrust along +x_B and the body moment of the ideal moment actuator (thesis ch. 4).
struct Inputs {
  double thrust_N = 0.0;
  Eigen::Vector3d moment_B_Nm = Eigen::Vector3d::Zero();
};

/// Standard gravity [m/s^2], along +z of the NED frame.
constexpr double kStandardGravity_mps2 = 9.80665;

}  // namespace aerobat::dynamics
