#include "aerobat/simulation/closed_loop.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "aerobat/dynamics/integrator.h"
#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/math/rk4.h"
#include "aerobat/math/scalar.h"

namespace aerobat::simulation {

void EstimatorNoise::validate() const {
  io::require_finite_non_negative("position_m", position_m);
  io::require_finite_non_negative("velocity_mps", velocity_mps);
  io::require_finite_non_negative("attitude_rad", attitude_rad);
  io::require_finite_non_negative("rate_radps", rate_radps);
}

Estimator::Estimator(EstimatorNoise noise) : noise_(noise), rng_(noise.seed) { noise_.validate(); }

dynamics::RigidBodyState Estimator::measure(const dynamics::RigidBodyState& truth) {
  if (!noise_.any()) return truth;
  auto gaussian = [&](double sigma) {
    return Eigen::Vector3d(sigma * normal_(rng_), sigma * normal_(rng_), sigma * normal_(rng_));
  };
  dynamics::RigidBodyState m = truth;
  m.p_I_m += gaussian(noise_.position_m);
  m.v_B_mps += gaussian(noise_.velocity_mps);
  m.w_B_radps += gaussian(noise_.rate_radps);
  const Eigen::Vector3d tilt = gaussian(noise_.attitude_rad);
  m.q_IB = (truth.q_IB * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.norm() > 0 ? Eigen::Vector3d(tilt.normalized())
                                                                                            : Eigen::Vector3d::UnitX())))
               .normalized();
  return m;
}

namespace {

struct Extended {
  dynamics::RigidBodyState s;
  double T = 0.0, T1 = 0.0;
};

struct ExtendedDerivative {
  dynamics::StateDerivative d;
  double T_dot = 0.0, T1_dot = 0.0;
};

Extended advance(const Extended& x, const ExtendedDerivative& k, double h) {
  return {dynamics::advance(x.s, k.d, h), x.T + h * k.T_dot, x.T1 + h * k.T1_dot};
}

ExtendedDerivative rk4_weighted_sum(const ExtendedDerivative& k1, const ExtendedDerivative& k2,
                                    const ExtendedDerivative& k3, const ExtendedDerivative& k4) {
  return {dynamics::rk4_weighted_sum(k1.d, k2.d, k3.d, k4.d), math::rk4_weighted_sum(k1.T_dot, k2.T_dot, k3.T_dot, k4.T_dot),
          math::rk4_weighted_sum(k1.T1_dot, k2.T1_dot, k3.T1_dot, k4.T1_dot)};
}

}  // namespace

void ClosedLoopOptions::validate() const {
  io::require_finite_positive("dt_s", dt_s);
  io::require_finite_positive("duration_s", duration_s);
  const double steps = duration_s / dt_s;
  if (!(steps >= 1.0 && steps <= kMaxSteps)) {
    throw InputError("", 0, "duration_s", "duration_s / dt_s must give between 1 and 10^8 steps",
                     "duration_s " + io::number_text(duration_s) + " / dt_s " + io::number_text(dt_s) + " = " +
                         io::number_text(steps));
  }
  const std::pair<const char*, double> bounds[] = {{"lost_position_m", lost_position_m},
                                                   {"lost_rate_radps", lost_rate_radps},
                                                   {"lost_attitude_s", lost_attitude_s},
                                                   {"lost_limit_s", lost_limit_s},
                                                   {"lost_thrust_N", lost_thrust_N},
                                                   {"lost_moment_Nm", lost_moment_Nm}};
  for (const auto& [name, bound] : bounds) io::require_positive_bound(name, bound);
  const std::pair<const char*, const Eigen::Vector3d*> offsets[] = {
      {"initial_position_offset_m", &initial_position_offset_m},
      {"initial_velocity_offset_I_mps", &initial_velocity_offset_I_mps},
      {"initial_attitude_offset_B_rad", &initial_attitude_offset_B_rad}};
  for (const auto& [name, offset] : offsets) {
    for (int i = 0; i < 3; ++i) {
      if (!std::isfinite((*offset)[i])) throw InputError("", 0, name, "must be finite", io::number_text((*offset)[i]));
    }
  }
}

const char* to_string(Termination termination) {
  switch (termination) {
    case Termination::kCompleted: return "completed";
    case Termination::kLost: return "lost";
    case Termination::kDiverged: return "diverged";
  }
  return "unknown";
}

ClosedLoopResult run_closed_loop(const dynamics::Vehicle& plant, control::Controller& controller,
                                 const control::Trajectory& trajectory, Estimator& estimator,
                                 const ClosedLoopOptions& o, const std::function<void(const StepRecord&)>& on_step) {
  o.validate();
  // Initial state: on the reference, in the look-up's attitude, thrust and rates.
  const control::TrajectorySample ref0 = trajectory.sample(0.0);
  control::ControllerInput probe;
  probe.state.p_I_m = ref0.p_I[0];
  probe.state.v_B_mps = ref0.p_I[1];  // R = I for the probe; refined below
  probe.thrust_N = plant.weight_N();
  Extended x;
  for (int pass = 0; pass < 3; ++pass) {  // the look-up depends on the state it produces: iterate
    const control::LookupResult L = controller.lookup_only(ref0, probe);
    probe.state.q_IB = Eigen::Quaterniond(L.R_d).normalized();
    probe.state.v_B_mps = L.R_d.transpose() * ref0.p_I[1];
    probe.state.w_B_radps = L.w_d_B;
    probe.thrust_N = L.T_d;
    probe.thrust_rate_Nps = L.T_d_dot;
  }
  x.s = probe.state;
  x.s.p_I_m += o.initial_position_offset_m;
  const Eigen::Vector3d v_I_mps = x.s.q_IB * x.s.v_B_mps + o.initial_velocity_offset_I_mps;
  const double tilt_rad = o.initial_attitude_offset_B_rad.norm();
  if (tilt_rad > 0.0) {
    x.s.q_IB = (x.s.q_IB * Eigen::Quaterniond(Eigen::AngleAxisd(tilt_rad, o.initial_attitude_offset_B_rad / tilt_rad)))
                   .normalized();
  }
  x.s.v_B_mps = x.s.q_IB.conjugate() * v_I_mps;
  x.T = probe.thrust_N;
  x.T1 = probe.thrust_rate_Nps;

  ClosedLoopResult result;
  const long steps = static_cast<long>(std::round(o.duration_s / o.dt_s));  // in [1, kMaxSteps]: validate()
  // The first loss: recorded once; the run stops there when the options say so.
  auto lose = [&](double t, const std::string& why) {
    if (result.termination != Termination::kCompleted) return;
    result.termination = Termination::kLost;
    result.stopped_at_s = t;
    result.reason = why;
  };
  // Starts of the current spells of attitude error above 90 deg, of thrust and of moment beyond their bounds.
  double inverted_since_s = -1.0, thrust_since_s = -1.0, moment_since_s = -1.0;
  auto spell = [](bool beyond, double t, double& since) {
    if (!beyond) {
      since = -1.0;
      return 0.0;
    }
    if (since < 0.0) since = t;
    return t - since;
  };
  control::ControllerOutput held;
  auto derivative = [&](double t, const Extended& state, bool recompute) {
    if (recompute) {
      control::ControllerInput in{state.s, state.T, state.T1};
      held = controller.compute(trajectory.sample(t), in);
    }
    ExtendedDerivative k;
    k.d = plant.derivative(state.s, dynamics::Inputs{state.T, held.moment_B_Nm});
    k.T_dot = state.T1;
    k.T1_dot = held.thrust_ddot_Nps2;
    return k;
  };
  // The reference at the end of step n is the reference at the start of step n + 1: sampled once, used
  // for step n's divergence check and as step n + 1's reference (the trajectory is a pure function of t).
  control::TrajectorySample reference = ref0;
  for (long n = 0; n < steps; ++n) {
    const double t = static_cast<double>(n) * o.dt_s, h = o.dt_s;
    StepRecord rec;
    rec.t_s = t;
    rec.state = x.s;
    rec.measured = x.s;
    rec.thrust_N = x.T;
    rec.thrust_rate_Nps = x.T1;
    rec.reference = reference;
    // Controller on the estimator's view of the state (sampled control), or inside the stages.
    if (!o.control_at_stages) {
      control::ControllerInput in{estimator.measure(x.s), x.T, x.T1};
      rec.measured = in.state;
      held = controller.compute(rec.reference, in);
    }
    const bool stages = o.control_at_stages;
    try {
      // RK4 (math/rk4.h) on the plant and the thrust's two integrators; the step's record takes the
      // controller's output and the angular acceleration of the first stage.
      x = math::rk4_step(
          t, x, h,
          [&](int stage, double t_stage, const Extended& x_stage) {
            const ExtendedDerivative k = derivative(t_stage, x_stage, stages);
            if (stage == 0) {
              rec.control = held;
              rec.w_dot_B_radps2 = k.d.w_dot_B_radps2;
            }
            return k;
          },
          [](const Extended& s, const ExtendedDerivative& k, double c) { return advance(s, k, c); },
          [](const ExtendedDerivative& k1, const ExtendedDerivative& k2, const ExtendedDerivative& k3,
             const ExtendedDerivative& k4) { return rk4_weighted_sum(k1, k2, k3, k4); });
      x.s.q_IB.normalize();
    } catch (const NumericalError& e) {  // a stage left the valid set: the loop has blown up numerically
      result.termination = Termination::kDiverged;
      result.stopped_at_s = t;
      result.reason = std::string("a Runge-Kutta stage left the valid set (") + e.what() + ")";
      break;
    }
    if (on_step) on_step(rec);
    ++result.steps;
    reference = trajectory.sample(static_cast<double>(n + 1) * o.dt_s);  // at t + h (to rounding of t + h)
    const double error = (x.s.p_I_m - reference.p_I[0]).norm();
    const double rate_radps = x.s.w_B_radps.norm();
    if (!x.s.valid() || !std::isfinite(x.T) || !std::isfinite(error) || !std::isfinite(rate_radps)) {
      result.termination = Termination::kDiverged;
      result.stopped_at_s = t + h;
      result.reason = "non-finite state";
      break;
    }
    char reason[160];
    // The hard bounds stop the run whatever stop_when_lost says: beyond them it only heads for overflow.
    if (!(error <= o.lost_position_m) || !(rate_radps <= o.lost_rate_radps)) {
      if (!(error <= o.lost_position_m)) {
        std::snprintf(reason, sizeof reason, "position error %.4g m > %.4g m", error, o.lost_position_m);
      } else {
        std::snprintf(reason, sizeof reason, "body rate %.4g rad/s > %.4g rad/s", rate_radps, o.lost_rate_radps);
      }
      lose(t + h, reason);
      result.stopped_at_s = std::min(result.stopped_at_s, t + h);
      break;
    }
    // The step's own record: the attitude error and the moment the controller commanded over it.
    const double attitude_error_rad = rec.control.attitude_error_rad.norm();
    if (spell(attitude_error_rad > 0.5 * math::kPi, t, inverted_since_s) + h > o.lost_attitude_s) {
      std::snprintf(reason, sizeof reason, "attitude error above 90 deg for more than %.4g s", o.lost_attitude_s);
      lose(t + h, reason);
    }
    if (spell(!(std::abs(x.T) <= o.lost_thrust_N), t, thrust_since_s) + h > o.lost_limit_s) {
      std::snprintf(reason, sizeof reason, "thrust %.4g N beyond %.4g N for more than %.4g s", x.T, o.lost_thrust_N,
                    o.lost_limit_s);
      lose(t + h, reason);
    }
    const double moment_Nm = rec.control.moment_B_Nm.norm();
    if (spell(!(moment_Nm <= o.lost_moment_Nm), t, moment_since_s) + h > o.lost_limit_s) {
      std::snprintf(reason, sizeof reason, "commanded moment %.4g N m beyond %.4g N m for more than %.4g s", moment_Nm,
                    o.lost_moment_Nm, o.lost_limit_s);
      lose(t + h, reason);
    }
    if (result.lost() && o.stop_when_lost) break;
  }
  return result;
}

}  // namespace aerobat::simulation
