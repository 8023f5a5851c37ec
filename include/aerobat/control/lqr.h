// A gain-scheduled linear-quadratic regulator on the simple model (project issue 17; docs/control.md,
// "Gain-scheduled LQR (issue 17)"): the baseline the back-stepping controller is compared against.
//
// Error state (14), in the reference's heading frame H = R_z(beta - 90 deg) (NED yawed to the
// reference's heading, the same frame at every trim of one heading), with R_HD = H^T R_d the desired
// attitude seen from H:
//   x = [eps (3), eps_v (3), phi (3), omega (3), tau, tau']
//   eps = H^T (p - p_r), eps_v = H^T (p' - p_r') [m, m/s]; phi = R_HD log(R_d^T R) [rad];
//   omega = R_HD (w - R^T R_d w_d) [rad/s]; tau = T - T_d [N], tau' = T' - T_d' [N/s]
// i.e. the back-stepping controller's errors (e, e', psi, e_w, tau; control/backstepping.h) with the
// rotational ones turned from the body into H. Inputs (4): u = [T'' - T_d'', mu], mu = R_HD (M - M_d) [N m]:
// thrust stays a state (T, T') whose second derivative is the input, as the closed loop integrates it,
// so the linearisation is the closed loop's own. The law is u = -K(V, gamma) x, K from the schedule.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "aerobat/control/controller.h"
#include "aerobat/control/force_model.h"
#include "aerobat/control/lookup.h"
#include "aerobat/control/trajectory.h"
#include "aerobat/dynamics/propeller.h"

namespace aerobat::control {

constexpr int kLqrStates = 14;
constexpr int kLqrInputs = 4;
using LqrState = Eigen::Matrix<double, kLqrStates, 1>;
using LqrInput = Eigen::Matrix<double, kLqrInputs, 1>;
using LqrA = Eigen::Matrix<double, kLqrStates, kLqrStates>;
using LqrB = Eigen::Matrix<double, kLqrStates, kLqrInputs>;
using LqrGain = Eigen::Matrix<double, kLqrInputs, kLqrStates>;

/// Offsets of the error state's blocks in x.
namespace lqr_index {
constexpr int kPosition = 0, kVelocity = 3, kAttitude = 6, kRate = 9, kThrust = 12, kThrustRate = 13;
}  // namespace lqr_index

/// What the LQR is designed on: the simple model, the inertia about the CG and the propeller (for the
/// rotor's angular momentum of eq. 3.6), as BacksteppingController takes them.
struct LqrPlant {
  ForceModel model;
  Eigen::Matrix3d inertia_B_kg_m2 = Eigen::Matrix3d::Identity();
  dynamics::PropellerModel rotor;
};

/// A steady trim of the simple model, seen from its heading frame H: speed V along the flight path
/// angle gamma (climbing positive), turning at a constant rate Omega about the vertical (positive: a
/// right turn, NED); Omega != 0 only with gamma = 0 (a level coordinated turn).
struct LqrTrim {
  double speed_mps = 0.0, flight_path_rad = 0.0, turn_rate_radps = 0.0;
  Eigen::Matrix3d R_HD = Eigen::Matrix3d::Identity();  ///< desired body attitude in H
  Eigen::Vector3d v_B_mps = Eigen::Vector3d::Zero();   ///< body velocity R_HD^T V (cos g, 0, -sin g)
  Eigen::Vector3d w_B_radps = Eigen::Vector3d::Zero(); ///< body rate R_HD^T (0, 0, Omega)
  double thrust_N = 0.0;
  Eigen::Vector3d moment_B_Nm = Eigen::Vector3d::Zero();  ///< w x (J w + h_r(T)): holds the steady rate
  Eigen::Vector3d acceleration_H_mps2 = Eigen::Vector3d::Zero();  ///< the path's (0, V Omega, 0)
};

/// How far a trim's bank may be from the coordinated atan(V Omega / g) [rad]: the look-up's own
/// tolerance on phi (1e-12 rad) with room for the rounding of the atan2s.
constexpr double kLqrTrimBankTolerance_rad = 1e-9;

/// The trim at (V, gamma, Omega) from the beta-coordinated look-up (the controller's own feedforward
/// rule) with beta = 90 deg, the velocity V (cos gamma, 0, -sin gamma) and the force m (a - g) in H.
/// @throws InputError if V < 0, |gamma| > 60 deg, Omega != 0 with gamma != 0, or a value is not finite;
///         NumericalError if the look-up does not converge, needs negative thrust, or finds no
///         coordinated nose-first trim (its bank differs from atan(V Omega / g) by more than
///         kLqrTrimBankTolerance_rad, or the body x axis points behind the velocity's normal plane). On
///         the simple model a descent steeper than the glide angle, minus the level trim's angle of
///         attack, has none: the look-up's root there flies tail first, braking on the propeller.
LqrTrim lqr_trim(const LqrPlant& plant, double speed_mps, double flight_path_rad, double turn_rate_radps = 0.0);

/// The nonlinear error dynamics x' = f(x, u) about a steady trim (the header's x and u; docs/control.md
/// gives the equations): what lqr_linearise differentiates, for the tests' central differences.
LqrState lqr_error_dynamics(const LqrPlant& plant, const LqrTrim& trim, const LqrState& x, const LqrInput& u);

struct LqrLinearisation {
  LqrA A = LqrA::Zero();
  LqrB B = LqrB::Zero();
};
/// The analytic Jacobians of lqr_error_dynamics at x = 0, u = 0, from ForceModel's d_dw and d_dT.
LqrLinearisation lqr_linearise(const LqrPlant& plant, const LqrTrim& trim);

/// Bryson's rule: Q = diag(1 / x_max^2), R = diag(1 / u_max^2), from the largest error of each state
/// block and the largest input deviation one is willing to see (docs/control.md gives why these).
struct LqrWeights {
  double position_m = 0.5;
  double velocity_mps = 1.0;
  double attitude_rad = 0.35;        ///< 20 deg
  double rate_radps = 2.0;
  double thrust_N = 1.0;
  double thrust_rate_Nps = 10.0;
  double thrust_ddot_Nps2 = 100.0;
  double moment_Nm = 0.1;
  /// @throws InputError naming the first maximum that is not finite and > 0.
  void validate() const;
  Eigen::Matrix<double, kLqrStates, kLqrStates> Q() const;
  Eigen::Matrix<double, kLqrInputs, kLqrInputs> R() const;
};

/// K = R^-1 B^T P with P the stabilising solution of the CARE (math/riccati.h). Any dimension.
/// @throws InputError if R is not symmetric positive definite or Q not symmetric (naming "R" or "Q");
///         NumericalError naming the solver's status if there is no stabilising solution or the solver
///         did not reach its tolerance: never an unverified gain.
Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R);

/// The schedule's grid: airspeeds (0 = hover, increasing) by flight-path angles (increasing). The
/// hover trim stands for every gamma at V = 0.
struct LqrScheduleGrid {
  std::vector<double> speeds_mps = {0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0};
  /// 0 and 10 deg: level flight and a climb. The simple model (without profile drag) glides at minus the
  /// level angle of attack, 16 deg at 2 m/s but under 6 deg from 4 m/s on the Nexus, so a steady descent
  /// of -10 deg has no coordinated nose-first trim with positive thrust (lqr_trim); descending references
  /// take the level gains.
  std::vector<double> flight_paths_rad = {0.0, 0.17453292519943295};
  /// @throws InputError unless speeds start at 0 and increase, and the angles increase within +-60 deg.
  void validate() const;
};

/// One designed point: its trim, linearisation and gain, and the closed loop's slowest eigenvalue.
struct LqrDesignPoint {
  LqrTrim trim;
  LqrLinearisation linearisation;
  LqrGain K = LqrGain::Zero();
  double spectral_abscissa = 0.0;  ///< max Re eig(A - B K) [1/s]
};

/// The designed point at a trim (lqr_linearise, then lqr_gain with the weights' Q and R).
LqrDesignPoint lqr_design(const LqrPlant& plant, const LqrTrim& trim, const LqrWeights& weights);

/// Gains over the grid, interpolated bilinearly and entrywise in (V, gamma) between the four
/// neighbouring grid points, with V and gamma clamped to the grid (docs/control.md says why entrywise
/// interpolation is meaningful in these coordinates).
class LqrSchedule {
 public:
  /// @throws InputError (grid or weights), NumericalError (a trim or a Riccati solve failed).
  LqrSchedule(const LqrPlant& plant, LqrScheduleGrid grid, const LqrWeights& weights);
  /// K by bilinear interpolation; outside the grid the nearest edge's gains (clamped: see covers()).
  LqrGain gain(double speed_mps, double flight_path_rad) const;
  /// Whether (speed, flight path) lies inside the grid, where gain() interpolates between design
  /// points; outside it gain() holds the edge's gains, which no design point vouches for.
  bool covers(double speed_mps, double flight_path_rad) const;
  const LqrScheduleGrid& grid() const { return grid_; }
  /// points()[i * flight_paths + j]: speed i, flight-path angle j (the hover point repeated for i = 0).
  const std::vector<LqrDesignPoint>& points() const { return points_; }
  const LqrWeights& weights() const { return weights_; }

 private:
  LqrScheduleGrid grid_;
  LqrWeights weights_;
  std::vector<LqrDesignPoint> points_;
};

/// Below this reference speed [m/s] the flight-path angle is taken as 0 (it is undefined at rest, and
/// the schedule's hover row does not depend on it).
constexpr double kLqrFlightPathBelowSpeed_mps = 1e-3;

/// The gain-scheduled LQR, a Controller as the back-stepping one is. Feedforward from the
/// reference alone: the look-up rule at the reference's own velocity and acceleration gives R_d, T_d
/// and their derivatives, and M_d = J w_d' + w_d x (J w_d + h_r(T_d)); the feedback is u = -K(V, gamma) x.
class LqrController final : public Controller {
 public:
  /// @param lookup  the feedforward's rule (beta-coordinated defines H in hover; the schedule's trims
  ///                are its answers)
  LqrController(const LqrPlant& plant, LqrScheduleGrid grid, LqrWeights weights, std::unique_ptr<LookupRule> lookup);
  LqrController(const LqrController& other);

  /// moment_B_Nm and thrust_ddot_Nps2 as BacksteppingController's; lyapunov and lyapunov_rate are 0 (the
  /// LQR makes no Lyapunov statement for the nonlinear loop); w_dot_command_B_radps2 is the angular
  /// acceleration J^-1 (M - w x (J w + h_r)) that the moment gives.
  /// Outside the schedule's grid (faster than its fastest trim, steeper than its climb, any descent,
  /// loops) the gains are the grid edge's, and last_outside_schedule() says so for this call.
  /// @throws NumericalError when the reference's speed or flight-path angle is not finite.
  ControllerOutput compute(const TrajectorySample& reference, const ControllerInput& input) override;
  /// Whether the last compute() took its gains from outside the schedule's grid (clamped).
  bool last_outside_schedule() const { return outside_schedule_; }

  const LqrSchedule& schedule() const { return schedule_; }
  /// The error state x of the header for this reference and input (as compute forms it).
  LqrState error_state(const TrajectorySample& reference, const ControllerInput& input, const LookupResult& nominal) const;
  /// The feedforward's look-up answer at a reference (without touching the warm start); the input only
  /// supplies the attitude a coordinated look-up falls back on.
  LookupResult lookup_only(const TrajectorySample& reference, const ControllerInput& input) const override;
  /// lookup_only at the identity attitude.
  LookupResult nominal(const TrajectorySample& reference) const { return lookup_only(reference, ControllerInput{}); }
  std::string name() const override { return to_string(ControllerLaw::kLqr); }
  bool states_lyapunov() const override { return false; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<LqrController>(*this); }

 private:
  LqrPlant plant_;
  LqrSchedule schedule_;
  std::unique_ptr<LookupRule> lookup_;
  bool outside_schedule_ = false;
};

}  // namespace aerobat::control
