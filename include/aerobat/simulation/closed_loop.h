// The closed loop of thesis ch. 7: a plant (vehicle), an estimator (true state plus seeded noise), a
// trajectory and the controller, stepped at a fixed rate. Update order per step, as in the thesis:
// vehicle, estimator, trajectory, controller. Thrust is a state (T, T') driven by the controller's T''.
#pragma once

#include <functional>
#include <random>
#include <string>

#include "aerobat/control/backstepping.h"
#include "aerobat/dynamics/vehicle.h"

namespace aerobat::simulation {

/// Zero-mean Gaussian measurement noise (standard deviations); all zero: the true state.
struct EstimatorNoise {
  double position_m = 0.0, velocity_mps = 0.0, attitude_rad = 0.0, rate_radps = 0.0;
  unsigned seed = 1;
  bool any() const { return position_m > 0 || velocity_mps > 0 || attitude_rad > 0 || rate_radps > 0; }
};

class Estimator {
 public:
  explicit Estimator(EstimatorNoise noise) : noise_(noise), rng_(noise.seed) {}
  dynamics::RigidBodyState measure(const dynamics::RigidBodyState& truth);

 private:
  EstimatorNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

struct ClosedLoopOptions {
  double dt_s = 1e-3;
  double duration_s = 10.0;
  /// Evaluate the controller at every Runge-Kutta stage on the true state (the continuous-time closed
  /// loop, used to check the Lyapunov decrease); otherwise hold its output over each step (sampled
  /// control, as on the aircraft) and feed it the estimator's state.
  bool control_at_stages = false;
  double divergence_position_m = 50.0;  ///< position error beyond which the run counts as diverged
  /// Body rate beyond which the attitude counts as blown up (diverged) [rad/s]; about 32 rev/s.
  double divergence_rate_radps = 200.0;
  /// Initial errors: added to the reference position (in I), to the reference velocity (in I), and
  /// applied to the reference attitude as R = R_d exp([offset]x) (a rotation vector in B).
  Eigen::Vector3d initial_position_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_velocity_offset_I_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_attitude_offset_B_rad = Eigen::Vector3d::Zero();
};

/// One step's record, at its start time.
struct StepRecord {
  double t_s = 0.0;
  dynamics::RigidBodyState state;
  dynamics::RigidBodyState measured;  ///< what the estimator gave the controller (= state without noise)
  double thrust_N = 0.0, thrust_rate_Nps = 0.0;
  control::TrajectorySample reference;
  control::ControllerOutput control;
  Eigen::Vector3d w_dot_B_radps2 = Eigen::Vector3d::Zero();  ///< the plant's angular acceleration
};

struct ClosedLoopResult {
  bool diverged = false;
  double diverged_at_s = 0.0;
  std::string reason;
  long steps = 0;
};

/// Starts on the reference at t = 0 in the look-up's attitude and thrust (plus the position offset),
/// and runs to `duration_s`, calling `on_step` for every step. Never throws on divergence: reports it.
ClosedLoopResult run_closed_loop(const dynamics::Vehicle& plant, control::BacksteppingController& controller,
                                 const control::Trajectory& trajectory, Estimator& estimator,
                                 const ClosedLoopOptions& options, const std::function<void(const StepRecord&)>& on_step);

}  // namespace aerobat::simulation
