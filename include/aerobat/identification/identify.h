// Identification of the simple model's aerodynamic constants from a flight log (thesis eqs. 2.11-2.14):
// an equation-error estimate (linear least squares on the measured accelerations), refined by output
// error with multiple shooting over the whole log in Ceres (node states plus the global parameters: a
// large sparse problem, SPARSE_NORMAL_CHOLESKY on SuiteSparse), with standard errors and correlations
// from a QR of the Jacobian along the chain of intervals. Derivation and conventions: docs/identification.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aerobat/geometry/planform.h"
#include "aerobat/identification/flight_log.h"
#include "aerobat/io/names.h"

namespace aerobat::identification {

/// The loss on the residuals (docs/identification.md, section 5).
enum class RobustLoss {
  /// Huber's (the default since issue 13): the equation error by iteratively reweighted least squares with
  /// Huber's weights and ceres::HuberLoss(huber_scale) on each shooting interval, so one bad row cannot
  /// move the estimate far; the rows the outlier test flags are left out of both fits.
  kHuber,
  /// Plain least squares: the flagged rows are only reported.
  kNone,
};
/// The losses' names: "huber", "none".
const io::NameTable<RobustLoss>& robust_loss_names();
const char* to_string(RobustLoss loss);

/// The cap on IdentifyOptions::max_iterations: the command line's --max-iterations range.
constexpr int kMaxIdentifyIterations = 100000;
/// The cap on IdentifyOptions::threads: the command line's --threads range for Ceres.
constexpr int kMaxIdentifyThreads = 64;

struct IdentifyOptions {
  bool thrust_gain = false;     ///< also estimate c_T in F_x = c_T T
  bool linear_damping = false;  ///< also estimate d_x, d_y, d_z in F -= diag(d) v_B
  bool output_error = true;     ///< refine the equation-error estimate by multiple shooting
  /// Output error on the translational state only, with attitude and rate taken from the log: for logs
  /// of an aircraft with aerodynamic moments the simple model lacks (e.g. the finite-section plant).
  bool rotation_from_log = false;
  bool sparse = true;           ///< SPARSE_NORMAL_CHOLESKY (SuiteSparse); false: DENSE_QR
  double node_interval_s = 0.5; ///< multiple-shooting node spacing [s], finite and > 0
  /// Huber's (the default: one bad row cannot move the estimate far, issue 13) or none (plain least
  /// squares), on the output-error measurement residuals; the equation error is reweighted alike.
  RobustLoss loss = RobustLoss::kHuber;
  double huber_scale = 3.0;     ///< in standard deviations, finite and > 0
  // Measurement noise standard deviations: the residuals' weights (each finite and > 0).
  double sigma_position_m = 0.01, sigma_attitude_rad = 0.005, sigma_velocity_mps = 0.02, sigma_rate_radps = 0.01;
  int max_iterations = 100;     ///< of the output error's solver, in [1, kMaxIdentifyIterations]
  int threads = 1;              ///< Ceres's, in [1, kMaxIdentifyThreads]
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

struct Parameter {
  std::string name, unit;
  double value = 0.0, standard_error = 0.0;
  double lower_3sigma() const { return value - 3.0 * standard_error; }
  double upper_3sigma() const { return value + 3.0 * standard_error; }
};

struct IdentificationResult {
  std::vector<Parameter> equation_error;  ///< the first estimate
  std::vector<Parameter> parameters;      ///< the final estimate (output error if enabled)
  Eigen::MatrixXd correlation;            ///< of `parameters`
  bool converged = false;                 ///< the final solver reported convergence
  std::string solver_report;              ///< Ceres's brief report (or "linear least squares")
  int iterations = 0;
  double rms_normalised_residual = 0.0;   ///< residuals in units of their sigma
  /// Data rows (0-based) whose equation-error residual exceeds kOutlierSigmas robust standard
  /// deviations (1.4826 x the median absolute residual): named in the summary. With the Huber loss
  /// they are down-weighted in the equation error and left out of the output error's residuals (and
  /// never a node's start); with RobustLoss::kNone they are only reported.
  std::vector<std::size_t> outlier_rows;
  int nodes = 0, residual_count = 0, parameter_count = 0;
  double solve_time_s = 0.0;
};

/// The outlier test's threshold in robust standard deviations: a Gaussian residual exceeds it with
/// probability 6e-7, so a 50 000-row log has none by chance.
constexpr double kOutlierSigmas = 5.0;

/// @throws InputError if the options are out of range (IdentifyOptions::validate), the log belongs to
///         another planform (fingerprint), the planform lacks mass properties or a propeller, or the log
///         cannot determine the parameters (rank deficient).
IdentificationResult identify(const FlightLog& log, const geometry::Planform& planform, const IdentifyOptions& options);

}  // namespace aerobat::identification
