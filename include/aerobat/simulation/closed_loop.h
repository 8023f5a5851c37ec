// The closed loop of thesis ch. 7: a plant (vehicle), an estimator (true state plus seeded noise), a
// trajectory and the controller, stepped at a fixed rate. Update order per step, as in the thesis:
// vehicle, estimator, trajectory, controller. Thrust is a state (T, T') driven by the controller's T''.
#pragma once

#include <functional>
#include <limits>
#include <random>
#include <string>

#include "aerobat/control/controller.h"
#include "aerobat/dynamics/vehicle.h"

namespace aerobat::simulation {

/// Zero-mean Gaussian measurement noise (standard deviations); all zero: the true state.
struct EstimatorNoise {
  double position_m = 0.0, velocity_mps = 0.0, attitude_rad = 0.0, rate_radps = 0.0;  ///< each finite and >= 0
  unsigned seed = 1;
  bool any() const { return position_m > 0 || velocity_mps > 0 || attitude_rad > 0 || rate_radps > 0; }
  /// @throws InputError naming the first standard deviation that is not finite and >= 0, and its value.
  void validate() const;
};

class Estimator {
 public:
  /// @throws InputError if the noise is out of range (EstimatorNoise::validate).
  explicit Estimator(EstimatorNoise noise);
  dynamics::RigidBodyState measure(const dynamics::RigidBodyState& truth);

 private:
  EstimatorNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// The most steps one run may take: 10^8 (a day of flight at 1 ms; beyond it duration_s / dt_s is a
/// typo, and std::lround of it would overflow long for dt_s = 1e-300).
constexpr double kMaxSteps = 1e8;

struct ClosedLoopOptions {
  double dt_s = 1e-3;        ///< finite and > 0
  double duration_s = 10.0;  ///< finite and > 0, and duration_s / dt_s within [1, kMaxSteps]
  /// Evaluate the controller at every Runge-Kutta stage on the true state (the continuous-time closed
  /// loop, used to check the Lyapunov decrease); otherwise hold its output over each step (sampled
  /// control, as on the aircraft) and feed it the estimator's state.
  bool control_at_stages = false;
  /// Bounds beyond which the run is lost (simulation/outcome.h). The position and rate bounds always
  /// stop the run; the others stop it when stop_when_lost is set, and otherwise are recorded.
  double lost_position_m = 50.0;      ///< position error [m]
  double lost_rate_radps = 200.0;     ///< body rate [rad/s] (about 32 rev/s)
  double lost_attitude_s = 1.0;       ///< attitude error above 90 deg for longer than this [s]
  double lost_limit_s = 0.2;          ///< thrust or moment beyond their bounds for longer than this [s]
  double lost_thrust_N = std::numeric_limits<double>::infinity();   ///< thrust state beyond this [N]
  double lost_moment_Nm = std::numeric_limits<double>::infinity();  ///< commanded moment norm beyond this [N m]
  bool stop_when_lost = true;
  /// Initial errors: added to the reference position (in I), to the reference velocity (in I), and
  /// applied to the reference attitude as R = R_d exp([offset]x) (a rotation vector in B).
  Eigen::Vector3d initial_position_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_velocity_offset_I_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_attitude_offset_B_rad = Eigen::Vector3d::Zero();
  /// dt_s and duration_s as above, every lost_* bound > 0 (infinity: no bound), the initial offsets finite.
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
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

/// How a run ended. Lost and diverged runs carry the time and the reason of the first loss.
enum class Termination {
  kCompleted,  ///< ran to the end and was never lost
  kLost,       ///< a loss bound was crossed (the run stopped there unless stop_when_lost is false)
  kDiverged,   ///< numerical divergence: a non-finite state, or a Runge-Kutta stage left the valid set
};
const char* to_string(Termination termination);

struct ClosedLoopResult {
  Termination termination = Termination::kCompleted;
  double stopped_at_s = 0.0;  ///< lost or diverged: time of the first loss or of the divergence
  std::string reason;         ///< lost or diverged: what crossed which bound
  long steps = 0;
  bool completed() const { return termination == Termination::kCompleted; }
  bool diverged() const { return termination == Termination::kDiverged; }
  bool lost() const { return termination == Termination::kLost; }
};

/// Starts on the reference at t = 0 in the look-up's attitude and thrust (plus the position offset),
/// and runs to `duration_s`, calling `on_step` for every step. Never throws on divergence or loss:
/// reports them. A NumericalError from the plant or the controller is a divergence; an InputError or an
/// InternalError raised inside the run is a bug and propagates.
/// @throws InputError if the options are out of range (ClosedLoopOptions::validate: e.g. dt_s not > 0, or
///         no step or more than kMaxSteps).
ClosedLoopResult run_closed_loop(const dynamics::Vehicle& plant, control::Controller& controller,
                                 const control::Trajectory& trajectory, Estimator& estimator,
                                 const ClosedLoopOptions& options, const std::function<void(const StepRecord&)>& on_step);

}  // namespace aerobat::simulation
