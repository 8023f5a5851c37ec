// Scenario files (YAML, docs/scenario-format.md): which plant, look-up rule, trajectory, controller gains,
// estimator noise and simulation settings make up one closed-loop run, as the thesis's framework chose
// its components by name.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/backstepping.h"
#include "aerobat/control/controller.h"
#include "aerobat/control/lqr.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/log_schema.h"
#include "aerobat/simulation/outcome.h"
#include "aerobat/io/names.h"
#include "aerobat/math/scalar.h"

namespace aerobat::simulation {

enum class PlantKind { kSimple, kFiniteSection, kFiniteSectionNoOmega, kFiniteSectionNoWake };
/// The plants' names, in the order the report and the messages list them.
const io::NameTable<PlantKind>& plant_names();
const char* to_string(PlantKind kind);
/// The plant named as to_string names it. @throws InputError naming `field` and the name if unknown.
PlantKind parse_plant(const std::string& name, const std::string& field);
/// "net" or "airframe_unmodelled". @throws InputError naming `field` and the name if unknown.
dynamics::MomentPremise parse_moment_premise(const std::string& name, const std::string& field);

struct Scenario {
  std::string name;
  std::string source_file;
  std::string planform_path;      ///< resolved relative to the scenario file
  std::string coefficients_path;  ///< "" = fit the planform in memory
  PlantKind plant = PlantKind::kSimple;
  /// Model options of the plant (docs/scenario-format.md); the defaults are the thesis's choices.
  /// The lifting line that computes the plant's constants, overriding the planform's solver.lifting_line
  /// (the controller keeps the planform's); unset: the planform's.
  std::optional<geometry::LiftingLineKind> lifting_line;
  dynamics::SlipstreamModel slipstream = dynamics::SlipstreamModel::kThesisCylinder;  ///< finite-section plants
  /// The section law that computes the plant's constants, overriding the planform's solver.section_law
  /// (the controller keeps the planform's, or controller_fit's); unset: the planform's.
  std::optional<geometry::SectionLawKind> section_law;
  /// Finite-section plants: the strips' normal force, the thesis's k_F sin a or the lifting line's table.
  dynamics::StripNormalForce strip_normal_force = dynamics::StripNormalForce::kSineFit;
  /// The controller's constants refitted (docs/scenario-format.md, `controller_fit`): with this section
  /// law (unset: the planform's) over 0 to this angle [rad] in 1 deg steps (the flight envelope of the
  /// trajectories; pi/2: the thesis's whole 0:90:1 fit). Unset altogether: the planform's constants.
  std::optional<geometry::SectionLawKind> controller_section_law;
  double controller_fit_max_alpha_rad = math::kHalfPi;
  bool controller_refit = false;  ///< controller_fit given: the controller's constants are fitted in memory
  std::string lookup = "beta_coordinated";
  std::shared_ptr<const control::Trajectory> trajectory;
  /// Which controller flies (`controller.law`); each law reads only its own parameters below.
  control::ControllerLaw controller_law = control::ControllerLaw::kBackstepping;
  control::ControllerGains gains;   ///< backstepping
  control::LqrWeights lqr_weights;  ///< lqr: Bryson's maxima (`controller.lqr`), on the default schedule grid
  /// Coordinated look-up only: below this speed the velocity frame is the identity (thesis sec. 5.3); 0: off.
  double identity_frame_below_mps = 0.0;
  /// What the commanded moment means: the thesis's net-moment premise (default) or a moment added to the
  /// airframe's own, unmodelled one (dynamics/vehicle.h).
  dynamics::MomentPremise moment = dynamics::MomentPremise::kNet;
  /// The finite-section plant's rate-term factors (the assumption swept; dynamics/aero_model.h).
  double rate_factor_in_wash = 1.0, rate_factor_out_of_wash = 1.0;
  /// Feed the plant's own aerodynamic moment forward (a controller that knows it; the thesis's does not).
  bool moment_feedforward = false;
  /// The outcome classes' thresholds (unset: the aircraft's defaults, outcome.h).
  OutcomeThresholds outcome;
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

/// Checks that duration_s / dt_s gives between 1 and kMaxSteps (closed_loop.h) steps (issue 13: dt_s = 1e-300 or a
/// duration of 1e-12 s flew "0 steps" with exit 0).
/// @throws InputError(source, 0, field, ...) naming both values otherwise
void check_step_count(const ClosedLoopOptions& options, const std::string& source, const std::string& field);

/// What every run of a scenario shares, loaded once: the planform and its aerodynamic constants.
struct ScenarioModels {
  geometry::Planform planform;
  aero::AerodynamicConstants constants;
  /// The plant's constants when the scenario's lifting_line or section_law differs from the planform's,
  /// or its strips are tabulated (fitted in memory with them); unset: the plant uses `constants` too.
  std::optional<aero::AerodynamicConstants> plant_constants;
  /// The planform's own constants when `constants` are the controller's refit (controller_fit): what a
  /// static-margin variant moves the CG with (apply_variant), as load_models resolved the mass study.
  std::optional<aero::AerodynamicConstants> balance_constants;
};

/// The lifting line the plant's constants come from: the scenario's override, else the planform's.
geometry::LiftingLineKind plant_lifting_line(const Scenario& scenario, const geometry::Planform& planform);
/// The section law the plant's constants come from: the scenario's override, else the planform's.
geometry::SectionLawKind plant_section_law(const Scenario& scenario, const geometry::Planform& planform);
/// The section law the controller's constants come from: controller_fit's, else the planform's.
geometry::SectionLawKind controller_section_law(const Scenario& scenario, const geometry::Planform& planform);

/// Loads the scenario's planform and its coefficients file (checked against the planform), or fits
/// the planform in memory when the scenario names none.
/// @throws InputError if the planform lacks mass properties or a propeller, or the files are bad.
ScenarioModels load_models(const Scenario& scenario);

/// The plant's parameters as multiples of the nominal ones (the controller keeps the nominal values):
/// Monte Carlo's parameter errors. The finite-section plants scale every horizontal strip by k_h_scale
/// and every vertical strip by k_v_scale (a strip's constant serves both its in- and out-of-wake parts).
struct PlantPerturbation {
  double k_h_scale = 1.0, k_hp_scale = 1.0, k_v_scale = 1.0, k_vp_scale = 1.0;
  double mass_scale = 1.0, inertia_scale = 1.0;
};

/// The aircraft itself changed, for the plant and the controller alike (the fidelity campaigns' maps of
/// uncertain airframe inputs): the inertia tensor about the CG scaled, and the CG moved along x_B with the
/// inertia about it unchanged.
struct AircraftVariant {
  double inertia_scale = 1.0;
  double cg_shift_x_m = 0.0;  ///< added to the CG's x in B (negative: aft) [m]
  /// If set, the CG is then moved to this static margin (a fraction of the MAC) from the finite-section
  /// model's power-off neutral point (dynamics::resolve_mass_study), the inertia about it kept.
  std::optional<double> static_margin_mac;
  bool is_nominal() const { return inertia_scale == 1.0 && cg_shift_x_m == 0.0 && !static_margin_mac; }
};
/// The models with the variant applied (a copy).
/// @throws InputError for a scale that is not finite and > 0 or a shift or margin that is not finite.
ScenarioModels apply_variant(const ScenarioModels& models, const AircraftVariant& variant);

/// A reference speed below this is hover, for RunSummary::peak_angular_acceleration_in_hover_radps2 [m/s]:
/// the references' hover segments have exactly zero speed, to rounding.
constexpr double kHoverSpeed_mps = 1e-6;
/// A step's Lyapunov value V above the previous one by more than this fraction (plus 1e-300, so V = 0
/// staying 0 never counts) is an increase, for RunSummary::lyapunov_increases: above the rounding of V.
constexpr double kLyapunovIncreaseRelative = 1e-9;

/// Summary of a run.
struct RunSummary {
  ClosedLoopResult result;
  Outcome outcome = Outcome::kTracked;  ///< the class of the run (outcome.h)
  OutcomeThresholds thresholds;          ///< resolved, as used for this run
  double rms_position_error_m = 0.0, max_position_error_m = 0.0;
  double rms_position_error_after_transient_m = 0.0, max_position_error_after_transient_m = 0.0;
  double max_attitude_error_rad = 0.0;
  double max_attitude_error_after_transient_rad = 0.0;
  double peak_angular_acceleration_radps2 = 0.0;
  double peak_angular_acceleration_in_hover_radps2 = 0.0;  ///< where the reference speed is below kHoverSpeed_mps
  double peak_angular_rate_radps = 0.0;
  double peak_moment_Nm = 0.0, peak_thrust_N = 0.0;
  /// RMS over the run's steps of the commanded moment's norm and of the thrust's second derivative T''
  /// (the controller's input): the control effort.
  double rms_moment_Nm = 0.0, rms_thrust_ddot_Nps2 = 0.0;
  /// Time the controller's command lay beyond the actuator's limits: thrust outside [0, max_thrust_N]
  /// of the planform (whether or not the plant saturates it), a moment component beyond the
  /// scenario's max_moment_Nm (only when one is set).
  double thrust_saturated_s = 0.0, moment_saturated_s = 0.0;
  double infeasible_lookup_s = 0.0;  ///< time the look-up rule reported the request infeasible
  /// Steps where V rose by more than kLyapunovIncreaseRelative; 0 for a controller that states no
  /// Lyapunov function (Controller::states_lyapunov: the LQR).
  long lyapunov_increases = 0;
  long infeasible_steps = 0, fallback_steps = 0;
  /// Steps whose look-up did not meet its tolerance (LookupResult::converged false): the controller then
  /// tracked an attitude that is not a solution, so such a run is at best degraded (classify).
  long unconverged_lookup_steps = 0;
  double wall_time_s = 0.0;
  double real_time_factor = 0.0;
};

/// Runs the scenario; writes the per-step log as CSV to `log` if not null (unit-suffixed columns).
RunSummary run_scenario(const Scenario& scenario, std::ostream* log);
/// The same with the models loaded once (for many runs: compare, Monte Carlo) and the plant perturbed.
/// Thread-safe: runs share only `models`, read-only.
RunSummary run_scenario(const Scenario& scenario, const ScenarioModels& models, const PlantPerturbation& perturbation,
                        std::ostream* log);

}  // namespace aerobat::simulation
