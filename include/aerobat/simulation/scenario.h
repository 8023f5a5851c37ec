// Scenario files (YAML, docs/scenario-format.md): which plant, look-up rule, trajectory, controller gains,
// estimator noise and simulation settings make up one closed-loop run, as the thesis's framework chose
// its components by name.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "aerobat/control/backstepping.h"
#include "aerobat/simulation/closed_loop.h"

namespace aerobat::simulation {

enum class PlantKind { kSimple, kFiniteSection, kFiniteSectionNoOmega, kFiniteSectionNoWake };
const char* to_string(PlantKind kind);

struct Scenario {
  std::string name;
  std::string source_file;
  std::string planform_path;      ///< resolved relative to the scenario file
  std::string coefficients_path;  ///< "" = fit the planform in memory
  PlantKind plant = PlantKind::kSimple;
  std::string lookup = "beta_coordinated";
  std::shared_ptr<const control::Trajectory> trajectory;
  control::ControllerGains gains;
  /// Feed the plant's own aerodynamic moment forward (a controller that knows it; the thesis's does not).
  bool moment_feedforward = false;
  EstimatorNoise noise;
  ClosedLoopOptions options;
  bool saturate_thrust = false;
  std::optional<Eigen::Vector3d> max_moment_B_Nm;
  double transient_s = 5.0;  ///< errors are also summarised after this time
  bool log_measured = false;  ///< log the estimator's (noisy) state instead of the true one: a sensor log
  int log_every = 1;         ///< write every n-th step to the log (e.g. 10: a 100 Hz log of a 1 kHz run)
};

/// @throws InputError naming file, line, field and value (unknown keys, wrong types, bad values,
///         unknown plant / look-up / trajectory type, missing planform).
Scenario load_scenario(const std::string& path);
Scenario parse_scenario(const std::string& yaml_text, const std::string& source_name);

/// Summary of a run.
struct RunSummary {
  ClosedLoopResult result;
  double rms_position_error_m = 0.0, max_position_error_m = 0.0;
  double rms_position_error_after_transient_m = 0.0, max_position_error_after_transient_m = 0.0;
  double max_attitude_error_rad = 0.0;
  double peak_angular_acceleration_radps2 = 0.0;
  double peak_angular_acceleration_in_hover_radps2 = 0.0;  ///< where the reference speed is below 1e-6 m/s
  double peak_moment_Nm = 0.0, peak_thrust_N = 0.0;
  long lyapunov_increases = 0;  ///< steps where V rose by more than 1e-9 relative
  long infeasible_steps = 0, fallback_steps = 0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
};

/// Runs the scenario; writes the per-step log as CSV to `log` if not null (unit-suffixed columns).
RunSummary run_scenario(const Scenario& scenario, std::ostream* log);

/// The CSV header of the log.
std::string log_header();

}  // namespace aerobat::simulation
