// Optimisation-based look-up rules (issue 17, thesis sec. 8.2; docs/control.md, section 14): the
// feasible set {(R, T) : R F_b(R^T u, T) = f} is a curve, and each rule picks the point of it that
// minimises a geodesic distance on SO(3).
//
//  - closest: min 1/2 |xi|^2, R = R_ref exp(hat(xi)), with the reference R_ref = R_z(beta - 90 deg) R_y(90 deg),
//    the nose-up hover attitude at the trajectory's heading beta (a smooth, explicitly known function of
//    time, so that R_d is one too and its derivatives are explicit);
//  - blended: min (1 - w(V)) 1/2 |log(R_ref^T R)|^2 + w(V) 1/2 |log(R_c^T R)|^2 with R_c the coordinated
//    rule's answer and w a C^2 smoothstep of the speed V = |u|: 0 below kBlendZeroBelow_mps (blended ==
//    closest), 1 above kBlendOneAbove_mps (blended == coordinated).
//
// Both subject to the force balance, thrust in [0, max_thrust_N]. The cold start is NLopt's SLSQP
// (analytic gradients from forward-mode Jets) from the beta-coordinated point of the curve, polished by
// Newton; while tracking, chord iterations with the last inverse Jacobian on the reduced optimality
// system (then full Newton, then SLSQP) replace it. R_d', R_d'', T_d', T_d'' follow from two chord steps in
// Taylor2 arithmetic on the same system (the implicit function theorem, as the other rules).
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>

#include "aerobat/control/lookup.h"

namespace aerobat::control {

/// Which path the last look-up took (for tests and benchmarks).
enum class OptimalLookupPath { kNone, kNewton, kNlopt, kCoordinated };

/// The common machinery of closest and blended: the unknown z = (xi, T) with R = R_ref exp(hat(xi)).
class OptimalLookupBase : public LookupRule {
 public:
  /// NLopt's stopping rule for the cold start: relative step in (xi, T) ...
  static constexpr double kNloptXtolRel = 1e-12;
  /// ... its equality-constraint tolerance [N], and its evaluation budget.
  static constexpr double kNloptConstraintTol_N = 1e-12;
  static constexpr int kNloptMaxEvaluations = 500;
  /// The Newton polish and the tracking step: converged when the force residual is below this times
  /// (1 + |f|) [N] and the optimality residual (the cost's gradient along the feasible curve's unit
  /// tangent) below kOptimalityTolerance_rad.
  static constexpr double kResidualTolerance = 1e-12;
  static constexpr double kOptimalityTolerance_rad = 1e-12;
  /// At most this many Newton steps; a step moving the angles by more than kMaxNewtonStep_rad is refused
  /// (the solution is then sought by NLopt from the last solution).
  static constexpr int kMaxNewtonSteps = 8;
  static constexpr double kMaxNewtonStep_rad = 0.3;
  /// The polish after NLopt (which may stop on its step tolerance short of the optimum) shortens such a
  /// step to kMaxNewtonStep_rad instead, and takes at most this many.
  static constexpr int kMaxPolishSteps = 40;
  /// While tracking, at most this many chord iterations with the previous look-up's inverse Jacobian
  /// are tried before a full Newton solve.
  static constexpr int kMaxChordSteps = 8;

  /// @param max_thrust_N the thrust's upper bound (the propeller's max_thrust_N); infinite: T >= 0 only.
  explicit OptimalLookupBase(double max_thrust_N);
  double max_thrust_N() const { return max_thrust_N_; }
  OptimalLookupPath last_path() const { return last_path_; }

 protected:
  /// The coordinated answer R_c with its two derivatives and the weight w(V) with its two time
  /// derivatives, for blended; absent for closest (w = 0).
  struct BlendTarget {
    std::array<double, 3> weight{};
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity(), R_dot = Eigen::Matrix3d::Zero(), R_ddot = Eigen::Matrix3d::Zero();
  };
  LookupResult solve(const LookupRequest& request, const ForceModel& model, const BlendTarget* blend);

  double max_thrust_N_;
  Eigen::Vector4d guess_ = Eigen::Vector4d::Zero();
  bool has_guess_ = false;
  /// The last look-up's inverse Jacobian of the optimality system and its active set (tracking).
  Eigen::Matrix4d last_inverse_ = Eigen::Matrix4d::Identity();
  bool has_inverse_ = false, last_bound_active_ = false;
  double last_T_bound_ = 0.0;
  OptimalLookupPath last_path_ = OptimalLookupPath::kNone;
};

/// The feasible attitude nearest the nose-up hover attitude at the trajectory's heading.
class ClosestLookup final : public OptimalLookupBase {
 public:
  explicit ClosestLookup(double max_thrust_N = std::numeric_limits<double>::infinity()) : OptimalLookupBase(max_thrust_N) {}
  LookupResult lookup(const LookupRequest& request, const ForceModel& model) override;
  std::string name() const override { return "closest"; }
  std::unique_ptr<LookupRule> clone() const override { return std::make_unique<ClosestLookup>(*this); }
};

/// closest in hover, coordinated in cruise, the velocity-weighted blend between.
class BlendedLookup final : public OptimalLookupBase {
 public:
  /// w(V) = 0 at and below this speed [m/s]: the coordinated rule's velocity frame, undefined at rest
  /// and turning with the error velocity near it (docs/control.md, section 10), is not used there.
  static constexpr double kBlendZeroBelow_mps = 1.0;
  /// w(V) = 1 at and above this speed [m/s] (the helix of thesis fig. 5-4 flies at 4 m/s).
  static constexpr double kBlendOneAbove_mps = 4.0;

  explicit BlendedLookup(double max_thrust_N = std::numeric_limits<double>::infinity()) : OptimalLookupBase(max_thrust_N) {}
  LookupResult lookup(const LookupRequest& request, const ForceModel& model) override;
  std::string name() const override { return "blended"; }
  std::unique_ptr<LookupRule> clone() const override { return std::make_unique<BlendedLookup>(*this); }

  /// w, w', w'' at the speed V [m/s]: the quintic smoothstep 6 s^5 - 15 s^4 + 10 s^3 of
  /// s = (V - kBlendZeroBelow_mps) / (kBlendOneAbove_mps - kBlendZeroBelow_mps) clamped to [0, 1]
  /// (C^2: its first and second derivatives vanish at both ends).
  static std::array<double, 3> weight(double V_mps);

 private:
  CoordinatedLookup coordinated_;
};

}  // namespace aerobat::control
