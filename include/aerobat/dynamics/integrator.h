// Time integration on SE(3): classical Runge-Kutta 4 on (p, q, v, w) with the quaternion renormalised
// after every step (so R stays orthogonal to rounding), and an error-controlled Dormand-Prince 5(4)
// variant for open-loop runs. `f(t, state)` returns the StateDerivative.
#pragma once

#include <cmath>
#include <functional>

#include "aerobat/dynamics/vehicle.h"

namespace aerobat::dynamics {

/// One RK4 step of size h [s].
template <typename Dynamics>
RigidBodyState rk4_step(const Dynamics& f, double t, const RigidBodyState& x, double h) {
  const StateDerivative k1 = f(t, x);
  const StateDerivative k2 = f(t + 0.5 * h, advance(x, k1, 0.5 * h));
  const StateDerivative k3 = f(t + 0.5 * h, advance(x, k2, 0.5 * h));
  const StateDerivative k4 = f(t + h, advance(x, k3, h));
  StateDerivative sum;
  sum.p_dot_I_mps = k1.p_dot_I_mps + 2.0 * (k2.p_dot_I_mps + k3.p_dot_I_mps) + k4.p_dot_I_mps;
  sum.q_dot = k1.q_dot + 2.0 * (k2.q_dot + k3.q_dot) + k4.q_dot;
  sum.v_dot_B_mps2 = k1.v_dot_B_mps2 + 2.0 * (k2.v_dot_B_mps2 + k3.v_dot_B_mps2) + k4.v_dot_B_mps2;
  sum.w_dot_B_radps2 = k1.w_dot_B_radps2 + 2.0 * (k2.w_dot_B_radps2 + k3.w_dot_B_radps2) + k4.w_dot_B_radps2;
  RigidBodyState next = advance(x, sum, h / 6.0);
  next.q_IB.normalize();
  return next;
}

struct AdaptiveOptions {
  double relative_tolerance = 1e-9;
  double absolute_tolerance = 1e-12;
  double initial_step_s = 1e-3;
  double min_step_s = 1e-10;
  double max_step_s = 0.1;
  long max_steps = 10000000;
};

struct AdaptiveResult {
  RigidBodyState state;
  bool ok = false;        ///< false if the step size fell below min_step_s or max_steps was reached
  long accepted = 0, rejected = 0;
};

using DynamicsFunction = std::function<StateDerivative(double, const RigidBodyState&)>;

/// Integrates from t0 to t1 with Dormand-Prince 5(4) and an error norm mixing relative and absolute
/// tolerances over all 13 state components. Never returns an unflagged failure.
AdaptiveResult integrate_adaptive(const DynamicsFunction& f, double t0, const RigidBodyState& x0, double t1,
                                  const AdaptiveOptions& options = {});

}  // namespace aerobat::dynamics
