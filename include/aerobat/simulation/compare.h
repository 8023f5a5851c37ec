// The model-fidelity comparison: every requested scenario x look-up rule x plant x moment premise x
// option, always flown by the scenario's controller (either law) designed on the simple model,
// summarised in one metrics table.
// The fidelity campaigns (fidelity.h) fly their runs through the same cases and the same table.
#pragma once

#include <iosfwd>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <utility>
#include <string>
#include <vector>

#include "aerobat/math/scalar.h"
#include "aerobat/io/names.h"
#include "aerobat/simulation/parallel.h"
#include "aerobat/simulation/scenario.h"

namespace aerobat::simulation {

/// The settings of the named options: the actuator limits of "saturation" and the sensor noise of "noise".
struct CompareSettings {
  Eigen::Vector3d max_moment_B_Nm = Eigen::Vector3d::Constant(0.1);  ///< per-axis moment limit [N m], each > 0
  EstimatorNoise noise{0.01, 0.05, 0.5 * math::kPi / 180.0, 0.02, 1};
  /// Each moment limit > 0 (infinity: no clamp), the noise valid (EstimatorNoise::validate, its fields
  /// named "noise.<field>").
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

/// One option of a comparison: what is changed from the scenario as written.
///   nominal      the scenario's own settings
///   saturation   thrust clamped to [0, max_thrust_N] and each moment component to the settings' limit
///   noise        the estimator adds the settings' Gaussian noise (the controller sees it)
/// (The moment premise, net or airframe_unmodelled, is a dimension of its own: expand_comparison.)
enum class CompareOption { kNominal, kSaturation, kNoise };
/// The options' names: "nominal", "saturation", "noise".
const io::NameTable<CompareOption>& compare_option_names();
const char* to_string(CompareOption option);
/// @throws InputError naming `field` and the value for an unknown name.
CompareOption parse_compare_option(const std::string& name, const std::string& field);

/// One run of the comparison: the scenario with its plant, look-up rule, moment premise, rate factors,
/// gains and option applied, and the aircraft variant (for both the plant and the controller).
struct CompareCase {
  Scenario scenario;
  CompareOption option = CompareOption::kNominal;
  AircraftVariant variant;
  /// "<scenario>.<lookup>.<plant>.<moment>.<option>", plus ".<tag>" for a case of a fidelity campaign
  /// (its rate factors, variant or gains): the log's file stem, unique within a campaign.
  std::string label() const;
  std::string tag;  ///< "" for a plain comparison
};

/// Every combination, in the order scenario, look-up rule, plant, moment premise, option. An empty
/// `lookups` keeps each scenario's own rule; an empty `moments` each scenario's own premise.
/// @throws InputError if the settings are out of range (CompareSettings::validate).
std::vector<CompareCase> expand_comparison(const std::vector<Scenario>& scenarios, const std::vector<std::string>& lookups,
                                           const std::vector<PlantKind>& plants,
                                           const std::vector<dynamics::MomentPremise>& moments,
                                           const std::vector<CompareOption>& options, const CompareSettings& settings);

/// The fidelity campaigns' dimensions beyond the comparison's: each list is crossed with every case;
/// an empty list keeps each scenario's own value.
struct VariantGrid {
  std::vector<double> inertia_scale;              ///< AircraftVariant::inertia_scale (> 0)
  std::vector<double> cg_shift_x_m;               ///< AircraftVariant::cg_shift_x_m [m]
  std::vector<double> static_margin_mac;          ///< AircraftVariant::static_margin_mac (fractions of the MAC)
  std::vector<double> rate_factor_in_wash;        ///< in [0, 1]
  std::vector<double> rate_factor_out_of_wash;    ///< in [0, 1]
  std::vector<double> angular_acceleration_gain;  ///< ControllerGains::angular_acceleration_gain (> 0)
  std::vector<double> k_psi_scale, c_psi_scale;   ///< multipliers of each scenario's k_psi and c_psi (> 0)
  /// @throws InputError naming the list and the value outside its range.
  void validate() const;
};
/// Every case crossed with every combination of the grid's lists, in the order of the fields. A case's
/// tag names the values the grid set (e.g. "J3.cg-0.02.ga0.5"), so labels stay unique.
/// @throws InputError if a list is out of range, or if a back-stepping gain scan (angular_acceleration_gain,
///         k_psi_scale, c_psi_scale) meets a case flown by another law (naming the scenario file and list).
std::vector<CompareCase> expand_variants(const std::vector<CompareCase>& cases, const VariantGrid& grid);

/// "<scenario>.<lookup>.<plant>.<moment>.<option>[.<tag>]": a run's name, and the file stem of its log.
std::string comparison_label(const std::string& scenario, const std::string& lookup, const std::string& plant,
                             const std::string& moment, const std::string& option, const std::string& tag = "");

struct CompareRow {
  std::string scenario, trajectory, lookup, plant, moment, option, tag;
  std::string controller;  ///< the control law that flew (control::controller_law_names())
  std::string lifting_line, slipstream;  ///< the plant's model options (scenario.h), as their names
  double duration_s = 0.0, dt_s = 0.0, transient_s = 0.0;
  double rate_factor_in_wash = 1.0, rate_factor_out_of_wash = 1.0;
  std::string planform;  ///< the planform file flown, as the scenario gives it
  double inertia_scale = 1.0, cg_shift_x_m = 0.0;
  double static_margin_mac = std::numeric_limits<double>::quiet_NaN();  ///< the variant's target; NaN: none
  double angular_acceleration_gain = 1.0, k_psi = 0.0, c_psi = 0.0;
  RunSummary summary;
  std::string label() const { return comparison_label(scenario, lookup, plant, moment, option, tag); }
};

/// Whether the row's run was tracked (Outcome::kTracked, simulation/outcome.h).
inline bool tracked(const CompareRow& row) { return row.summary.outcome == Outcome::kTracked; }

/// The nominal models of every (planform, coefficients) pair the cases name, loaded once.
/// (planform, coefficients, lifting-line override or -1, section-law override or -1, tabulated strips,
/// controller_fit's section law or -1 (-2: no refit), its envelope [rad]): what load_models depends on.
using ModelKey = std::tuple<std::string, std::string, int, int, bool, int, double>;
ModelKey model_key(const Scenario& scenario);
using ModelCache = std::map<ModelKey, std::shared_ptr<const ScenarioModels>>;
/// @throws InputError if a planform or coefficients file is bad.
ModelCache load_model_cache(const std::vector<CompareCase>& cases);
/// One case flown on the cached models (its variant applied to a copy); the log to `log` if not null.
/// Thread-safe: runs share only `models`, read-only.
CompareRow run_compare_case(const CompareCase& c, const ModelCache& models, int log_every, std::ostream* log);

/// Runs the cases on `threads` threads; results in case order whatever the thread count. Writes each
/// run's log to `<log_dir>/<label>.csv` (every `log_every`-th step) when `log_dir` is not empty.
/// A diverging run is a result, not an error.
/// @throws InputError if a scenario's planform or coefficients file is bad (before any run starts) or a
///         log cannot be written; the first error of any run is rethrown after the others have stopped.
std::vector<CompareRow> run_comparison(const std::vector<CompareCase>& cases, unsigned threads,
                                       const std::string& log_dir = "", int log_every = 10,
                                       const ProgressCallback& progress = {});

/// The metrics table as CSV (header, then one row per run) and as a Markdown table. Deterministic:
/// wall-clock figures are left out.
std::string comparison_csv(const std::vector<CompareRow>& rows);
/// The rows of a metrics.csv written by comparison_csv, read back (for the report). The wall-clock
/// fields and the step count of each summary are not in the file and stay zero.
/// @throws InputError naming the file, line and column for a missing column or a bad number, or if
///         the file holds no runs.
std::vector<CompareRow> read_comparison_csv(const std::string& path);
std::string comparison_markdown(const std::vector<CompareRow>& rows);
/// "tracked", "degraded", "lost at 2.41 s (body rate 201 rad/s > 200 rad/s)" or "diverged at 2.4 s (...)".
std::string outcome_text(const RunSummary& summary);

}  // namespace aerobat::simulation
