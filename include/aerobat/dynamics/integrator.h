// Time integration on SE(3): classical Runge-Kutta 4 on (p, q, v, w) with the quaternion renormalised
// after every step (so R stays orthogonal to rounding), and an error-controlled Dormand-Prince 5(4)
// variant for open-loop runs. `f(t, state)` returns the StateDerivative.
#pragma once

#include <cmath>
#include <functional>

#include "aerobat/dynamics/vehicle.h"
#include "aerobat/math/rk4.h"

namespace aerobat::dynamics {

/// k1 + 2 (k2 + k3) + k4 of four state derivatives, part by part (math/rk4.h).
inline StateDerivative rk4_weighted_sum(const StateDerivative& k1, const StateDerivative& k2, const StateDerivative& k3,
                                        const StateDerivative& k4) {
  StateDerivative sum;
  sum.p_dot_I_mps = math::rk4_weighted_sum(k1.p_dot_I_mps, k2.p_dot_I_mps, k3.p_dot_I_mps, k4.p_dot_I_mps);
  sum.q_dot = math::rk4_weighted_sum(k1.q_dot, k2.q_dot, k3.q_dot, k4.q_dot);
  sum.v_dot_B_mps2 = math::rk4_weighted_sum(k1.v_dot_B_mps2, k2.v_dot_B_mps2, k3.v_dot_B_mps2, k4.v_dot_B_mps2);
  sum.w_dot_B_radps2 = math::rk4_weighted_sum(k1.w_dot_B_radps2, k2.w_dot_B_radps2, k3.w_dot_B_radps2, k4.w_dot_B_radps2);
  return sum;
}

/// One RK4 step (math/rk4.h) of size h [s] on the rigid body, the quaternion renormalised after it.
template <typename Dynamics>
RigidBodyState rk4_step(const Dynamics& f, double t, const RigidBodyState& x, double h) {
  RigidBodyState next = math::rk4_step(
      t, x, h, [&](int, double t_stage, const RigidBodyState& x_stage) { return f(t_stage, x_stage); },
      [](const RigidBodyState& s, const StateDerivative& d, double c) { return advance(s, d, c); },
      [](const StateDerivative& k1, const StateDerivative& k2, const StateDerivative& k3, const StateDerivative& k4) {
        return rk4_weighted_sum(k1, k2, k3, k4);
      });
  next.q_IB.normalize();
  return next;
}

struct AdaptiveOptions {
  double relative_tolerance = 1e-9;   ///< of the error norm, in (0, 1)
  double absolute_tolerance = 1e-12;  ///< of the error norm, finite and >= 0
  double initial_step_s = 1e-3;       ///< in [min_step_s, max_step_s]
  double min_step_s = 1e-10;          ///< the run fails below it; finite and > 0
  double max_step_s = 0.1;            ///< finite and >= min_step_s
  long max_steps = 10000000;          ///< accepted plus rejected steps, >= 1
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

struct AdaptiveResult {
  RigidBodyState state;
  bool ok = false;        ///< false if the step size fell below min_step_s or max_steps was reached
  long accepted = 0, rejected = 0;
};

using DynamicsFunction = std::function<StateDerivative(double, const RigidBodyState&)>;

/// Integrates from t0 to t1 with Dormand-Prince 5(4) and an error norm mixing relative and absolute
/// tolerances over all 13 state components. Never returns an unflagged failure.
/// @throws InputError if the options are out of range (AdaptiveOptions::validate).
AdaptiveResult integrate_adaptive(const DynamicsFunction& f, double t0, const RigidBodyState& x0, double t1,
                                  const AdaptiveOptions& options = {});

}  // namespace aerobat::dynamics
