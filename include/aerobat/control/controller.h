// What every trajectory-tracking controller of the toolkit is to the closed loop (simulation/closed_loop.h):
// given the trajectory's sample and the measured state with the controller's own thrust states, a body
// moment and the thrust's second derivative. The back-stepping controller of thesis ch. 4
// (control/backstepping.h) and the gain-scheduled LQR baseline (control/lqr.h) are the two; a scenario
// names one (docs/scenario-format.md, `controller.law`).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "aerobat/control/lookup.h"
#include "aerobat/control/trajectory.h"
#include "aerobat/dynamics/state.h"
#include "aerobat/io/names.h"

namespace aerobat::control {

/// What the controller measures (from the estimator) and its own thrust states.
struct ControllerInput {
  dynamics::RigidBodyState state;
  double thrust_N = 0.0;
  double thrust_rate_Nps = 0.0;
};

struct ControllerOutput {
  Eigen::Vector3d moment_B_Nm = Eigen::Vector3d::Zero();
  double thrust_ddot_Nps2 = 0.0;  ///< the input of the extended thrust dynamics
  /// The controller's Lyapunov function V and its predicted rate on the exact model (<= 0), for a
  /// controller that states one (Controller::states_lyapunov); 0 and 0 otherwise.
  double lyapunov = 0.0;
  double lyapunov_rate = 0.0;
  Eigen::Vector3d position_error_I_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_error_rad = Eigen::Vector3d::Zero();  ///< psi = log(R_d^T R), in B
  Eigen::Vector3d acceleration_desired_I_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_dot_command_B_radps2 = Eigen::Vector3d::Zero();
  LookupResult lookup;  ///< the desired attitude and thrust this output tracks
};

/// The controllers a scenario can name.
enum class ControllerLaw {
  kBackstepping,  ///< thesis ch. 4 (control/backstepping.h)
  kLqr,           ///< the gain-scheduled LQR baseline (control/lqr.h)
};
/// "backstepping", "lqr": as a scenario's `controller.law` and Controller::name() spell them.
const io::NameTable<ControllerLaw>& controller_law_names();
const char* to_string(ControllerLaw law);

class Controller {
 public:
  virtual ~Controller() = default;
  /// One evaluation of the law. May keep warm starts between calls (a trajectory is tracked
  /// continuously). @throws NumericalError when it cannot produce a finite command.
  virtual ControllerOutput compute(const TrajectorySample& reference, const ControllerInput& input) = 0;
  /// The desired attitude and thrust (with their derivatives) that compute() would track at this reference
  /// and state, without touching the warm starts: what the closed loop starts the aircraft in.
  virtual LookupResult lookup_only(const TrajectorySample& reference, const ControllerInput& input) const = 0;
  /// The law's name as a scenario's `controller.law` spells it (controller_law_names()).
  virtual std::string name() const = 0;
  /// Whether ControllerOutput::lyapunov and lyapunov_rate carry a Lyapunov function's value (the
  /// back-stepping controller's, eq. 4.33) rather than 0.
  virtual bool states_lyapunov() const = 0;
  virtual std::unique_ptr<Controller> clone() const = 0;
};

}  // namespace aerobat::control
