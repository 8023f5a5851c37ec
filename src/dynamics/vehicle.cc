#include "aerobat/dynamics/vehicle.h"

#include <cmath>

#include "aerobat/dynamics/rigid_body.h"
#include "aerobat/error.h"
#include "aerobat/io/checks.h"

namespace aerobat::dynamics {

namespace {

constexpr double kQuaternionNormTolerance = 1e-3;

void require_finite(const Eigen::Vector3d& v, const char* field) {
  if (!v.allFinite()) {
    throw NumericalError(std::string(field) + " is not finite: [" + std::to_string(v.x()) + ", " +
                         std::to_string(v.y()) + ", " + std::to_string(v.z()) + "]");
  }
}

}  // namespace

const io::NameTable<MomentPremise>& moment_premise_names() {
  static const io::NameTable<MomentPremise> table = {{"net", MomentPremise::kNet},
                                                     {"airframe_unmodelled", MomentPremise::kAirframeUnmodelled}};
  return table;
}

const char* to_string(MomentPremise premise) { return io::name_of(moment_premise_names(), premise).c_str(); }

bool RigidBodyState::valid() const {
  return p_I_m.allFinite() && q_IB.coeffs().allFinite() && v_B_mps.allFinite() && w_B_radps.allFinite() &&
         std::abs(q_IB.norm() - 1.0) < kQuaternionNormTolerance;
}

void VehicleOptions::validate() const {
  if (!max_moment_B_Nm) return;
  for (int i = 0; i < 3; ++i) {
    const double limit = (*max_moment_B_Nm)[i];
    if (!(limit > 0.0)) {
      throw InputError("", 0, "max_moment_B_Nm", "every moment limit must be > 0 (infinity: no clamp)",
                       io::number_text(limit));
    }
  }
}

Vehicle::Vehicle(const geometry::Planform& planform, std::shared_ptr<const AeroModel> aero, VehicleOptions options)
    : propeller_(PropellerModel::from_planform(planform, options.wake)), aero_(std::move(aero)), options_(options) {
  options_.validate();
  if (!planform.mass) {
    throw InputError(planform.source_file, 0, "mass_properties", "the flight models need mass properties");
  }
  AEROBAT_ASSERT(aero_ != nullptr, "Vehicle needs an aerodynamic model");
  mass_kg_ = planform.mass->mass_kg;
  J_ = planform.mass->inertia_B_kg_m2;
  J_inverse_ = J_.inverse();
}

Inputs Vehicle::saturate(const Inputs& in) const {
  Inputs out = in;
  if (options_.saturate_thrust) out.thrust_N = std::clamp(in.thrust_N, 0.0, propeller_.max_thrust_N());
  if (options_.max_moment_B_Nm) {
    out.moment_B_Nm = in.moment_B_Nm.cwiseMax(-*options_.max_moment_B_Nm).cwiseMin(*options_.max_moment_B_Nm);
  }
  return out;
}

Wrench Vehicle::applied_wrench(const RigidBodyState& s, const Inputs& in) const {
  const Inputs u = saturate(in);
  const double wake = propeller_.wake_velocity_mps(u.thrust_N, s.v_B_mps.x());
  Wrench w = aero_->wrench(s.v_B_mps, s.w_B_radps, wake);
  w.force_B_N.x() += u.thrust_N;  // eq. 2.14
  // The net-moment premise (thesis ch. 4): the control surfaces cancel the airframe's own aerodynamic
  // moment, so the body moment is the commanded one.
  if (options_.moment == MomentPremise::kNet) w.moment_B_Nm.setZero();
  w.moment_B_Nm += u.moment_B_Nm;
  return w;
}

void kinematics(const RigidBodyState& s, StateDerivative& d) {
  d.p_dot_I_mps = position_rate_I_mps(s.q_IB.normalized(), s.v_B_mps);  // eq. 3.3
  d.q_dot = quaternion_rate(s.q_IB, s.w_B_radps);
}

StateDerivative Vehicle::derivative(const RigidBodyState& s, const Inputs& in) const {
  require_finite(s.p_I_m, "state.p_I_m");
  require_finite(s.v_B_mps, "state.v_B_mps");
  require_finite(s.w_B_radps, "state.w_B_radps");
  // Runge-Kutta stages evaluate slightly non-unit quaternions; anything further off is not an attitude.
  if (!s.q_IB.coeffs().allFinite() || !(std::abs(s.q_IB.norm() - 1.0) < kQuaternionNormTolerance)) {
    throw NumericalError("state.q_IB is not a finite unit quaternion (norm " + std::to_string(s.q_IB.norm()) + ")");
  }
  if (!std::isfinite(in.thrust_N)) throw NumericalError("inputs.thrust_N is not finite: " + std::to_string(in.thrust_N));
  require_finite(in.moment_B_Nm, "inputs.moment_B_Nm");

  StateDerivative d;
  kinematics(s, d);
  const Wrench w = applied_wrench(s, in);
  // Eqs. 3.4-3.6 (rigid_body.h), with the rotor's angular momentum along +x_B.
  const Eigen::Vector3d gravity_B = gravity_B_mps2(s.q_IB.normalized(), kStandardGravity_mps2);
  d.v_dot_B_mps2 = velocity_rate_B_mps2(s.w_B_radps, s.v_B_mps, w.force_B_N, mass_kg_, gravity_B);
  const Eigen::Vector3d rotor_momentum_B =
      options_.gyroscopic ? propeller_.rotor_angular_momentum_B(saturate(in).thrust_N) : Eigen::Vector3d::Zero();
  d.w_dot_B_radps2 = angular_acceleration_B_radps2(J_, J_inverse_, s.w_B_radps,
                                                   options_.gyroscopic ? &rotor_momentum_B : nullptr, w.moment_B_Nm);
  return d;
}

RigidBodyState advance(const RigidBodyState& s, const StateDerivative& d, double h) {
  RigidBodyState out;
  out.p_I_m = s.p_I_m + h * d.p_dot_I_mps;
  out.q_IB = Eigen::Quaterniond(s.q_IB.w() + h * d.q_dot[0], s.q_IB.x() + h * d.q_dot[1], s.q_IB.y() + h * d.q_dot[2],
                                s.q_IB.z() + h * d.q_dot[3]);
  out.v_B_mps = s.v_B_mps + h * d.v_dot_B_mps2;
  out.w_B_radps = s.w_B_radps + h * d.w_dot_B_radps2;
  return out;
}

}  // namespace aerobat::dynamics
