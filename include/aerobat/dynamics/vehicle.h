// The vehicle: rigid body with the propeller's angular momentum (eqs. 3.4-3.6), thrust along +x_B, an
// aerodynamic model, gravity, and an ideal moment actuator with optional saturation.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/dynamics/state.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/io/names.h"

namespace aerobat::dynamics {

/// What the commanded body moment means (thesis ch. 4: "we can achieve any moment desired").
enum class MomentPremise {
  /// The thesis's premise: the commanded moment is the net body moment; the control surfaces cancel the
  /// airframe's own aerodynamic moment, whatever it is. The aerodynamic model's forces still act.
  kNet,
  /// The commanded moment adds to the airframe's aerodynamic moment, which the controller does not know:
  /// a test of moment authority, not of the thesis's force-model assumption.
  kAirframeUnmodelled,
};
/// The premises' names: "net", "airframe_unmodelled".
const io::NameTable<MomentPremise>& moment_premise_names();
const char* to_string(MomentPremise premise);

struct VehicleOptions {
  WakeModel wake = WakeModel::kStatic;
  bool gyroscopic = true;            ///< include J_r w_r in eq. 3.6
  bool saturate_thrust = false;      ///< clamp thrust to [0, max_thrust_N] of the planform
  std::optional<Eigen::Vector3d> max_moment_B_Nm;  ///< clamp each body-moment component to +-limit (> 0)
  /// Default: the aerodynamic model's moment acts on the body beside the commanded one.
  MomentPremise moment = MomentPremise::kAirframeUnmodelled;
  /// @throws InputError naming max_moment_B_Nm and the first limit that is not > 0 (infinity: no clamp).
  void validate() const;
};

class Vehicle {
 public:
  /// @throws InputError if the planform lacks mass properties or a propeller, or the options are out of
  ///         range (VehicleOptions::validate); InternalError if `aero` is null.
  Vehicle(const geometry::Planform& planform, std::shared_ptr<const AeroModel> aero, VehicleOptions options = {});

  /// Time derivative of the state under the (saturated) inputs.
  /// @throws NumericalError naming the offending part if the state or inputs are not finite or the
  ///         quaternion is off the unit sphere (a computation that blew up, not bad user input).
  StateDerivative derivative(const RigidBodyState& state, const Inputs& inputs) const;

  /// Aerodynamic plus thrust wrench about the CG in B (gravity excluded), after saturation.
  Wrench applied_wrench(const RigidBodyState& state, const Inputs& inputs) const;
  /// Inputs after the configured saturation.
  Inputs saturate(const Inputs& inputs) const;

  double mass_kg() const { return mass_kg_; }
  const Eigen::Matrix3d& inertia_B_kg_m2() const { return J_; }
  const PropellerModel& propeller() const { return propeller_; }
  const AeroModel& aero() const { return *aero_; }
  const VehicleOptions& options() const { return options_; }
  /// Weight [N] = m g.
  double weight_N() const { return mass_kg_ * kStandardGravity_mps2; }

 private:
  double mass_kg_ = 0.0;
  Eigen::Matrix3d J_ = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d J_inverse_ = Eigen::Matrix3d::Identity();
  PropellerModel propeller_;
  std::shared_ptr<const AeroModel> aero_;
  VehicleOptions options_;
};

/// Adds h * derivative to the state (the quaternion is not renormalised: integrators do that).
RigidBodyState advance(const RigidBodyState& state, const StateDerivative& d, double h);

/// Kinematic part shared by every model: p' = R v and q' = q (0, w) / 2.
void kinematics(const RigidBodyState& state, StateDerivative& d);

}  // namespace aerobat::dynamics
