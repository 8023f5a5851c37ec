// Orientation look-up rules (thesis ch. 5, 6): the desired attitude R_d and thrust T_d that make the
// simple force model produce the desired force f = m (a_d - g) at the current inertial velocity u,
//   R_d F_b(R_d^T u, T_d) = f,
// with their first and second time derivatives (from those of f, u and beta), obtained by automatic
// differentiation: the root is found in double precision, then two chord steps in second-order Jet
// arithmetic carry the implicit function theorem's first and second derivatives exactly.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "aerobat/control/force_model.h"

namespace aerobat::control {

/// A vector and its first two time derivatives.
struct Taylor3 {
  Eigen::Vector3d value = Eigen::Vector3d::Zero(), d1 = Eigen::Vector3d::Zero(), d2 = Eigen::Vector3d::Zero();
};

struct LookupRequest {
  Taylor3 force_I_N;                      ///< f = m (a_d - g) in I, and derivatives
  Taylor3 velocity_I_mps;                 ///< u = p' in I, and derivatives
  std::array<double, 3> beta_rad{};       ///< beta-coordinated only
  Eigen::Matrix3d R_IB_current = Eigen::Matrix3d::Identity();  ///< for the coordinated fallback
};

struct LookupResult {
  Eigen::Matrix3d R_d = Eigen::Matrix3d::Identity(), R_d_dot = Eigen::Matrix3d::Zero(), R_d_ddot = Eigen::Matrix3d::Zero();
  double T_d = 0.0, T_d_dot = 0.0, T_d_ddot = 0.0;
  Eigen::Vector3d w_d_B = Eigen::Vector3d::Zero();      ///< vee(R_d^T R_d'), in the desired body frame
  Eigen::Vector3d w_d_dot_B = Eigen::Vector3d::Zero();  ///< its derivative
  bool feasible = true;   ///< false: the rule needs negative thrust (fig. 5-3's region); not clipped
  bool fallback = false;  ///< coordinated: velocity frame undefined (vanishing speed or u parallel to f)
  bool converged = true;  ///< the root finder met its tolerance
  double angle_rad = 0.0; ///< coordinated: angle of attack; beta-coordinated: roll phi
};

class LookupRule {
 public:
  virtual ~LookupRule() = default;
  /// Keeps the previous solution as the next start (a trajectory is tracked continuously).
  virtual LookupResult lookup(const LookupRequest& request, const ForceModel& model) = 0;
  virtual std::string name() const = 0;
  virtual std::unique_ptr<LookupRule> clone() const = 0;
};

/// Ch. 5: no side force and no sideslip. R_d = R_v R_y(alpha) with R_v = [x_v y_v z_v], x_v = u/|u|,
/// y_v = x_v x f / |x_v x f|; alpha solves F_bh(w(alpha), T(alpha)) = f . z_b(alpha) with
/// T = f . x_b = |f| cos(phi - alpha) (eq. 5.1), bracketed in (0, phi); stops at a residual below
/// 1e-13 (1 + |f|) N or a step below 1e-15 rad.
class CoordinatedLookup final : public LookupRule {
 public:
  /// Below this speed [m/s] (or with u parallel to f) the velocity frame is undefined: fallback.
  static constexpr double kMinSpeed_mps = 1e-6;
  /// @param identity_frame_below_mps below this speed the velocity frame R_v is replaced by the identity
  ///   (thesis sec. 5.3: "arbitrarily replacing R_v with the identity matrix"): x_v = north, y_v = east,
  ///   and alpha solves the body-z equation at the body velocity R_d^T u, so the look-up stays smooth in
  ///   hover but cannot produce the part of f along east. 0 (the default): the velocity frame is used
  ///   down to kMinSpeed_mps, below which the flagged fallback applies.
  explicit CoordinatedLookup(double identity_frame_below_mps = 0.0);
  LookupResult lookup(const LookupRequest& request, const ForceModel& model) override;
  std::string name() const override { return "coordinated"; }
  std::unique_ptr<LookupRule> clone() const override { return std::make_unique<CoordinatedLookup>(*this); }
  double identity_frame_below_mps() const { return identity_below_mps_; }

 private:
  LookupResult identity_frame_lookup(const LookupRequest& request, const ForceModel& model);
  double identity_below_mps_ = 0.0;
  double alpha_guess_ = 0.1;
};

/// Ch. 6: R_d = R_z(beta - 90 deg) R_x(phi) R_y(theta) (3-1-2), with beta from the trajectory the heading
/// of the body y axis projected on the horizontal plane. For each roll phi the
/// body x and z equations give the pitch theta (Newton) and the thrust; phi then solves the body-y
/// equation by a bracketed search (Illinois regula falsi) to 1e-12 rad. While tracking, a warm-started
/// Newton step on the three equations replaces the search when it converges (residual < 1e-12 (1 + |f|) N).
class BetaCoordinatedLookup final : public LookupRule {
 public:
  static constexpr double kPhiTolerance_rad = 1e-12;
  LookupResult lookup(const LookupRequest& request, const ForceModel& model) override;
  std::string name() const override { return "beta_coordinated"; }
  std::unique_ptr<LookupRule> clone() const override { return std::make_unique<BetaCoordinatedLookup>(*this); }

 private:
  /// sin and cos of the last angle they were taken of: taken again at the same angle (the same bits),
  /// they are reused instead of recomputed, so the values are those of std::sin and std::cos.
  struct SinCosOfLast {
    bool valid = false;
    double angle_rad = 0.0, sin = 0.0, cos = 0.0;
    void at(double angle_rad);  ///< makes sin and cos those of angle_rad
  };
  bool line_search(const LookupRequest& request, const ForceModel& model, Eigen::Vector3d* z);
  /// Residual of the three force equations at z = (phi, theta, T) for the yaw of beta, and its Jacobian;
  /// `roll` and `pitch` are left holding the sines and cosines of z's phi and theta.
  static Eigen::Vector3d residual_and_jacobian(const Eigen::Vector3d& z, double sin_yaw, double cos_yaw,
                                               const Eigen::Vector3d& force_I_N, const Eigen::Vector3d& velocity_I_mps,
                                               const ForceModel& model, Eigen::Matrix3d* jacobian, SinCosOfLast* roll,
                                               SinCosOfLast* pitch);
  double phi_guess_ = 0.0, theta_guess_ = 1.5707963267948966, T_guess_ = 0.0;
  bool has_guess_ = false;
  /// Of the yaw (constant while the heading is held) and of the roll and pitch of the last residual
  /// evaluation, which is at the solution: the next look-up's first Newton iterate is there.
  SinCosOfLast yaw_, roll_, pitch_;
};

/// The look-up rules' names, as make_lookup_rule takes them and each rule's name() returns them.
const std::vector<std::string>& lookup_rule_names();

/// One of lookup_rule_names(); @throws InputError otherwise. `identity_frame_below_mps` is the
/// coordinated rule's option (CoordinatedLookup); it must be 0 for the other rules. `max_thrust_N` is
/// the thrust's upper bound [N] of the optimisation-based rules (closest, blended: control/optimal_lookup.h;
/// infinite: T >= 0 only); the thesis's two rules have no upper bound and ignore it.
std::unique_ptr<LookupRule> make_lookup_rule(const std::string& name, double identity_frame_below_mps = 0.0,
                                             double max_thrust_N = std::numeric_limits<double>::infinity());

}  // namespace aerobat::control
